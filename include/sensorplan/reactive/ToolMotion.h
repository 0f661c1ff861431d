#pragma once
/// @file The SCARA's motors as the reactive controller drives them: tool position in, joints out (IK).
#include <optional>

#include <Eigen/Core>

#include "sensorplan/kinematics/PlanarArm.h"
#include "sensorplan/kinematics/ScaraArm.h"

namespace sensorplan {

/// Moves a SCARA's tool in its horizontal plane through the arm's inverse kinematics (ch. 4.3's two-link
/// solution): the quill (z) and the wrist stay at their start values and the elbow stays on the start's
/// side, so that a small step of the tool is a small step of the joints (no jump between the two IK
/// solutions). A position the arm cannot reach that way (out of reach, a joint limit) is refused.
class ToolMotion {
  public:
    /// @param start a configuration within the arm's limits. @throws std::invalid_argument otherwise.
    ToolMotion(const ScaraArm& arm, const Eigen::Vector4d& start);

    /// The joints that put the tool at @p p (world x, y, at the start's tool height), or none.
    std::optional<Eigen::Vector4d> solve(const Eigen::Vector2d& p) const;
    /// The tool's world (x, y) at @p q.
    Eigen::Vector2d tool(const Eigen::Vector4d& q) const;
    Elbow elbow() const { return elbow_; }
    /// World z of the tool, m.
    double height() const { return height_; }

  private:
    ScaraArm arm_;  // the scene's arm with its wrist unlimited: the wrist is held, not solved for
    double wrist_;
    double height_;
    Elbow elbow_;
};

}  // namespace sensorplan
