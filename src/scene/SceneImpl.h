#pragma once
/// @file Scene::Impl, shared by the files that build a Scene (Scene.cpp: kinematics, start and the
/// accessors; SceneWorld.cpp: the collision world; SceneGraph.cpp: task grid, graph, cells, goal).
/// Internal to src/scene.
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "LatticeCells.h"
#include "SceneSpec.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/cspace/ConfigurationGraph.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

namespace scene_detail {

inline std::string jointsText(const Eigen::VectorXd& q) {
    return listText(std::vector<double>(q.data(), q.data() + q.size()));
}

inline std::string pointText(const Eigen::Vector2d& p) {
    return listText({p.x(), p.y()});
}

inline std::string contactText(const Contact& c) {
    return c.self ? c.first + " touches " + c.second + " (self-collision)"
                  : c.first + " touches obstacle \"" + c.second + "\"";
}

inline std::string limitsText(const JointLimits& l) {
    return l.continuous ? "continuous" : "[" + formatNumber(l.lo) + ", " + formatNumber(l.hi) + "]";
}

}  // namespace scene_detail

using scene_detail::LinkSpec;
using scene_detail::SceneSpec;
using scene_detail::ShapeSpec;
using scene_detail::Where;

struct Scene::Impl {
    std::string path, name, description;
    ArmType armType = ArmType::Planar;
    std::vector<std::string> jointNames;
    std::vector<JointLimits> limits;
    std::optional<PlanarArm> planar;
    std::optional<ScaraArm> scara;
    std::optional<SerialChain> chain;

    std::optional<TaskGrid> grid;
    std::optional<ToolOrientation> coverOrientation;  ///< Scene::coverOrientation()
    double planeZ = 0.0;
    double heightTolerance = 0.0;

    std::shared_ptr<CollisionWorld> world;
    std::vector<std::string> shapeLinks;  ///< Scene::shapeLinks()
    double resolution = kDefaultResolution;

    SceneGraphType graphType = SceneGraphType::Sheets;
    /// The SheetGraph or JointLattice. Its joints are the arm's active ones, theta1 shifted by
    /// sheetYaw: graphJoints() and armJoints() translate.
    std::unique_ptr<ConfigurationGraph> configGraph;
    std::vector<int> active;
    double sheetYaw = 0.0;  // SCARA on sheets: base yaw added to theta1
    /// The vertices of each task cell, computed at load (cellsEnumerated()); empty otherwise.
    TaskGroups groups;
    /// A lattice above maxGraphVertices: each vertex's cell computed on first ask, memoised.
    std::unique_ptr<scene_detail::LazyCells> lazyCells;
    /// With lazyCells: "FILE:LINE: graph.steps: the lattice of N vertices ... is larger than ...",
    /// the start of every refusal of what needs every vertex's cell.
    std::string notEnumerated;

    Eigen::VectorXd start;
    VertexId startVertex = kNoVertex;
    std::optional<std::string> startProblem;  // SceneLoadOptions::requireFreeStart false only
    SceneGoal goal;
    std::vector<VertexId> goalVertices;
    std::vector<std::string> warnings;
    std::uint64_t maxGraphVertices = kMaxGraphVertices;  ///< SceneLoadOptions::maxGraphVertices
    /// forEachVertexNear's walk visits at most this many joint settings per maxGraphVertices.
    static constexpr std::uint64_t kNearWalkVisitsPerVertex = 16;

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
    std::optional<std::size_t> cell(VertexId v) const { return lazyCells ? lazyCells->cell(v) : groups.cellOf(v); }
    /// @throws InputError on a lazy lattice: notEnumerated, that @p what needs every vertex's cell,
    /// and what to do @p instead (if not empty) or fewer steps.
    void requireEnumeratedCells(const std::string& what, const std::string& instead = {}) const;
    /// The graph's vertices (a lattice too large for Graph::vertexCount() has idBound() of them).
    std::uint64_t vertexCount() const { return configGraph->vertexCount().value_or(configGraph->idBound()); }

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

    Eigen::Isometry3d toolFrame(const Eigen::VectorXd& q) const { return chain->endEffector(q); }

    /// The task cell @p q cleans: the cell under its tool point, none when cover.orientation is not met.
    std::optional<std::size_t> taskCell(const Eigen::VectorXd& q) const {
        if (coverOrientation && !coverOrientation->satisfiedBy(toolFrame(q).linear())) return std::nullopt;
        return cellUnder(toolPoint(q));
    }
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
    /// shapeLinks, and the spec's allowed contacts on the world (after addObstacles).
    void allowContacts(const SceneSpec& spec);
    void warnAboutMeshOutOfReach(const ShapeSpec& s, std::size_t obstacle);
    void buildGrid(const SceneSpec& spec);
    void buildGraph(const SceneSpec& spec);
    void buildSheets(const SceneSpec& spec);
    void buildLattice(const SceneSpec& spec);
    /// groups (eager) or lazyCells, by the graph's size.
    void buildCells(const SceneSpec& spec);
    void buildStart(const SceneSpec& spec, const SceneLoadOptions& options);
    void buildGoal(const SceneSpec& spec);
    /// The point goal's region as a box (world frame): its cell's square by the task plane's height
    /// band, or the cube about tolerance.position's ball.
    Eigen::AlignedBox3d goalBox() const;
    /// Calls @p f on each vertex (ascending) whose tool may lie in @p box: on a lattice those the
    /// pruned walk finds (latticeVerticesNear), on sheets every vertex. A superset of those whose
    /// tool the box holds: @p f checks each exactly.
    /// @throws InputError when the walk passes its bounds (kNearWalkVisitsPerVertex)
    void forEachVertexNear(const Eigen::AlignedBox3d& box, const std::function<void(VertexId)>& f) const;
    /// A point goal with an orientation or a position tolerance (or in a scene with
    /// cover.orientation): every vertex whose tool meets them (forEachVertexNear's, checked).
    std::vector<VertexId> poseGoalVertices() const;
    /// @throws InputError at the goal: no vertex meets it, with how near the vertices came.
    [[noreturn]] void failPoseGoal(const SceneSpec& spec) const;
    /// With cover.orientation: groups without the vertices whose tool is not so oriented.
    void keepOrientedCells();
    /// Where @p q's straight motion to @p target first touches something, for messages.
};

}  // namespace sensorplan
