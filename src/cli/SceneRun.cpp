#include "SceneRun.h"

#include "sensorplan/viz/SheetPicture.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "DataPath.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SensorBasedPlanner.h"
#include "sensorplan/scene/SceneOracle.h"

namespace sensorplan::cli {

namespace og = ompl::geometric;

std::string parseScenePlanner(const std::string& name, ProblemKind kind) {
    if (const PlannerEntry* e = findPlanner(name); e && e->accepts(kind)) return e->name;
    throw InputError("--planner \"" + name + "\": unknown planner for " +
                     (kind == ProblemKind::FindGoal ? "plan" : "cover") + "; accepted: " + plannerNameList(kind) +
                     " (case does not matter)");
}

std::string resolveScenePath(const std::string& scene) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(scene, ec) || scene.find('/') != std::string::npos) return scene;
    // A bare name: try the bundled scenes, else report the path as given (Scene::load names it).
    try {
        const fs::path dir = dataDirectory();
        for (const fs::path& candidate : {dir / scene, dir / (scene + ".yaml")})
            if (fs::is_regular_file(candidate, ec)) return candidate.string();
    } catch (const InputError&) {
    }
    return scene;
}

namespace {

std::string sensorBasedNames() {
    std::string names;
    for (const PlannerEntry& e : plannerRegistry())
        if (e.sensorBased) names += (names.empty() ? "" : ", ") + e.name;
    return names;
}

/// How @p problem senses, read off its SpaceInformation (after setup()).
std::string describeChecker(const OmplScene& problem, const Scene& scene) {
    const auto si = problem.setup->getSpaceInformation();
    const ompl::base::StateValidityChecker* svc = si->getStateValidityChecker().get();
    const ompl::base::MotionValidator* mv = si->getMotionValidator().get();
    const std::string states = svc == problem.checker.get() ? "ArmValidityChecker" : "another state validity checker";
    const std::string motions = dynamic_cast<const ompl::base::DiscreteMotionValidator*>(mv) != nullptr
                                    ? "OMPL's DiscreteMotionValidator"
                                    : "another motion validator";
    char b[256];
    std::snprintf(b, sizeof b, "%s through %s, a state every %.4g (scene resolution %.4g)", states.c_str(),
                  motions.c_str(), si->getStateSpace()->getLongestValidSegmentLength(), scene.resolution());
    return b;
}

}  // namespace

SceneRunReport runScene(const OmplScene& problem, const Scene& scene, const SceneRunSpec& spec) {
    namespace ob = ompl::base;
    SceneRunReport report;
    report.spec = spec;
    report.spec.planner = parseScenePlanner(spec.planner, spec.kind);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    const ob::PlannerPtr planner = makePlanner(report.spec.planner, problem, scene);
    const auto sensorBased = std::dynamic_pointer_cast<SensorBasedPlanner>(planner);
    report.sensorBased = sensorBased != nullptr;
    if (sensorBased) sensorBased->setMarking(toString(spec.marking));
    if (!sensorBased && !(spec.timeLimit > 0))  // a sampling planner never ends by itself
        throw InputError(report.spec.planner + " needs a time limit (--time SECONDS)");

    og::SimpleSetup& setup = *problem.setup;
    setup.setPlanner(planner);
    setup.setup();
    setup.getProblemDefinition()->clearSolutionPaths();
    report.checker = describeChecker(problem, scene);
    const ob::MotionValidatorPtr& mv = setup.getSpaceInformation()->getMotionValidator();
    mv->resetMotionCounter();
    const ob::PlannerTerminationCondition ptc = spec.timeLimit > 0
                                                    ? ob::timedPlannerTerminationCondition(spec.timeLimit)
                                                    : ob::plannerNonTerminatingCondition();
    // Counted exactly as `benchmark`'s CheckCountingPlanner counts: the solve() alone.
    problem.checker->resetStateChecks();
    const auto t0 = std::chrono::steady_clock::now();
    report.status = planner->solve(ptc);
    report.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.stateChecks = problem.checker->stateChecks();

    if (sensorBased) {
        if (report.status == ob::PlannerStatus::INVALID_START)
            throw InputError(scene.path() + ": " + report.spec.planner +
                             " cannot start: the start configuration is in collision or cannot reach a graph vertex");
        report.goalRefused = report.status == ob::PlannerStatus::INVALID_GOAL;
        report.result = sensorBased->lastResult();
        // Refused before moving: the arm stayed where it was, and the trajectory says so.
        if (report.goalRefused && report.result.trajectory.empty()) report.result.trajectory = {scene.startVertex()};
        report.motionChecks = sensorBased->motionChecks();
        report.planSeconds = report.result.planSeconds;
        std::vector<bool> seen(scene.taskGrid().cellCount(), false);
        for (VertexId v : report.result.trajectory)
            if (const std::optional<std::size_t> c = scene.cell(v); c && !seen[*c]) {
                seen[*c] = true;
                ++report.coveredCells;
            }
    } else {
        report.motionChecks = mv->getValidMotionCount() + mv->getInvalidMotionCount();
        report.invalidMotions = mv->getInvalidMotionCount();
        report.planSeconds = report.wallSeconds;
        report.exact = report.status == ob::PlannerStatus::EXACT_SOLUTION;
        report.approximate = report.status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
        if (const ob::PathPtr solution = setup.getProblemDefinition()->getSolutionPath()) {
            auto& path = static_cast<og::PathGeometric&>(*solution);  // getStates() is non-const in OMPL 1.5
            report.pathLength = path.length();
            const JointSpaceMapping mapping(setup.getStateSpace());
            for (const ob::State* state : path.getStates()) report.path.push_back(mapping.toVector(state));
        }
    }
    if (spec.oracle) report.reachableCells = reachableCells(scene);
    return report;
}

