/// @file SceneSpec -> Scene: kinematics, collision world, graph, start and goal, with the checks that
/// need them built (meshes load, start free and within limits, goal within reach, graph size).
#include "sensorplan/scene/Scene.h"

#include <fcl/geometry/shape/cylinder.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "LatticeCells.h"
#include "SceneSpec.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/cspace/ConfigurationGraph.h"

namespace sensorplan {

using scene_detail::kNoLatticeCell;
using scene_detail::LinkSpec;
using scene_detail::listText;
using scene_detail::SceneSpec;
using scene_detail::ShapeSpec;
using scene_detail::Where;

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

namespace {

std::string jointsText(const Eigen::VectorXd& q) {
    return listText(std::vector<double>(q.data(), q.data() + q.size()));
}

std::string pointText(const Eigen::Vector2d& p) {
    return listText({p.x(), p.y()});
}

std::string contactText(const Contact& c) {
    return c.self ? c.first + " touches " + c.second + " (self-collision)"
                  : c.first + " touches obstacle \"" + c.second + "\"";
}

std::string limitsText(const JointLimits& l) {
    return l.continuous ? "continuous" : "[" + formatNumber(l.lo) + ", " + formatNumber(l.hi) + "]";
}

}  // namespace

struct Scene::Impl {
    std::string path, name, description;
    ArmType armType = ArmType::Planar;
    std::vector<std::string> jointNames;
    std::vector<JointLimits> limits;
    std::optional<PlanarArm> planar;
    std::optional<ScaraArm> scara;
    std::optional<SerialChain> chain;

    std::optional<TaskGrid> grid;
    double planeZ = 0.0;
    double heightTolerance = 0.0;

    std::shared_ptr<CollisionWorld> world;
    double resolution = kDefaultResolution;

    SceneGraphType graphType = SceneGraphType::Sheets;
    /// The SheetGraph or JointLattice. Its joints are the arm's active ones, theta1 shifted by
    /// sheetYaw: graphJoints() and armJoints() translate.
    std::unique_ptr<ConfigurationGraph> configGraph;
    std::vector<int> active;
    double sheetYaw = 0.0;  // SCARA on sheets: base yaw added to theta1
    TaskGroups groups;      // the vertices of each task cell

    Eigen::VectorXd start;
    VertexId startVertex = kNoVertex;
    std::optional<std::string> startProblem;  // SceneLoadOptions::requireFreeStart false only
    SceneGoal goal;
    std::vector<VertexId> goalVertices;
    std::vector<std::string> warnings;
    std::uint64_t maxGraphVertices = kMaxGraphVertices;  ///< SceneLoadOptions::maxGraphVertices

    const Graph& graph() const { return *configGraph; }

    /// The arm's joints @p q (dof() values) as the graph's: the active joints, theta1 + sheetYaw.
    Eigen::VectorXd graphJoints(const Eigen::VectorXd& q) const {
        if (q.size() != static_cast<Eigen::Index>(limits.size()))
            throw std::invalid_argument("Scene: " + std::to_string(q.size()) + " joint values for an arm of " +
                                        std::to_string(limits.size()) + " joints");
        Eigen::VectorXd c(static_cast<Eigen::Index>(active.size()));
        for (std::size_t k = 0; k < active.size(); ++k) c[static_cast<Eigen::Index>(k)] = q[active[k]];
        if (sheetYaw != 0.0) c[0] += sheetYaw;
        return c;
    }

    /// The graph's joints @p c as the arm's, the joints the graph holds at their start values.
    Eigen::VectorXd armJoints(const Eigen::VectorXd& c) const {
        Eigen::VectorXd q = start;
        for (std::size_t k = 0; k < active.size(); ++k) q[active[k]] = c[static_cast<Eigen::Index>(k)];
        if (sheetYaw != 0.0) q[active[0]] = c[0] - sheetYaw;
        return q;
    }

    Eigen::VectorXd configuration(VertexId v) const { return armJoints(configGraph->configuration(v)); }
    VertexId nearestVertex(const Eigen::VectorXd& q) const { return configGraph->nearest(graphJoints(q)); }
    std::optional<std::size_t> cell(VertexId v) const { return groups.cellOf(v); }

