#pragma once
/// @file A scene file (YAML) turned into what a sensor-based arm search needs: arm, world, graph,
/// start and goals (thesis ch. 3.4, 4.3-4.5, 7.4.6). The file format is environments/README.md.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/cspace/TaskGrid.h"
#include "sensorplan/graph/Graph.h"
#include "sensorplan/kinematics/JointLimits.h"
#include "sensorplan/kinematics/PlanarArm.h"
#include "sensorplan/kinematics/ScaraArm.h"
#include "sensorplan/kinematics/SerialChain.h"
#include "sensorplan/search/GoalSet.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan {

/// The scene's collision world (sensorplan/collision/CollisionWorld.h, FCL): included only by
/// those who check against it, so that Scene.h does not pull FCL in.
class CollisionWorld;

/// The arm kinds a scene file can describe (arm.type).
enum class ArmType {
    Planar,  ///< N revolute joints about z in the z = 0 plane (thesis ch. 4.3-4.4)
    Scara,   ///< theta1, theta2, quill z, wrist (the ch. 3.4 lab robot)
    Serial,  ///< any chain of revolute / prismatic joints (e.g. a 6-DOF industrial arm)
};

/// The graph a scene searches (graph.type).
enum class SceneGraphType {
    Sheets,   ///< SheetGraph: the thesis's IK sheets over the task grid (planar 2-/3-link, SCARA)
    Lattice,  ///< JointLattice over the joint ranges (any arm)
};

const char* toString(ArmType type);
const char* toString(SceneGraphType type);

/// A tool orientation and its angle tolerance (goal.orientation, cover.orientation): a whole
/// rotation (rpy) or only the direction of the tool frame's z axis (axis).
struct ToolOrientation {
    enum class Kind { Rotation, Axis };
    Kind kind = Kind::Axis;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< Rotation: the tool frame's, in the world
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< Axis: where the tool's z axis points (unit)
    double angle = 0.0;                                      ///< tolerance, rad, in [0, pi]

    /// How far the tool frame's rotation @p r is from this orientation, rad: the angle of the
    /// rotation between them (Rotation) or between the tool's z axis and axis (Axis).
    double error(const Eigen::Matrix3d& r) const {
        if (kind == Kind::Axis) return std::acos(std::clamp(r.col(2).dot(axis), -1.0, 1.0));
        return Eigen::AngleAxisd(Eigen::Matrix3d(r.transpose() * rotation)).angle();
    }
    bool satisfiedBy(const Eigen::Matrix3d& r) const { return error(r) <= angle; }
};

/// The goal a scene names (goal: point or joints), if any.
struct SceneGoal {
    enum class Kind { None, TaskPoint, Joints };
    Kind kind = Kind::None;
    Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< TaskPoint: in the task plane (world x, y), m
    std::size_t cell = 0;                             ///< TaskPoint: the task cell holding point
    Eigen::VectorXd joints;                           ///< Joints: as written, rad / m (or an SRDF state's)
    /// TaskPoint with tolerance.position: the goal is the ball of that radius (m) about position
    /// (point with z, or task_grid.z) instead of the task cell.
    std::optional<double> positionTolerance;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// TaskPoint: only configurations whose tool frame has this orientation are goals.
    std::optional<ToolOrientation> orientation;
};

/// How Scene::load() treats the start.
struct SceneLoadOptions {
    /// true (default): a start in collision, whose straight motion to its nearest graph vertex
    /// collides, or (SCARA on sheets) whose tool is outside the task plane band is an InputError.
    /// false: the scene loads anyway and Scene::startProblem() holds that message; such a scene
    /// can be inspected (`sensorplan scene check`) but must not be searched from its start.
    bool requireFreeStart = true;
    /// The largest graph whose every vertex a scene maps to its task cell at load, vertices:
    /// Scene::kMaxGraphVertices (the default) or less. A larger sheet graph is refused ("graph too
    /// large") before it is built; a larger lattice loads with its task cells computed on first ask
    /// (Scene::cellsEnumerated() false), and what needs every vertex's cell is refused on it; a point
    /// goal's walk there visits at most 16 settings per vertex of this limit and finds at most this
    /// many goal vertices. The fuzz targets lower it: under their instrumentation mapping a million
    /// vertices takes minutes.
    std::uint64_t maxGraphVertices = std::uint64_t{1} << 22;
};