SceneRunReport runScene(const Scene& scene, const SceneRunSpec& spec) {
    const OmplScene problem = makeOmplScene(scene, spec.kind == ProblemKind::CoverGoal);
    return runScene(problem, scene, spec);
}

nlohmann::ordered_json toJson(const SceneRunReport& report, const Scene& scene) {
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    const SearchResult& r = report.result;
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["planner"] = report.spec.planner;
    j["problem"] = find ? "find-goal" : "cover-goal";
    j["marking"] = toString(report.spec.marking);
    j["arm"] = toString(scene.armType());
    j["graph"] = toString(scene.graphType());
    j["vertices"] = scene.vertexCount();
    // The vertex the run started from: the planner connects the start state to a nearest vertex,
    // which on a tie (a start midway between lattice values) may not be scene.startVertex().
    j["start_vertex"] = r.trajectory.empty() ? scene.startVertex() : r.trajectory.front();
    if (find)
        j["reached"] = r.reached;
    else
        j["reached"] = nullptr;
    j["unreachable"] = r.unreachable;  // the planner proves it (goal states all in collision, or by searching)
    j["stopped"] = r.stopped;
    j["goals_reached"] = r.goalsReached;
    j["moves"] = r.moves;
    j["failed_moves"] = r.failedMoves;
    j["marks"] = r.marks;
    j["state_checks"] = report.stateChecks;
    j["motion_checks"] = report.motionChecks;
    j["plan_seconds"] = r.planSeconds;
    j["wall_seconds"] = report.wallSeconds;
    j["visited_vertices"] = r.covered;
    if (!find) {
        j["covered_cells"] = report.coveredCells;
        if (report.reachableCells)
            j["reachable_cells"] = *report.reachableCells;
        else
            j["reachable_cells"] = nullptr;
        j["mapped_cells"] = scene.mappedCellCount();
    }
    nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
    for (VertexId v : r.trajectory) {
        const Eigen::VectorXd q = scene.configuration(v);
        trajectory.push_back(std::vector<double>(q.data(), q.data() + q.size()));
    }
    j["trajectory"] = std::move(trajectory);
    return j;
}