    Eigen::Vector3d toolPoint(const Eigen::VectorXd& q) const {
        switch (armType) {
            case ArmType::Planar: {
                const Eigen::Vector2d p = planar->endEffector(q);
                return Eigen::Vector3d(p.x(), p.y(), 0.0);
            }
            case ArmType::Scara:
                if (q.size() != 4)
                    throw std::invalid_argument("Scene::toolPoint: " + std::to_string(q.size()) +
                                                " values for the 4 joints of a scara");
                return scara->endEffector(Eigen::Vector4d(q)).translation();
            case ArmType::Serial:
                return chain->endEffector(q).translation();
        }
        return Eigen::Vector3d::Zero();
    }

    std::optional<std::size_t> taskCell(const Eigen::VectorXd& q) const { return cellUnder(toolPoint(q)); }
    /// The task cell under tool point @p p, none when it is off the task plane's height band.
    std::optional<std::size_t> cellUnder(const Eigen::Vector3d& p) const {
        if (std::abs(p.z() - planeZ) > heightTolerance) return std::nullopt;
        return grid->cellOf(p.head<2>());
    }

    // ---- building
    void buildKinematics(const SceneSpec& spec);
    void buildWorld(const SceneSpec& spec);
    /// The arm's collision model without shapes: forward kinematics and wrapping joints.
    ArmCollisionModel armModel(const SceneSpec& spec) const;
    /// The file's link geometry on @p model (meshes through the world's cache).
    void addLinkShapes(const SceneSpec& spec, ArmCollisionModel& model) const;
    void addObstacles(const SceneSpec& spec);
    void warnAboutMeshOutOfReach(const ShapeSpec& s, std::size_t obstacle);
    void buildGrid(const SceneSpec& spec);
    void buildGraph(const SceneSpec& spec);
    void buildSheets(const SceneSpec& spec);
    void buildLattice(const SceneSpec& spec);
    void buildStart(const SceneSpec& spec, const SceneLoadOptions& options);
    void buildGoal(const SceneSpec& spec);
    /// Where @p q's straight motion to @p target first touches something, for messages.
};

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
                chain.emplace(std::move(joints), spec.base, spec.tool);
                break;
            }
        }
    } catch (const std::invalid_argument& e) {
        at.fail(e.what());
    }
}

void Scene::Impl::buildWorld(const SceneSpec& spec) {
    world = std::make_shared<CollisionWorld>();
    ArmCollisionModel model = armModel(spec);
    addLinkShapes(spec, model);
    for (const auto& [a, b] : spec.allowedPairs) model.allowCollision(a, b);
    world->setArm(std::move(model));
    world->setSelfCollision(spec.selfCollision);
    addObstacles(spec);
    resolution = spec.resolution;
}

ArmCollisionModel Scene::Impl::armModel(const SceneSpec& spec) const {
    const std::size_t dof = spec.links.size();
    ForwardKinematics fk;
    switch (spec.arm) {
        case ArmType::Planar:
            fk = [arm = *planar](const Eigen::VectorXd& q) { return arm.linkFrames(q); };
            break;
        case ArmType::Scara:
            fk = [arm = *scara](const Eigen::VectorXd& q) { return arm.linkFrames(Eigen::Vector4d(q)); };
            break;
        case ArmType::Serial:
            fk = [arm = *chain](const Eigen::VectorXd& q) { return arm.linkFrames(q); };
            break;
    }
    if (spec.fixedBaseLink)  // link 0 does not move
        fk = [chainFk = std::move(fk), base = spec.base](const Eigen::VectorXd& q) {
            LinkFrames frames = chainFk(q);
            frames.insert(frames.begin(), base);
            return frames;
        };
    ArmCollisionModel model(dof, spec.fixedBaseLink ? dof + 1 : dof, fk);
    std::vector<bool> wrap(dof, false);
    for (std::size_t i = 0; i < dof; ++i)
        wrap[i] = spec.links[i].limits.continuous && spec.links[i].type == JointType::Revolute;
    model.setWrap(wrap);
    return model;
}

namespace {

/// A capsule without from/to runs along the link (planar, scara links 1-2) or to the next joint
/// (serial); the scara quill and tool have no such axis. @return its end points in the link frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> capsuleEnds(const SceneSpec& spec, std::size_t link, const ShapeSpec& s) {
    if (s.hasEnds) return {s.from, s.to};
    const LinkSpec& l = spec.links[link];
    if (spec.arm == ArmType::Planar || (spec.arm == ArmType::Scara && link < 2))
        return {Eigen::Vector3d::Zero(), Eigen::Vector3d(l.length, 0.0, 0.0)};
    if (spec.arm == ArmType::Serial)
        return {Eigen::Vector3d::Zero(),
                link + 1 < spec.links.size() ? spec.links[link + 1].origin.translation() : spec.tool.translation()};
    s.where.fail("a capsule on the " + l.name + " has no default axis: give from: [x, y, z] and to: [x, y, z]");
}

