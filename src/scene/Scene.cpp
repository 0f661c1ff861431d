/// @file SceneSpec -> Scene: the file read, then kinematics, collision world (SceneWorld.cpp), grid,
/// graph, cells and goal (SceneGraph.cpp) and start, with the checks that need them built (meshes
/// load, start free and within limits, goal within reach, graph size); and Scene's accessors.
#include "sensorplan/scene/Scene.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "SceneImpl.h"
#include "sensorplan/core/Error.h"

namespace sensorplan {

using scene_detail::contactText;
using scene_detail::jointsText;
using scene_detail::limitsText;

const char* toString(ArmType type) {
    switch (type) {
        case ArmType::Planar:
            return "planar";
        case ArmType::Scara:
            return "scara";
        case ArmType::Serial:
            return "serial";
    }
    return "?";
}

const char* toString(SceneGraphType type) {
    switch (type) {
        case SceneGraphType::Sheets:
            return "sheets";
        case SceneGraphType::Lattice:
            return "lattice";
    }
    return "?";
}

void Scene::Impl::buildKinematics(const SceneSpec& spec) {
    armType = spec.arm;
    const Where& at = spec.armWhere;
    for (const LinkSpec& l : spec.links) {
        jointNames.push_back(l.jointName);
        limits.push_back(l.limits);
    }
    try {
        switch (spec.arm) {
            case ArmType::Planar: {
                if (std::abs(spec.base.translation().z()) > 1e-12 ||
                    !spec.base.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12))
                    spec.baseWhere.fail(
                        "a planar arm lives in the z = 0 plane: its base may only move in x and y (give xyz: [x, y, "
                        "0] and no rpy)");
                std::vector<double> lengths;
                for (const LinkSpec& l : spec.links) lengths.push_back(l.length);
                planar.emplace(lengths, limits, Eigen::Vector2d(spec.base.translation().head<2>()));
                chain.emplace(planar->toSerialChain());
                break;
            }
            case ArmType::Scara: {
                ScaraParameters p;
                p.a1 = spec.links[0].length;
                p.a2 = spec.links[1].length;
                p.theta1 = spec.links[0].limits;
                p.theta2 = spec.links[1].limits;
                p.z = spec.links[2].limits;
                p.wrist = spec.links[3].limits;
                p.base = spec.base;
                scara.emplace(p);
                chain.emplace(scara->toSerialChain());
                break;
            }
            case ArmType::Serial: {
                std::vector<Joint> joints;
                for (const LinkSpec& l : spec.links) {
                    Joint j;
                    j.name = l.jointName;
                    j.type = l.type;
                    j.axis = l.axis;
                    j.origin = l.origin;
                    j.limits = l.limits;
                    joints.push_back(j);
                }
                // The task point: the tool frame's origin, or its tip (arm.tool.tip).
                Eigen::Isometry3d tool = spec.tool;
                if (spec.toolSpec.hasTip) tool.translate(spec.toolSpec.tip);
                chain.emplace(std::move(joints), spec.base, tool);
                break;
            }
        }
    } catch (const std::invalid_argument& e) {
        at.fail(e.what());
    }
}