/// A loaded and validated scene (thesis ch. 4.5's problem set-up).
///
/// Holds the arm's kinematics, the CollisionWorld (obstacles plus the arm's link shapes), the search
/// graph (SheetGraph or JointLattice), the map from vertices to joint configurations and task cells,
/// the start vertex (the graph vertex nearest the start configuration, reached by a checked straight
/// motion), the find-goal goals (one goal group: every vertex of the goal cell, i.e. all its IK
/// solutions, ch. 4.5) and the cover-goal goals (one group per task cell, ch. 7.4.5).
///
/// A vertex's task cell is the cell under the tool point (the planar end effector, the SCARA tool, or
/// the serial chain's tool frame) in the task grid plane; for SCARA and serial arms a tool point
/// farther than task_grid.height_tolerance from task_grid.z maps onto no cell. On a lattice, joints
/// given 1 step are held at their start values; configuration() fills them in.
///
/// Validation happens in load(): every mistake throws InputError naming the file, the line, the field
/// (a YAML path such as arm.links[1].length) and the value. The world is static and shared, so
/// several searches may run on one Scene, also concurrently (each with its own sensor).
class Scene {
  public:
    /// Largest graph whose task cells are computed at load, every vertex's (sheet graphs: the largest
    /// a scene may hold, "graph too large"). A lattice may be larger, up to JointLattice::kIdLimit
    /// (2^62) vertices; its cells are then computed on first ask and memoised, so its memory grows with
    /// the vertices the search touches. On such a lattice what needs every cell is refused with an
    /// InputError naming this limit and the lattice's size: cover (coverGoalProblem()). A point goal's
    /// vertices are found there by a pruned walk of the lattice (at most 16 settings per vertex of
    /// this limit visited). mappedCellCount() and cellMapped() are not known there.
    static constexpr std::uint64_t kMaxGraphVertices = std::uint64_t{1} << 22;
    /// motion.resolution when the file gives none (rad or m per checked step).
    static constexpr double kDefaultResolution = 0.02;
    /// The range of `motion: resolution` (rad or m between checked states): below 1e-4 a motion
    /// of a full turn takes more than 60,000 checks, above 1 a motion is checked at its ends only.
    static constexpr double kMinResolution = 1e-4, kMaxResolution = 1.0;
    /// The largest size, radius, length or cell size a scene may give (m): a box of 1e308 m around
    /// the arm is in FCL no contact at all, which would switch the sensor off.
    static constexpr double kMaxSize = 1e4;
    /// The largest mesh scale factor.
    static constexpr double kMaxScale = 1e6;
    /// The largest scene file (bytes): a scene is a page of YAML; anything larger is refused unread.
    static constexpr std::uintmax_t kMaxSceneBytes = 16u << 20;

    /// Reads and validates a scene file; meshes are found relative to its folder.
    /// @throws InputError (file, line, field, value) for every mistake in the file or its meshes.
    static Scene load(const std::string& path, const SceneLoadOptions& options = {});
    /// The same from text; @p path names it in messages and anchors relative mesh files.
    static Scene fromYaml(const std::string& text, const std::string& path, const SceneLoadOptions& options = {});

    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    ~Scene();

    // ---- what the file says
    const std::string& path() const;
    /// name: from the file, else the file name without folder and extension.
    const std::string& name() const;
    const std::string& description() const;
    /// What the scene says that is legal but probably not meant, one message each naming the file,
    /// line and field (the CLI prints them to stderr): a mesh obstacle wholly outside the arm's reach
    /// or, for a planar arm, off its plane (wrong units, pose or mesh convention).
    const std::vector<std::string>& warnings() const;

    // ---- the arm
    ArmType armType() const;
    int dof() const;
    /// Joint names for messages and output ("joint1", "theta1", "z", a serial joint's name, ...).
    const std::vector<std::string>& jointNames() const;
    const std::vector<JointLimits>& limits() const;
    /// The arm as a serial chain (every type has one; planar and SCARA convert theirs).
    const SerialChain& chain() const;
    /// @return the planar arm (arm.type planar), else nullptr.
    const PlanarArm* planarArm() const;
    /// @return the SCARA arm (arm.type scara), else nullptr.
    const ScaraArm* scaraArm() const;
    /// World position of the tool point at @p q, m. @throws std::invalid_argument for a wrong size.
    Eigen::Vector3d toolPoint(const Eigen::VectorXd& q) const;
    /// World pose of the tool frame at @p q (the chain's end effector: translation toolPoint(), and
    /// the rotation goal and cover orientations are measured on). @throws as toolPoint()
    Eigen::Isometry3d toolFrame(const Eigen::VectorXd& q) const;