/// Adds the link shape @p s to @p model on link @p link, named @p shapeName; a capsule runs from
/// @p ends.first to @p ends.second.
void addLinkShape(std::size_t link, const ShapeSpec& s, const std::string& shapeName,
                  const std::pair<Eigen::Vector3d, Eigen::Vector3d>& ends, ArmCollisionModel& model,
                  const std::shared_ptr<MeshCache>& cache) {
    switch (s.kind) {
        case ShapeSpec::Kind::Capsule:
            model.addCapsuleBetween(link, s.radius, ends.first, ends.second, shapeName);
            break;
        case ShapeSpec::Kind::Box:
            model.addBox(link, s.size, s.pose, shapeName);
            break;
        case ShapeSpec::Kind::Sphere:
            model.addSphere(link, s.radius, s.pose, shapeName);
            break;
        case ShapeSpec::Kind::Cylinder:
            model.addShape(link, std::make_shared<fcl::Cylinderd>(s.radius, s.length), s.pose, shapeName);
            break;
        case ShapeSpec::Kind::Mesh:
            model.addMesh(link, s.file, s.scale, s.pose, shapeName, cache, s.convention);
            break;
    }
}

}  // namespace

void Scene::Impl::addLinkShapes(const SceneSpec& spec, ArmCollisionModel& model) const {
    std::size_t shapes = 0;
    // The shapes of spec.links[specLink] (or of the URDF base link) on the model's link modelLink.
    auto add = [&](std::size_t modelLink, std::size_t specLink, const std::vector<ShapeSpec>& geometry,
                   const std::string& linkName) {
        for (std::size_t k = 0; k < geometry.size(); ++k) {
            const ShapeSpec& s = geometry[k];
            const std::string shapeName =
                !s.name.empty() ? s.name : (geometry.size() == 1 ? linkName : linkName + "#" + std::to_string(k + 1));
            std::pair<Eigen::Vector3d, Eigen::Vector3d> ends(s.from, s.to);
            if (s.kind == ShapeSpec::Kind::Capsule) ends = capsuleEnds(spec, specLink, s);
            try {
                addLinkShape(modelLink, s, shapeName, ends, model, world->meshCache());
            } catch (const InputError& e) {
                (s.kind == ShapeSpec::Kind::Mesh ? s.fileWhere : s.where).fail(e.what());
            }
            ++shapes;
        }
    };
    const std::size_t first = spec.fixedBaseLink ? 1 : 0;
    if (spec.fixedBaseLink) add(0, 0, spec.baseGeometry, spec.baseLinkName);  // a URDF has no capsules
    for (std::size_t i = 0; i < spec.links.size(); ++i) add(i + first, i, spec.links[i].geometry, spec.links[i].name);
    if (shapes == 0 && !spec.urdfPath.empty())
        spec.armWhere.fail("no link on the chain in " + spec.urdfPath +
                           " has a <collision>, so nothing of the arm can touch anything");
    if (shapes == 0)
        spec.armWhere.fail(
            "no link has a geometry, so nothing of the arm can touch anything; give at least one "
            "link a geometry (e.g. geometry: [{type: capsule, radius: 0.2}])");
}

void Scene::Impl::addObstacles(const SceneSpec& spec) {
    for (const ShapeSpec& s : spec.obstacles) {
        try {
            switch (s.kind) {
                case ShapeSpec::Kind::Box:
                    world->addBox(s.size, s.pose, s.name);
                    break;
                case ShapeSpec::Kind::Cylinder:
                    world->addCylinder(s.radius, s.length, s.pose, s.name);
                    break;
                case ShapeSpec::Kind::Sphere:
                    world->addSphere(s.radius, s.pose, s.name);
                    break;
                case ShapeSpec::Kind::Mesh:
                    warnAboutMeshOutOfReach(s, world->addMesh(s.file, s.pose, s.scale, s.name, s.convention));
                    break;
                case ShapeSpec::Kind::Capsule:  // refused by the parser
                    throw std::logic_error("Scene: a capsule obstacle got past the parser");
            }
        } catch (const InputError& e) {
            (s.kind == ShapeSpec::Kind::Mesh ? s.fileWhere : s.where).fail(e.what());
        }
    }
}

