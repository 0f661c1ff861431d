/// @file `sensorplan scene check FILE|NAME`: what a scene holds and whether its start and goal are
/// usable, with free starts to paste into the file when its start is not.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <nlohmann/json.hpp>

#include "Command.h"
#include "SceneRun.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Angles.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/SceneSetup.h"

namespace sensorplan::cli {

namespace {

/// Exit code of a check that ran and found the start or the goal in collision (2 stays "the input
/// could not be read": bad file, option or value, with nothing on stdout).
constexpr int kCollisionExit = 3;
/// Configurations sampled for the reach.
constexpr std::size_t kReachSamples = 20000;
/// Free starts suggested, and how many of the nearest vertices may be checked to find them.
constexpr std::size_t kSuggestions = 3;
constexpr std::size_t kMaxSuggestionChecks = 20000;

struct Box {
    Eigen::Vector3d lo, hi;
};

/// One configuration as --goals reports it: free, or its first contact; and how near it comes.
struct ConfigurationReport {
    Eigen::VectorXd q;
    bool free = false;                   ///< as the validity checker says
    std::optional<Proximity> proximity;  ///< none: nothing to be near (no obstacles)
};

struct Suggestion {
    VertexId vertex = kNoVertex;
    Eigen::VectorXd q;
    double distance = 0.0;  ///< jointDistance from the written start
};

/// What `scene check` finds.
struct SceneCheck {
    std::optional<Box> obstacles;  ///< union of the obstacles' bounding boxes; none without obstacles
    Eigen::Vector3d base = Eigen::Vector3d::Zero();
    double reach = 0.0;  ///< largest tool distance from the base over the sampled configurations
    bool startFree = false;
    std::optional<std::string> startProblem;  ///< Scene::startProblem(), or the checker's verdict
    std::size_t goalConfigurations = 0;
    std::size_t freeGoalConfigurations = 0;
    std::vector<Suggestion> suggestions;  ///< only when the start is unusable
    /// --goals: the start, then every goal configuration.
    std::optional<ConfigurationReport> start;
    std::vector<ConfigurationReport> goals;

    bool goalFree() const { return goalConfigurations == 0 || freeGoalConfigurations > 0; }
    bool ok() const { return !startProblem && goalFree(); }
};

/// The union of the obstacles' boxes: each obstacle's local box (FCL's aabb_local) turned into
/// the world by its pose, corner by corner. Tighter than FCL's world AABB, which for a rotated
/// object is the box round its bounding sphere.
std::optional<Box> obstacleBounds(const CollisionWorld& world) {
    std::optional<Box> box;
    for (std::size_t i = 0; i < world.obstacleCount(); ++i) {
        const fcl::CollisionObjectd& object = world.obstacle(i);
        const fcl::AABBd& local = object.collisionGeometry()->aabb_local;
        const fcl::Transform3d& pose = object.getTransform();
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d p = pose * Eigen::Vector3d(corner & 1 ? local.max_[0] : local.min_[0],
                                                             corner & 2 ? local.max_[1] : local.min_[1],
                                                             corner & 4 ? local.max_[2] : local.min_[2]);
            if (!box)
                box = Box{p, p};
            else
                box = Box{box->lo.cwiseMin(p), box->hi.cwiseMax(p)};
        }
    }
    return box;
}

/// The tool's largest distance from the base over kReachSamples configurations drawn uniformly
/// within the joint limits (a continuous joint over a full turn), by a fixed seed: a lower bound
/// of the true reach, close to it for these arms' few joints.
double sampledReach(const Scene& scene, const Eigen::Vector3d& base) {
    std::mt19937 random(1);
    const std::vector<JointLimits>& limits = scene.limits();
    Eigen::VectorXd q(scene.dof());
    double reach = 0.0;
    for (std::size_t s = 0; s < kReachSamples; ++s) {
        for (int j = 0; j < scene.dof(); ++j) {
            const JointLimits& l = limits[static_cast<std::size_t>(j)];
            const double hi = l.continuous ? l.lo + kTwoPi : l.hi;
            q[j] = std::uniform_real_distribution<double>(l.lo, hi)(random);
        }
        reach = std::max(reach, (scene.toolPoint(q) - base).norm());
    }
    return reach;
}

/// Collision checks through the scene's ArmValidityChecker, as every planner senses.
class Checker {
  public:
    explicit Checker(const Scene& scene)
        : problem_(makeOmplScene(scene, ProblemKind::CoverGoal)),
          mapping_(problem_.setup->getStateSpace()),
          state_(problem_.setup->getStateSpace()) {}
    bool free(const Eigen::VectorXd& q) {
        mapping_.fromVector(q, state_.get());
        return problem_.checker->isValid(state_.get());
    }