    // ---- the task space
    const TaskGrid& taskGrid() const;
    /// The task cell under the tool at @p q, or std::nullopt (outside the grid or the height band).
    std::optional<std::size_t> taskCell(const Eigen::VectorXd& q) const;
    /// The task plane's height (task_grid.z, default 0), m: where the tool cleans.
    double taskHeight() const;
    /// cover.orientation: a configuration cleans its task cell only with the tool so oriented (the
    /// task cells of cell(), taskCell() and the cover problem count only such configurations).
    const std::optional<ToolOrientation>& coverOrientation() const;
    /// True when some graph vertex maps onto task cell @p cell. @throws std::out_of_range for a bad
    ///        cell; std::logic_error when !cellsEnumerated()
    bool cellMapped(std::size_t cell) const;

    // ---- the world (the "sensor"'s truth)
    const CollisionWorld& world() const;
    /// The link each of world().arm().shapes() belongs to, in shape order: the scene file's link
    /// name, or for a URDF arm the URDF link (one behind fixed joints keeps its own name).
    const std::vector<std::string>& shapeLinks() const;
    /// For OMPL adapters (ArmValidityChecker takes a shared world).
    std::shared_ptr<const CollisionWorld> sharedWorld() const;
    /// Largest joint step between checked configurations of a motion, rad or m.
    double resolution() const;

    // ---- the graph
    SceneGraphType graphType() const;
    const Graph& graph() const;
    /// @return the sheet graph (graph.type sheets), else nullptr. Its configurations are of the
    ///         planar part only (for SCARA: theta1 measured from world x); use configuration().
    const SheetGraph* sheetGraph() const;
    /// @return the lattice (graph.type lattice), else nullptr. It spans activeJoints() only.
    const JointLattice* lattice() const;
    /// Joints the graph moves, in joint order; the others stay at their start values.
    const std::vector<int>& activeJoints() const;
    /// The graph's vertices (also for a lattice too large for Graph::vertexCount(): its idBound()).
    std::uint64_t vertexCount() const;
    /// Full joint configuration of vertex @p v (dof() values). @pre graph().isVertex(v)
    Eigen::VectorXd configuration(VertexId v) const;
    /// The graph vertex nearest the joint configuration @p q (dof() values; the joints the graph
    /// holds are ignored), in the graph's sense (SheetGraph::nearest, JointLattice::nearest).
    /// @throws std::invalid_argument for a wrong size or a non-finite value.
    VertexId nearestVertex(const Eigen::VectorXd& q) const;
    /// Task cell of vertex @p v, or std::nullopt. @pre graph().isVertex(v)
    /// On a lattice above kMaxGraphVertices computed on first ask (the same forward kinematics the
    /// load-time map does, so the same cell) and memoised; safe to call from several threads.
    std::optional<std::size_t> cell(VertexId v) const;
    /// True when every vertex's task cell was computed at load (vertexCount() <= kMaxGraphVertices,
    /// or SceneLoadOptions::maxGraphVertices); false on a larger lattice (cells on first ask).
    bool cellsEnumerated() const;
    /// @throws InputError when !cellsEnumerated(), naming the file, graph.steps, the lattice's size,
    ///         the limit and that @p what (e.g. "cover") needs the task cell of every vertex.
    void requireEnumeratedCells(const std::string& what) const;
    /// Vertices whose task cell has been computed: vertexCount() when cellsEnumerated(), else the
    /// vertices cell() was asked about so far (what the lazy map holds).
    std::size_t cellsComputed() const;
    /// Number of task cells at least one vertex maps onto (what coverage can hope for at most).
    /// @throws std::logic_error when !cellsEnumerated() (check it first)
    std::size_t mappedCellCount() const;

    // ---- start and goal
    /// The start configuration as written.
    const Eigen::VectorXd& start() const;
    /// The graph vertex the search starts from (nearest to start(); the snapping motion is checked).
    VertexId startVertex() const;
    /// Loaded with SceneLoadOptions::requireFreeStart false: why the start is unusable (the message
    /// load() would have thrown), else std::nullopt.
    const std::optional<std::string>& startProblem() const;
    const SceneGoal& goal() const;
    bool hasGoal() const { return goal().kind != SceneGoal::Kind::None; }
    /// Goal vertices: the one group of the goal cell (every vertex mapping onto it) or the vertex
    /// nearest the goal joints. @throws std::logic_error when the scene has no goal (check hasGoal()).
    const std::vector<VertexId>& goalVertices() const;
    /// goalVertices() as joint configurations (e.g. for OMPL's TaskSpaceGoal).
    std::vector<Eigen::VectorXd> goalConfigurations() const;
    /// The find-goal problem from startVertex() to the goal group (ch. 4.5). @throws as goalVertices()
    Problem findGoalProblem() const;
    /// The cover-goal problem: one group per task cell, the start's cell covered from the outset.
    /// @throws InputError when !cellsEnumerated() (as requireEnumeratedCells("cover"))
    Problem coverGoalProblem() const;

  private:
    struct Impl;
    explicit Scene(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace sensorplan