nlohmann::ordered_json toOmplJson(const SceneRunReport& report, const Scene& scene) {
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["planner"] = report.spec.planner;
    j["problem"] = report.spec.kind == ProblemKind::FindGoal ? "find-goal" : "cover-goal";
    j["reached"] = report.exact;
    j["approximate"] = report.approximate;
    j["unreachable"] = false;
    j["stopped"] = !report.exact;
    j["state_checks"] = report.stateChecks;
    j["motion_checks"] = report.motionChecks;
    j["plan_seconds"] = report.planSeconds;
    j["path_length"] = report.pathLength;
    nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
    for (const Eigen::VectorXd& q : report.path)
        trajectory.push_back(std::vector<double>(q.data(), q.data() + q.size()));
    j["trajectory"] = std::move(trajectory);
    return j;
}

void printSummary(std::ostream& out, const SceneRunReport& report, const Scene& scene) {
    if (!report.sensorBased) {
        out << "scene " << scene.name() << " (" << scene.path() << "): " << report.spec.planner
            << (report.exact         ? " reached the goal"
                : report.approximate ? " found only an approximate path"
                                     : " found no path")
            << " in " << report.planSeconds << " s\n"
            << "state checks " << report.stateChecks << ", motion checks " << report.motionChecks << ", path length "
            << report.pathLength << "\n"
            << "sensing: " << report.checker << '\n';
        return;
    }
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    const SearchResult& r = report.result;
    out << "scene " << scene.name() << " (" << scene.path() << "): " << toString(scene.armType()) << " arm, "
        << scene.dof() << " joints, " << toString(scene.graphType()) << " graph of " << scene.vertexCount()
        << " vertices\n";
    out << report.spec.planner << ' ' << (find ? "find-goal" : "cover-goal") << ": ";
    if (find)
        out << (r.reached                          ? "goal reached"
                : r.unreachable && report.goalRefused ? "goal proved unreachable: no goal configuration is free (checked before moving)"
                : r.unreachable                        ? "goal proved unreachable: no path on this graph"
                : report.goalRefused                   ? "goal refused: no goal configuration connects to the graph"
                                                       : "stopped");
    else
        out << "covered " << report.coveredCells << " task cells"
            << (report.reachableCells ? " of " + std::to_string(*report.reachableCells) + " reachable (oracle)" : "")
            << (r.stopped ? ", stopped" : "");
    out << '\n';
    char line[512];
    std::snprintf(line, sizeof line,
                  "moves %llu, failed moves %llu, marks %llu, motion checks %llu, state checks %llu\n"
                  "plan %.6f s (computation), %.6f s with sensing\n"
                  "sensing: %s\n",
                  static_cast<unsigned long long>(r.moves), static_cast<unsigned long long>(r.failedMoves),
                  static_cast<unsigned long long>(r.marks), static_cast<unsigned long long>(report.motionChecks),
                  static_cast<unsigned long long>(report.stateChecks), r.planSeconds, report.wallSeconds,
                  report.checker.c_str());
    out << line;
}

void drawScenePicture(const Scene& scene, const SceneRunReport& report, const std::string& path) {
    const SheetGraph* sheets = scene.sheetGraph();
    if (sheets == nullptr || sheets->arm().dof() != 2)
        throw InputError("--picture " + path + ": pictures are drawn for 2-link arms on sheet graphs only; " +
                         scene.path() + " is not one");
    if (!report.sensorBased)
        throw InputError("--picture " + path + ": pictures draw the runs of the sensor-based planners (" +
                         sensorBasedNames() + "), not " + report.spec.planner + "'s");
    viz::SheetPictureOptions o;
    o.title = scene.name() + ": " + report.spec.planner +
              (report.spec.kind == ProblemKind::CoverGoal ? " cover-goal" : " find-goal");
    if (report.spec.kind == ProblemKind::FindGoal && scene.hasGoal()) o.goalCell = scene.goal().cell;
    for (std::size_t i = 0; i < scene.world().obstacleCount(); ++i) {
        const fcl::AABBd& box = scene.world().obstacle(i).getAABB();
        o.footprints.emplace_back(Eigen::Vector2d(box.min_[0], box.min_[1]), Eigen::Vector2d(box.max_[0], box.max_[1]));
    }
    o.collides = [&scene](const Eigen::VectorXd& q) { return !scene.world().stateValid(q); };
    viz::drawSheetExploration(*sheets, report.result, o, path);
}

}  // namespace sensorplan::cli