  private:
    OmplScene problem_;
    JointSpaceMapping mapping_;
    ompl::base::ScopedState<> state_;
};

/// Candidate starts: every graph vertex when the scene enumerates them, else (a lattice too large to
/// list) the kMaxSuggestionChecks vertices first met breadth-first from the one nearest the start.
std::vector<VertexId> startCandidates(const Scene& scene) {
    std::vector<VertexId> vertices;
    if (scene.cellsEnumerated() && scene.graph().vertexCount()) {
        scene.graph().vertices(vertices);
        return vertices;
    }
    std::unordered_set<VertexId> seen{scene.startVertex()};
    vertices.push_back(scene.startVertex());
    std::vector<VertexId> nbrs;
    for (std::size_t i = 0; i < vertices.size() && vertices.size() < kMaxSuggestionChecks; ++i) {
        scene.graph().neighbors(vertices[i], nbrs);
        for (VertexId w : nbrs)
            if (vertices.size() < kMaxSuggestionChecks && seen.insert(w).second) vertices.push_back(w);
    }
    return vertices;
}

/// The free graph vertices nearest the written start, nearest first.
std::vector<Suggestion> freeStartsNear(const Scene& scene, Checker& checker) {
    const std::vector<VertexId> vertices = startCandidates(scene);
    std::vector<std::pair<double, VertexId>> byDistance;
    byDistance.reserve(vertices.size());
    for (VertexId v : vertices)
        byDistance.emplace_back(jointDistance(scene.limits(), scene.start(), scene.configuration(v)), v);
    const std::size_t checks = std::min(byDistance.size(), kMaxSuggestionChecks);
    std::partial_sort(byDistance.begin(), byDistance.begin() + static_cast<std::ptrdiff_t>(checks), byDistance.end());
    std::vector<Suggestion> out;
    for (std::size_t i = 0; i < checks && out.size() < kSuggestions; ++i) {
        const Eigen::VectorXd q = scene.configuration(byDistance[i].second);
        if (checker.free(q)) out.push_back({byDistance[i].second, q, byDistance[i].first});
    }
    return out;
}

ConfigurationReport reportOn(const Scene& scene, Checker& checker, const Eigen::VectorXd& q) {
    return ConfigurationReport{q, checker.free(q), scene.world().proximity(q)};
}

SceneCheck checkScene(const Scene& scene, bool eachGoal) {
    SceneCheck c;
    c.obstacles = obstacleBounds(scene.world());
    c.base = scene.chain().base().translation();
    c.reach = sampledReach(scene, c.base);
    Checker checker(scene);
    c.startFree = checker.free(scene.start());
    c.startProblem = scene.startProblem();
    if (!c.startFree && !c.startProblem)  // the world says free, the checker (bounds) does not
        c.startProblem = scene.path() + ": start: the validity checker refuses the start";
    if (scene.hasGoal()) {
        const std::vector<Eigen::VectorXd> goals = scene.goal().kind == SceneGoal::Kind::Joints
                                                       ? std::vector<Eigen::VectorXd>{scene.goal().joints}
                                                       : scene.goalConfigurations();
        c.goalConfigurations = goals.size();
        for (const Eigen::VectorXd& q : goals) c.freeGoalConfigurations += checker.free(q);
        if (eachGoal)
            for (const Eigen::VectorXd& q : goals) c.goals.push_back(reportOn(scene, checker, q));
    }
    if (eachGoal) c.start = reportOn(scene, checker, scene.start());
    if (c.startProblem) c.suggestions = freeStartsNear(scene, checker);
    return c;
}

std::vector<double> values(const Eigen::VectorXd& q) {
    return std::vector<double>(q.data(), q.data() + q.size());
}

/// "[a, b, c]" as the scene file writes it.
std::string listOf(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatNumber(v[i], 12);
    return s + "]";
}

std::string rangeText(double lo, double hi) {
    return "[" + formatNumber(lo, 6) + ", " + formatNumber(hi, 6) + "]";
}

const char* goalKind(const Scene& scene) {
    switch (scene.goal().kind) {
        case SceneGoal::Kind::TaskPoint:
            return "point";
        case SceneGoal::Kind::Joints:
            return "joints";
        case SceneGoal::Kind::None:
            break;
    }
    return "none";
}

/// {configuration, free, link, shape, obstacle, self, distance}: the first contact, or the nearest
/// pair when free (link, shape, obstacle and distance null when there is nothing to be near).
nlohmann::ordered_json reportJson(const Scene& scene, const ConfigurationReport& r) {
    nlohmann::ordered_json j;
    j["configuration"] = values(r.q);
    j["free"] = r.free;
    const Proximity* p = r.proximity ? &*r.proximity : nullptr;
    j["touching"] = p != nullptr && p->touching;
    j["link"] = p ? nlohmann::ordered_json(scene.shapeLinks().at(p->shape)) : nullptr;
    j["shape"] = p ? nlohmann::ordered_json(p->pair.first) : nullptr;
    j["obstacle"] = p ? nlohmann::ordered_json(p->pair.second) : nullptr;
    j["self"] = p != nullptr && p->pair.self;
    j["distance"] = p ? nlohmann::ordered_json(p->distance) : nullptr;
    return j;
}

/// "free, nearest LINK to "OBSTACLE" at D m" or "LINK touches "OBSTACLE" (depth D m)".
std::string reportText(const Scene& scene, const ConfigurationReport& r) {
    std::string out = r.free ? "free" : "NOT FREE";
    if (!r.proximity) return out + (r.free ? " (no obstacles)" : " (outside the validity checker's bounds)");
    const Proximity& p = *r.proximity;
    const std::string& link = scene.shapeLinks().at(p.shape);
    const std::string who = link + (p.pair.first == link ? "" : " (shape " + p.pair.first + ")");
    const std::string what = p.pair.self ? "link shape " + p.pair.second : "\"" + p.pair.second + "\"";
    if (p.touching) return out + ": " + who + " touches " + what + " (depth " + formatNumber(-p.distance, 4) + " m)";
    return out + ", nearest: " + who + " to " + what + " at " + formatNumber(p.distance, 4) + " m";
}

nlohmann::ordered_json toJson(const Scene& scene, const SceneCheck& c) {
    const TaskGrid& grid = scene.taskGrid();
    const Eigen::Vector2d gridMax = grid.origin() + grid.cellSize() * Eigen::Vector2d(grid.width(), grid.height());
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["arm"] = toString(scene.armType());
    j["dof"] = scene.dof();
    j["joint_names"] = scene.jointNames();
    j["graph"] = toString(scene.graphType());
    j["vertices"] = scene.vertexCount();
    j["obstacles"] = scene.world().obstacleCount();
    if (c.obstacles)
        j["obstacle_bounds"] = {{"min", values(c.obstacles->lo)}, {"max", values(c.obstacles->hi)}};
    else
        j["obstacle_bounds"] = nullptr;
    j["task_grid"] = {{"width", grid.width()},
                      {"height", grid.height()},
                      {"cell_size", grid.cellSize()},
                      {"min", values(grid.origin())},
                      {"max", values(gridMax)}};
    // Not known on a lattice whose cells are computed on first ask (environments/README.md).
    j["mapped_cells"] = scene.cellsEnumerated() ? nlohmann::ordered_json(scene.mappedCellCount()) : nullptr;
    j["base"] = values(c.base);
    j["reach"] = c.reach;
    j["reach_samples"] = kReachSamples;
    nlohmann::ordered_json start;
    start["configuration"] = values(scene.start());
    start["free"] = c.startFree;
    start["problem"] = c.startProblem ? nlohmann::ordered_json(*c.startProblem) : nlohmann::ordered_json(nullptr);
    start["vertex"] = scene.startVertex();
    start["vertex_configuration"] = values(scene.configuration(scene.startVertex()));
    if (c.start) start["contact"] = reportJson(scene, *c.start);
    j["start"] = std::move(start);
    nlohmann::ordered_json goal;
    goal["kind"] = goalKind(scene);
    if (scene.goal().kind == SceneGoal::Kind::TaskPoint) goal["point"] = values(scene.goal().point);
    if (scene.goal().kind == SceneGoal::Kind::Joints) goal["joints"] = values(scene.goal().joints);
    goal["configurations"] = c.goalConfigurations;
    goal["free_configurations"] = c.freeGoalConfigurations;
    goal["free"] = scene.hasGoal() ? nlohmann::ordered_json(c.goalFree()) : nlohmann::ordered_json(nullptr);
    if (c.start) {  // --goals
        nlohmann::ordered_json each = nlohmann::ordered_json::array();
        for (const ConfigurationReport& r : c.goals) each.push_back(reportJson(scene, r));
        goal["each"] = std::move(each);
    }
    j["goal"] = std::move(goal);
    nlohmann::ordered_json suggestions = nlohmann::ordered_json::array();
    for (const Suggestion& s : c.suggestions)
        suggestions.push_back({{"configuration", values(s.q)}, {"vertex", s.vertex}, {"distance", s.distance}});
    j["suggested_starts"] = std::move(suggestions);
    j["ok"] = c.ok();
    return j;
}

void printText(std::ostream& out, const Scene& scene, const SceneCheck& c) {
    std::string joints;
    for (const std::string& n : scene.jointNames()) joints += (joints.empty() ? "" : ", ") + n;
    out << "scene " << scene.name() << " (" << scene.path() << "): " << toString(scene.armType()) << " arm, "
        << scene.dof() << " joints (" << joints << "), " << toString(scene.graphType()) << " graph of "
        << scene.vertexCount() << " vertices\n";
    out << "obstacles     " << scene.world().obstacleCount();
    if (c.obstacles)
        out << ", bounding box x " << rangeText(c.obstacles->lo.x(), c.obstacles->hi.x()) << " y "
            << rangeText(c.obstacles->lo.y(), c.obstacles->hi.y()) << " z "
            << rangeText(c.obstacles->lo.z(), c.obstacles->hi.z()) << " m";
    out << '\n';
    const TaskGrid& grid = scene.taskGrid();
    const Eigen::Vector2d lo = grid.origin();
    const Eigen::Vector2d hi = lo + grid.cellSize() * Eigen::Vector2d(grid.width(), grid.height());
    out << "task grid     " << grid.width() << " x " << grid.height() << " cells of " << formatNumber(grid.cellSize())
        << " m, x " << rangeText(lo.x(), hi.x()) << " y " << rangeText(lo.y(), hi.y()) << "; "
        << (scene.cellsEnumerated() ? std::to_string(scene.mappedCellCount()) + " cells under some graph vertex"
                                    : std::string("cells under the lattice's vertices not counted (its task cells are "
                                                  "computed as the search touches them)"))
        << '\n';
    out << "reach         " << formatNumber(c.reach, 4) << " m from the base " << listOf(values(c.base))
        << " (largest tool distance over " << kReachSamples << " configurations sampled within the joint limits)\n";
    out << "start         " << listOf(values(scene.start())) << ": "
        << (c.startProblem ? "NOT USABLE: " + *c.startProblem : std::string("free")) << '\n';
    out << "goal          ";
    if (!scene.hasGoal())
        out << "none (cover only)\n";
    else if (scene.goal().kind == SceneGoal::Kind::Joints)
        out << "joints " << listOf(values(scene.goal().joints)) << ": " << (c.goalFree() ? "free" : "IN COLLISION")
            << '\n';
    else
        out << "point " << listOf(values(scene.goal().point)) << ": " << c.freeGoalConfigurations << " of "
            << c.goalConfigurations << " goal configurations free" << (c.goalFree() ? "" : " (IN COLLISION)") << '\n';
    if (c.start) {
        out << "start contact " << reportText(scene, *c.start) << '\n';
        if (!c.goals.empty()) out << "goal configurations (the first contact, or the nearest obstacle when free):\n";
        for (std::size_t i = 0; i < c.goals.size(); ++i)
            out << "  " << i + 1 << " " << listOf(values(c.goals[i].q)) << ": " << reportText(scene, c.goals[i])
                << '\n';
    }
    if (c.startProblem) {
        if (c.suggestions.empty()) {
            out << "no free graph vertex found near the start\n";
        } else {
            out << "free starts nearest the written one (graph vertices; paste one into the scene file):\n";
            for (const Suggestion& s : c.suggestions)
                out << "  start: " << listOf(values(s.q)) << "   # " << formatNumber(s.distance, 4)
                    << " from the written start\n";
        }
    }
    out << (c.ok() ? "ok: start and goal are free\n" : "not ok: the start or the goal is in collision (exit code 3)\n");
}

/// `sensorplan scene check FILE|NAME [--json]`.
class SceneCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        sub_ = app.add_subcommand("scene", "Inspect a scene file (scene check)");
        sub_->require_subcommand(1);
        check_ = sub_->add_subcommand(
            "check", "Report a scene's bounds, the arm's reach, and whether its start and goal are free");
        check_->add_option("scene", scene_, "Scene file (YAML, see environments/README.md) or a bundled scene name")
            ->required();
        check_->add_flag("--json", json_, "Print one JSON document instead of the report");
        check_->add_flag("--goals", goals_,
                         "For the start and every goal configuration: free, or which link touches which obstacle "
                         "(the first contact, with its depth); when free, the nearest link and obstacle");
        check_->footer(
            "Loads the scene even when its start is in collision, and checks the start and the goal configurations\n"
            "with the scene's ArmValidityChecker (what every planner senses through). When the start is not usable\n"
            "(in collision, or its straight motion to the nearest graph vertex collides) it suggests the nearest\n"
            "free graph vertices as start: lines to paste into the file.\n"
            "Exit code 0 when the start and the goal are free (a scene without a goal needs a free start only);\n"
            "3 when the start or the goal is in collision (the report is still printed); 2 for input that cannot\n"
            "be read (no such file or bundled scene, a bad field), with the message on stderr.\n"
            "JSON fields: scene, name, arm, dof, joint_names, graph, vertices, obstacles (count), obstacle_bounds\n"
            "{min, max} (x, y, z, m; null without obstacles), task_grid {width, height, cell_size, min, max},\n"
            "mapped_cells (null on a lattice above 2^22 vertices: its cells are not enumerated), base, reach (m,\n"
            "the largest tool distance from the base over reach_samples\n"
            "configurations sampled within the joint limits), reach_samples, start {configuration, free, problem\n"
            "(null or the message plan would give), vertex, vertex_configuration}, goal {kind (none, point,\n"
            "joints), point or joints, configurations, free_configurations, free (null without goal)},\n"
            "suggested_starts [{configuration, vertex, distance}] (empty unless the start is unusable), ok.\n"
            "With --goals also start.contact and goal.each [...], one per goal configuration, each {configuration,\n"
            "free, touching, link (its URDF link), shape, obstacle (or the other link shape when self), self,\n"
            "distance (m; when touching minus the penetration depth, 0 where FCL gives none: mesh against mesh)}:\n"
            "the first contact the collision world finds, or when free the nearest link shape and obstacle\n"
            "(allowed contacts left out; all null without obstacles).");
        return sub_;
    }

    int run() override {
        SceneLoadOptions options;
        options.requireFreeStart = false;
        const Scene scene = loadSceneArgument(scene_, options, "scene check");
        const SceneCheck c = checkScene(scene, goals_);
        if (json_)
            std::cout << toJson(scene, c).dump() << '\n';
        else
            printText(std::cout, scene, c);
        std::cout.flush();
        if (!std::cout) return 1;
        return c.ok() ? 0 : kCollisionExit;
    }

  private:
    CLI::App* sub_ = nullptr;
    CLI::App* check_ = nullptr;
    std::string scene_;
    bool json_ = false;
    bool goals_ = false;
};

}  // namespace

std::unique_ptr<Command> makeSceneCommand() {
    return std::make_unique<SceneCommand>();
}

}  // namespace sensorplan::cli