namespace {

/// An upper bound on how far any point of the arm's geometry gets from the base frame's origin, m:
/// every joint's offset and a prismatic joint's whole travel, plus the farthest any shape reaches
/// from its link frame (FCL's bounding radius about the shape's AABB centre).
double reachBound(const SerialChain& chain, const ArmCollisionModel& model) {
    double joints = 0.0;
    for (const Joint& j : chain.joints()) {
        joints += j.origin.translation().norm();
        if (j.type == JointType::Prismatic) joints += std::max(std::abs(j.limits.lo), std::abs(j.limits.hi));
    }
    double shapes = 0.0;
    for (const LinkShape& s : model.shapes())
        shapes = std::max(shapes, (s.offset * s.geometry->aabb_center).norm() + s.geometry->aabb_radius);
    return joints + shapes;
}

/// How far the arm's shapes stick out of their link frames' plane (z = 0 in each link frame), m:
/// for a planar arm, whose link frames all lie in z = 0, half the slab its geometry sweeps (the
/// corners of each shape's local AABB, placed in its link frame).
double planeHalfThickness(const ArmCollisionModel& model) {
    double t = 0.0;
    for (const LinkShape& s : model.shapes()) {
        const fcl::AABBd& box = s.geometry->aabb_local;
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d local((corner & 1) ? box.max_.x() : box.min_.x(),
                                        (corner & 2) ? box.max_.y() : box.min_.y(),
                                        (corner & 4) ? box.max_.z() : box.min_.z());
            t = std::max(t, std::abs((s.offset * local).z()));
        }
    }
    return t;
}

std::string pointText(const Eigen::Vector3d& p) {
    return listText({p.x(), p.y(), p.z()});
}

std::string boxText(const Eigen::AlignedBox3d& b) {
    return pointText(b.min()) + " .. " + pointText(b.max());
}

}  // namespace

void Scene::Impl::warnAboutMeshOutOfReach(const ShapeSpec& s, std::size_t obstacle) {
    // A mesh in other units, another up axis (convention) or a wrong pose usually lands where the arm
    // never goes; the scene is still valid (the obstacle just never touches), so this is a warning.
    const Eigen::AlignedBox3d box = world->obstacleBounds(obstacle);
    const Eigen::Vector3d base = chain->base().translation();
    const double reach = reachBound(*chain, world->arm());
    const std::string what = "mesh obstacle \"" + world->obstacleName(obstacle) + "\" (" + s.file + ", convention " +
                             toString(s.convention) + ", bounds " + boxText(box) + ")";
    const std::string hint = "; check its units and scale, its xyz/rpy and its convention (ros or ompl_app)";
    if (box.exteriorDistance(base) > reach) {
        warnings.push_back(s.fileWhere.prefix() + what + " lies wholly outside the arm's reach (" +
                           formatNumber(reach, 4) + " m around the base at " + pointText(base) + ")" + hint);
        return;
    }
    if (armType == ArmType::Planar) {
        const double t = planeHalfThickness(world->arm());
        if (box.min().z() > base.z() + t || box.max().z() < base.z() - t)
            warnings.push_back(s.fileWhere.prefix() + what +
                               " does not cross the planar arm's plane z = " + formatNumber(base.z()) +
                               " (its links reach " + formatNumber(t, 4) + " m off it)" + hint);
    }
}

void Scene::Impl::buildGrid(const SceneSpec& spec) {
    try {
        grid.emplace(spec.gridCentred
                         ? TaskGrid::centredOn(spec.gridOrigin, spec.gridWidth, spec.gridHeight, spec.cellSize)
                         : TaskGrid(spec.gridWidth, spec.gridHeight, spec.gridOrigin, spec.cellSize));
    } catch (const std::invalid_argument& e) {
        spec.gridWhere.fail(e.what());
    }
    planeZ = spec.planeZ;
    heightTolerance = spec.heightTolerance;
}

