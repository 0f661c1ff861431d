#pragma once
/// @file An arm run seen from above, as both the task picture (--picture) and the viewer (--viewer)
/// draw it: configurations as all joints, the arm's outline, an OMPL path interpolated in joint space.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/runs/ArmRun.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan::cli {

/// A configuration of the graph's joints (an OMPL state over activeJoints()) or of all joints, as
/// all joints (the inactive ones at the scene's start). @throws std::logic_error for any other size.
Eigen::VectorXd fullConfiguration(const Scene& scene, const Eigen::VectorXd& q);

/// The arm at @p q seen from above (world x, y): base, every joint, the tool point.
std::vector<Eigen::Vector2d> armOutline(const Scene& scene, const Eigen::VectorXd& q);

/// The straight joint-space motion @p a -> @p b (the short way round on continuous joints) in
/// steps of at most @p step (rad or m), appended to @p out: b included, a not.
void interpolateMotion(const Scene& scene, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step,
                       std::vector<Eigen::VectorXd>& out);

/// Rad or m between the drawn states of a motion (an OMPL path, the start's connection): both draw it so.
inline constexpr double kDrawnMotionStep = 0.05;

/// Where a sensor-based run starts: the start as the scene writes it, the graph vertex the scene
/// loader connects it to (Scene::startVertex(), the trajectory's first entry) and the straight
/// joint-space motion between them that the loader checked, as the tool points along it (the
/// written start's first, the vertex's last; interpolated at kDrawnMotionStep). The written start
/// need not be a vertex: both the picture and the viewer draw all three.
struct StartConnection {
    Eigen::VectorXd written, vertex;
    std::vector<Eigen::Vector2d> toolPath;
    /// false when the written start is its vertex (nothing to draw beyond the start).
    bool moves = false;
};
StartConnection startConnection(const Scene& scene);

/// "SCENE: PLANNER find-goal" (or cover-goal): the top line of both.
std::string runTitle(const Scene& scene, const ArmRunRecord& report);

/// A find-goal run's goal on the task plane: its cell (a task-point goal) or the tool point at the
/// goal joints; neither for a cover-goal run or a scene without a goal.
struct TaskGoal {
    std::optional<std::size_t> cell;
    std::optional<Eigen::Vector2d> point;
};
TaskGoal taskGoal(const Scene& scene, const ArmRunRecord& report);

/// A sensor-based run in one line: moves, failed moves, cells cleaned (of the reachable ones when
/// the oracle ran), and how it ended.
std::string agentRunCaption(const ArmRunRecord& report);

}  // namespace sensorplan::cli
