#pragma once
/// @file The parsed, type- and range-checked contents of a scene file, before anything is built.
/// Internal to src/scene. Each item keeps its Where so that errors found while building (a mesh that
/// does not load, a start in collision, a goal out of reach) still name the file, line and field.
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "YamlField.h"
#include "sensorplan/collision/TriangleMesh.h"
#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/kinematics/JointLimits.h"
#include "sensorplan/kinematics/SerialChain.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan::scene_detail {

/// A collision shape of a link or an obstacle.
struct ShapeSpec {
    enum class Kind { Capsule, Box, Sphere, Cylinder, Mesh };
    Kind kind = Kind::Box;
    Where where;       ///< the shape's map
    std::string name;  ///< as written, or a default naming the field
    double radius = 0.0;
    double length = 0.0;                             ///< cylinder
    Eigen::Vector3d size = Eigen::Vector3d::Ones();  ///< box, m
    bool hasEnds = false;                            ///< capsule from/to given
    Eigen::Vector3d from = Eigen::Vector3d::Zero();  ///< capsule, link frame, m
    Eigen::Vector3d to = Eigen::Vector3d::Zero();
    std::string file;                                        ///< mesh: resolved path
    Where fileWhere;                                         ///< mesh: the file field
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();         ///< mesh
    MeshConvention convention = MeshConvention::Ros;         ///< mesh: how its axes are read
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the link frame or the world
    std::string link;  ///< link geometry: the link it belongs to (a URDF link behind fixed joints); "" for its LinkSpec
};

/// A link allowed to touch scene objects (allowed_contacts, or an SRDF <disable_collisions> naming
/// an obstacle): every shape of the link, against every obstacle of that name.
struct ContactSpec {
    Where where;
    std::string link;
    std::string object;
    std::vector<std::size_t> obstacles;  ///< indices into SceneSpec::obstacles, resolved by parseScene
};

/// An SRDF <group_state>: joint values by joint name (start: NAME, goal: {state: NAME}).
struct NamedState {
    Where where;  ///< the SRDF file and line
    std::string name;
    std::string group;
    std::vector<std::pair<std::string, double>> joints;
};

/// One link with the joint that moves it (planar and SCARA: arm.links[i]; serial: arm.joints[i]).
struct LinkSpec {
    Where where;
    std::string name;       ///< link name for contacts ("link1", "tool", a serial joint's name)
    std::string jointName;  ///< joint name for messages
    double length = 0.0;    ///< planar links, SCARA links 1 and 2
    JointLimits limits;
    JointType type = JointType::Revolute;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< serial
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< serial
    std::vector<ShapeSpec> geometry;
};

/// arm.tool: rigid geometry fixed to a link, and (on the chain's last link) the task point, its tip.
struct ToolSpec {
    bool defined = false;
    Where where;
    std::string name = "tool";  ///< the tool's link name (shapeLinks, allowed_contacts)
    std::string link;  ///< the link it is fixed to; "" for the chain's last (tip_link, a serial arm's last joint)
    Where linkWhere;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< the tool frame in the link's frame
    bool hasTip = false;
    Eigen::Vector3d tip = Eigen::Vector3d::Zero();  ///< the task point in the tool frame
    Where tipWhere;
    std::vector<ShapeSpec> geometry;  ///< in the tool frame
};

struct SceneSpec {
    std::string path;
    std::string name;
    std::string description;

    ArmType arm = ArmType::Planar;
    Where armWhere;
    std::vector<LinkSpec> links;
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    Where baseWhere;
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  ///< the tool frame in the last link's frame
    ToolSpec toolSpec;                                       ///< arm.tool's link, tip and geometry
    bool selfCollision = false;

    /// URDF arms (UrdfArm.h): the file, and a collision link that does not move, the base link with
    /// the links fixed to it, posed at @c base; the collision model's link 0, links[i] its link i + 1.
    std::string urdfPath;
    bool fixedBaseLink = false;
    std::string baseLinkName;
    std::vector<ShapeSpec> baseGeometry;
    /// Collision-model link pairs never tested for self-collision (SRDF, disabled_collisions).
    std::vector<std::pair<std::size_t, std::size_t>> allowedPairs;
    std::vector<NamedState> namedStates;  ///< the SRDF's group states, in file order
    std::string srdfPath;

    std::vector<ShapeSpec> obstacles;
    std::vector<ContactSpec> allowedContacts;
    /// The names an allowed contact may give as its link: every link of a URDF (those off the chain
    /// have no shapes here), else the links' names. Filled by the arm's parser.
    std::vector<std::string> linkNames;

    Where gridWhere;
    Eigen::Vector2d gridOrigin = Eigen::Vector2d::Zero();  ///< lower-left corner, or the centre
    bool gridCentred = false;
    int gridWidth = 0;
    int gridHeight = 0;
    double cellSize = 1.0;
    double planeZ = 0.0;
    double heightTolerance = std::numeric_limits<double>::infinity();

    SceneGraphType graph = SceneGraphType::Sheets;
    Where graphWhere;
    SheetGraphOptions sheets;
    std::vector<int> steps;  ///< lattice, one per joint
    Where stepsWhere;
    bool anchorAtStart = false;  ///< lattice: anchor: start (the lattice shifted so the start is a vertex)

    double resolution = Scene::kDefaultResolution;

    Eigen::VectorXd start;
    Where startWhere;

    SceneGoal::Kind goal = SceneGoal::Kind::None;
    Eigen::Vector2d goalPoint = Eigen::Vector2d::Zero();
    Eigen::VectorXd goalJoints;
    Where goalWhere;
    bool goalHasZ = false;  ///< point: [x, y, z]
    double goalZ = 0.0;
    std::optional<double> goalPositionTolerance;
    std::optional<ToolOrientation> goalOrientation;
    Where goalOrientationWhere;

    std::optional<ToolOrientation> coverOrientation;  ///< cover.orientation
    Where coverWhere;
};

/// Parses and checks a scene document (types, ranges, keys, counts); nothing is loaded or built.
/// @throws InputError naming the file, line, field and value.
SceneSpec parseScene(const std::string& text, const std::string& path);

/// Rotation from roll, pitch, yaw (rad): Rz(yaw) Ry(pitch) Rx(roll), as URDF.
Eigen::Matrix3d rpyRotation(const Eigen::Vector3d& rpy);

}  // namespace sensorplan::scene_detail