void Scene::Impl::buildGraph(const SceneSpec& spec) {
    graphType = spec.graph;
    if (spec.graph == SceneGraphType::Sheets)
        buildSheets(spec);
    else
        buildLattice(spec);
    // The scene's task map is forward kinematics, safe to call on every hardware thread: on a
    // lattice of 2 M vertices this is most of the load time. A serial chain's lattice is walked
    // link frame by link frame (LatticeCells.h), giving the same cells at a fraction of the cost.
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    if (armType == ArmType::Serial && spec.graph == SceneGraphType::Lattice && grid->cellCount() < kNoLatticeCell) {
        const auto& lattice = static_cast<const JointLattice&>(*configGraph);
        const std::vector<std::uint32_t> cells = scene_detail::latticeToolCells(
            *chain, lattice, active, start, [this](const Eigen::Vector3d& p) { return cellUnder(p); }, threads);
        groups = TaskGroups(grid->cellCount(), lattice.idBound());
        for (std::size_t v = 0; v < cells.size(); ++v)
            if (cells[v] != kNoLatticeCell) groups.add(v, cells[v]);
    } else {
        groups = *configGraph->taskGroups([this](const Eigen::VectorXd& c) { return taskCell(armJoints(c)); },
                                          grid->cellCount(), {}, threads);
    }
    if (graph().vertexCount().value_or(0) == 0)
        spec.graphWhere.fail(
            "the graph has no vertices: no task cell centre of task_grid is within the arm's reach "
            "and joint limits");
    const auto& cells = groups.groups();
    if (std::all_of(cells.begin(), cells.end(), [](const auto& g) { return g.empty(); }))
        spec.gridWhere.fail("no configuration of the graph puts the tool in any of the " +
                            std::to_string(grid->cellCount()) +
                            " task cells (at the task plane's height): nothing to reach or cover");
}

void Scene::Impl::buildSheets(const SceneSpec& spec) {
    const std::size_t dof = spec.links.size();
    const bool planarOk = spec.arm == ArmType::Planar && (dof == 2 || dof == 3);
    if (!planarOk && spec.arm != ArmType::Scara)
        spec.graphWhere.fail(std::string("type sheets needs a 2- or 3-link planar arm or a scara (the thesis's IK "
                                         "sheets, ch. 4.3-4.4); this is a ") +
                             std::to_string(dof) + "-joint " + toString(spec.arm) + " arm: use type: lattice");
    if (spec.arm == ArmType::Scara) {
        const Eigen::Vector3d zAxis = spec.base.linear().col(2);
        if (!zAxis.isApprox(Eigen::Vector3d::UnitZ(), 1e-9))
            spec.baseWhere.fail(
                "a scara on sheets must stand upright (its task plane is the world's x-y plane); "
                "only a yaw is allowed in rpy");
    }
    if (spec.sheets.phiSamples != PlanarArm::kDefaultPhiSamples && dof != 3)
        spec.graphWhere.fail("phi_samples is for 3-link arms only");
    const std::uint64_t sheetCount = dof == 3 ? 2 * static_cast<std::uint64_t>(spec.sheets.phiSamples) : 2;
    if (static_cast<std::uint64_t>(grid->cellCount()) * sheetCount > maxGraphVertices)
        spec.gridWhere.fail("graph too large: " + std::to_string(grid->cellCount()) + " task cells x " +
                            std::to_string(sheetCount) + " sheets may give more than the " +
                            std::to_string(maxGraphVertices) + " vertices a scene may hold; use fewer cells");
    try {
        if (spec.arm == ArmType::Planar) {
            configGraph = std::make_unique<SheetGraph>(*grid, *planar, spec.sheets);
            for (std::size_t i = 0; i < dof; ++i) active.push_back(static_cast<int>(i));
        } else {
            const Eigen::Matrix3d r = spec.base.linear();
            sheetYaw = std::atan2(r(1, 0), r(0, 0));
            JointLimits t1 = spec.links[0].limits;
            if (t1.continuous)
                t1 = JointLimits::unlimited(t1.lo + sheetYaw);
            else
                t1 = JointLimits::bounded(t1.lo + sheetYaw, t1.hi + sheetYaw);
            const PlanarArm arm({spec.links[0].length, spec.links[1].length}, {t1, spec.links[1].limits},
                                Eigen::Vector2d(spec.base.translation().head<2>()));
            configGraph = std::make_unique<SheetGraph>(*grid, arm, spec.sheets);
            active = {0, 1};
        }
    } catch (const std::invalid_argument& e) {
        spec.graphWhere.fail(e.what());
    }
}

