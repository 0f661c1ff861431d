#pragma once
/// @file An arm run seen from above, as both the task picture (--picture) and the viewer (--viewer)
/// draw it: configurations as all joints, the arm's outline, an OMPL path interpolated in joint space.
#include <vector>

#include <Eigen/Core>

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

}  // namespace sensorplan::cli