void Scene::Impl::buildStart(const SceneSpec& spec, const SceneLoadOptions& options) {
    // A start that collides is an InputError, or (options.requireFreeStart false) the first such
    // message kept in startProblem; the limits are checked either way.
    auto unusable = [&](const std::string& problem) {
        if (options.requireFreeStart) spec.startWhere.fail(problem);
        if (startProblem) return;
        try {
            spec.startWhere.fail(problem);
        } catch (const InputError& e) {
            startProblem = e.what();
        }
    };
    start = spec.start;
    for (Eigen::Index i = 0; i < start.size(); ++i) {
        const JointLimits& l = limits[static_cast<std::size_t>(i)];
        if (!l.contains(start[i])) {
            Where w = spec.startWhere;
            w.field += "[" + std::to_string(i) + "]";
            w.fail("joint " + jointNames[static_cast<std::size_t>(i)] + " = " + formatNumber(start[i]) +
                   " is outside its limits " + limitsText(l));
        }
    }
    // One check of the start and of its motion to the nearest vertex, walked from the start: the
    // start itself is its first state (the only one when the start is a vertex).
    startVertex = nearestVertex(start);
    const Eigen::VectorXd snapped = configuration(startVertex);
    MotionStop stop;
    const bool free = world->motionFree(start, snapped, resolution, &stop);
    if (!free && stop.firstContactStep == 0)
        unusable("the start " + jointsText(start) + " is in collision: " + contactText(stop.contact));
    if (armType == ArmType::Scara && graphType == SceneGraphType::Sheets) {
        const Eigen::Vector3d p = toolPoint(start);
        if (std::abs(p.z() - planeZ) > heightTolerance)
            unusable("the tool is at z = " + formatNumber(p.z()) +
                     ", outside the task plane band z = " + formatNumber(planeZ) + " +- " +
                     formatNumber(heightTolerance) + " (on sheets the quill stays at its start height)");
    }
    if (!free && stop.firstContactStep > 0)
        unusable("the straight motion from the start " + jointsText(start) + " to the nearest graph vertex " +
                 graph().describe(startVertex) + " " + jointsText(snapped) + " collides: " + contactText(stop.contact) +
                 "; move the start onto a free graph vertex");
}

// ---- Scene

Scene::Scene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

static_assert(SceneLoadOptions{}.maxGraphVertices == Scene::kMaxGraphVertices,
              "SceneLoadOptions::maxGraphVertices defaults to the largest graph a scene enumerates at load");

Scene Scene::load(const std::string& path, const SceneLoadOptions& options) {
    // What the file is, before reading it: a folder, a FIFO or a device is no scene file (and
    // /dev/zero or a pipe would be read forever), nor is one larger than any scene.
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st))
        throw InputError(
            path + ": cannot open the scene file: " + (ec ? ec.message() : std::string("No such file or directory")));
    if (fs::is_directory(st)) throw InputError(path + ": is a folder, not a scene file");
    if (!fs::is_regular_file(st)) throw InputError(path + ": is not a regular file (a scene is a YAML file)");
    const std::uintmax_t bytes = fs::file_size(path, ec);
    if (!ec && bytes > kMaxSceneBytes)
        throw InputError(path + ": " + std::to_string(bytes) + " bytes, larger than any scene file (at most " +
                         std::to_string(kMaxSceneBytes) + ")");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the scene file: " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot read the scene file");
    return fromYaml(text.str(), path, options);
}

Scene Scene::fromYaml(const std::string& text, const std::string& path, const SceneLoadOptions& options) {
    const SceneSpec spec = scene_detail::parseScene(text, path);
    auto impl = std::make_unique<Impl>();
    impl->path = spec.path;
    impl->name = spec.name;
    impl->description = spec.description;
    impl->buildKinematics(spec);
    impl->buildWorld(spec);
    impl->buildGrid(spec);
    impl->start = spec.start;  // configuration() fills held joints from it while the graph is built
    impl->maxGraphVertices = std::min(options.maxGraphVertices, kMaxGraphVertices);
    impl->buildGraph(spec);
    impl->buildStart(spec, options);
    impl->buildGoal(spec);
    impl->world->resetCounters();
    return Scene(std::move(impl));
}