void Scene::Impl::buildLattice(const SceneSpec& spec) {
    const std::size_t dof = spec.links.size();
    std::vector<JointLimits> lim;
    std::vector<int> steps;
    long double product = 1.0L;
    std::vector<double> stepsAsNumbers;
    for (std::size_t i = 0; i < dof; ++i) {
        stepsAsNumbers.push_back(spec.steps[i]);
        product *= static_cast<long double>(spec.steps[i]);
        if (spec.steps[i] < 2) continue;
        active.push_back(static_cast<int>(i));
        lim.push_back(spec.links[i].limits);
        steps.push_back(spec.steps[i]);
    }
    if (active.empty())
        spec.stepsWhere.fail(
            "every joint has 1 step (held at its start value): the lattice would have one vertex "
            "and nothing could move; give the joints that should move 2 or more steps");
    if (product > static_cast<long double>(maxGraphVertices)) {
        spec.stepsWhere.fail("lattice too large: steps " + listText(stepsAsNumbers) + " give " +
                             formatNumber(static_cast<double>(product), 3) + " vertices, more than the " +
                             std::to_string(maxGraphVertices) +
                             " a scene may hold (cover goals, task cells and the oracle touch every vertex); "
                             "use fewer steps, or 1 step for joints that may stay put");
    }
    try {
        configGraph = std::make_unique<JointLattice>(lim, steps);
    } catch (const std::invalid_argument& e) {
        spec.stepsWhere.fail(e.what());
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

void Scene::Impl::buildGoal(const SceneSpec& spec) {
    goal.kind = spec.goal;
    const Where& at = spec.goalWhere;
    if (spec.goal == SceneGoal::Kind::None) return;
    if (spec.goal == SceneGoal::Kind::TaskPoint) {
        goal.point = spec.goalPoint;
        const std::optional<std::size_t> c = grid->cellOf(goal.point);
        if (!c) {
            const Eigen::Vector2d lo = grid->origin();
            const Eigen::Vector2d hi = lo + grid->cellSize() * Eigen::Vector2d(grid->width(), grid->height());
            at.fail(pointText(goal.point) + " lies outside the task grid (x in [" + formatNumber(lo.x()) + ", " +
                    formatNumber(hi.x()) + "), y in [" + formatNumber(lo.y()) + ", " + formatNumber(hi.y()) + "))");
        }
        goal.cell = *c;
        goalVertices = groups.group(*c);
        if (goalVertices.empty())
            at.fail(pointText(goal.point) + " (task cell " + grid->describe(*c) + ", centre " +
                    pointText(grid->center(*c)) + ") is out of reach: " +
                    (graphType == SceneGraphType::Sheets
                         ? std::string("no IK solution inside the joint limits")
                         : std::string("no lattice vertex puts the tool in that cell (within the height band)")) +
                    ", so the graph has no goal vertex");
        return;
    }
    goal.joints = spec.goalJoints;
    for (Eigen::Index i = 0; i < goal.joints.size(); ++i) {
        const std::size_t j = static_cast<std::size_t>(i);
        Where w = at;
        w.field += "[" + std::to_string(i) + "]";
        if (!limits[j].contains(goal.joints[i]))
            w.fail("joint " + jointNames[j] + " = " + formatNumber(goal.joints[i]) + " is outside its limits " +
                   limitsText(limits[j]));
        if (std::find(active.begin(), active.end(), static_cast<int>(i)) == active.end() &&
            std::abs(goal.joints[i] - start[i]) > 1e-9)
            w.fail("joint " + jointNames[j] + " is held at its start value " + formatNumber(start[i]) +
                   " by the graph, so the goal cannot ask " + formatNumber(goal.joints[i]));
    }
    const VertexId v = nearestVertex(goal.joints);
    if (v == kNoVertex) at.fail(jointsText(goal.joints) + " is out of reach: the graph has no vertex");
    goalVertices = {v};
}

// ---- Scene

Scene::Scene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

static_assert(SceneLoadOptions{}.maxGraphVertices == Scene::kMaxGraphVertices,
              "SceneLoadOptions::maxGraphVertices defaults to the largest graph a scene may hold");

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
const TaskGrid& Scene::taskGrid() const {
    return *impl_->grid;
}
std::optional<std::size_t> Scene::taskCell(const Eigen::VectorXd& q) const {
    return impl_->taskCell(q);
}
const CollisionWorld& Scene::world() const {
    return *impl_->world;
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
    return impl_->graph().vertexCount().value_or(0);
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
bool Scene::cellMapped(std::size_t cell) const {
    return !impl_->groups.group(cell).empty();
}
std::size_t Scene::mappedCellCount() const {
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
    return Problem::coverGoal(impl_->startVertex, GoalSet::fromGroups(impl_->groups.groups()));
}

}  // namespace sensorplan