const std::string& Scene::path() const {
    return impl_->path;
}
const std::string& Scene::name() const {
    return impl_->name;
}
const std::string& Scene::description() const {
    return impl_->description;
}
ArmType Scene::armType() const {
    return impl_->armType;
}
int Scene::dof() const {
    return static_cast<int>(impl_->limits.size());
}
const std::vector<std::string>& Scene::jointNames() const {
    return impl_->jointNames;
}
const std::vector<JointLimits>& Scene::limits() const {
    return impl_->limits;
}
const std::vector<std::string>& Scene::warnings() const {
    return impl_->warnings;
}
const SerialChain& Scene::chain() const {
    return *impl_->chain;
}
const PlanarArm* Scene::planarArm() const {
    return impl_->planar ? &*impl_->planar : nullptr;
}
const ScaraArm* Scene::scaraArm() const {
    return impl_->scara ? &*impl_->scara : nullptr;
}
Eigen::Vector3d Scene::toolPoint(const Eigen::VectorXd& q) const {
    return impl_->toolPoint(q);
}
Eigen::Isometry3d Scene::toolFrame(const Eigen::VectorXd& q) const {
    if (q.size() != dof())
        throw std::invalid_argument("Scene::toolFrame: " + std::to_string(q.size()) + " values for an arm of " +
                                    std::to_string(dof()) + " joints");
    return impl_->toolFrame(q);
}
const std::optional<ToolOrientation>& Scene::coverOrientation() const {
    return impl_->coverOrientation;
}
const TaskGrid& Scene::taskGrid() const {
    return *impl_->grid;
}
std::optional<std::size_t> Scene::taskCell(const Eigen::VectorXd& q) const {
    return impl_->taskCell(q);
}
const CollisionWorld& Scene::world() const {
    return *impl_->world;
}
const std::vector<std::string>& Scene::shapeLinks() const {
    return impl_->shapeLinks;
}
std::shared_ptr<const CollisionWorld> Scene::sharedWorld() const {
    return impl_->world;
}
double Scene::resolution() const {
    return impl_->resolution;
}
SceneGraphType Scene::graphType() const {
    return impl_->graphType;
}
const Graph& Scene::graph() const {
    return impl_->graph();
}
const SheetGraph* Scene::sheetGraph() const {
    return dynamic_cast<const SheetGraph*>(impl_->configGraph.get());
}
const JointLattice* Scene::lattice() const {
    return dynamic_cast<const JointLattice*>(impl_->configGraph.get());
}
const std::vector<int>& Scene::activeJoints() const {
    return impl_->active;
}
std::uint64_t Scene::vertexCount() const {
    return impl_->vertexCount();
}
Eigen::VectorXd Scene::configuration(VertexId v) const {
    return impl_->configuration(v);
}
VertexId Scene::nearestVertex(const Eigen::VectorXd& q) const {
    return impl_->nearestVertex(q);
}
std::optional<std::size_t> Scene::cell(VertexId v) const {
    return impl_->cell(v);
}
double Scene::taskHeight() const {
    return impl_->planeZ;
}
bool Scene::cellsEnumerated() const {
    return impl_->lazyCells == nullptr;
}
void Scene::requireEnumeratedCells(const std::string& what) const {
    impl_->requireEnumeratedCells(what);
}
std::size_t Scene::cellsComputed() const {
    return impl_->lazyCells ? impl_->lazyCells->memoised() : static_cast<std::size_t>(impl_->vertexCount());
}
bool Scene::cellMapped(std::size_t cell) const {
    if (impl_->lazyCells) throw std::logic_error("Scene::cellMapped: " + impl_->notEnumerated);
    return !impl_->groups.group(cell).empty();
}
std::size_t Scene::mappedCellCount() const {
    if (impl_->lazyCells) throw std::logic_error("Scene::mappedCellCount: " + impl_->notEnumerated);
    return impl_->groups.mappedCellCount();
}
const Eigen::VectorXd& Scene::start() const {
    return impl_->start;
}
VertexId Scene::startVertex() const {
    return impl_->startVertex;
}
const std::optional<std::string>& Scene::startProblem() const {
    return impl_->startProblem;
}
const SceneGoal& Scene::goal() const {
    return impl_->goal;
}

const std::vector<VertexId>& Scene::goalVertices() const {
    if (!hasGoal())
        throw std::logic_error("Scene::goalVertices: " + impl_->path + " has no goal (check hasGoal() first)");
    return impl_->goalVertices;
}

std::vector<Eigen::VectorXd> Scene::goalConfigurations() const {
    std::vector<Eigen::VectorXd> out;
    for (VertexId v : goalVertices()) out.push_back(configuration(v));
    return out;
}

Problem Scene::findGoalProblem() const {
    GoalSet goals;
    goals.addGroup(goalVertices());
    return Problem::findGoal(impl_->startVertex, std::move(goals));
}

Problem Scene::coverGoalProblem() const {
    impl_->requireEnumeratedCells("cover");
    return Problem::coverGoal(impl_->startVertex, GoalSet::fromGroups(impl_->groups.groups()));
}

}  // namespace sensorplan