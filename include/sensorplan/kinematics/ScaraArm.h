#pragma once
/// @file SCARA arm: two planar revolute joints, a prismatic z joint and a wrist rotation.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sensorplan/kinematics/JointLimits.h"
#include "sensorplan/kinematics/PlanarArm.h"
#include "sensorplan/kinematics/SerialChain.h"

namespace sensorplan {

/// Parameters of a SCARA arm. All axes are parallel to the base frame's z axis.
struct ScaraParameters {
    double a1 = 1.0;                                         ///< m, > 0: shoulder to elbow
    double a2 = 1.0;                                         ///< m, > 0: elbow to quill
    JointLimits theta1;                                      ///< rad, shoulder
    JointLimits theta2;                                      ///< rad, elbow
    JointLimits z = JointLimits::bounded(0.0, 1.0);          ///< m, quill travel along base +z; not continuous
    JointLimits wrist;                                       ///< rad, tool rotation about z
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< base frame in the world
};

/// A SCARA solution inside the limits.
struct ScaraSolution {
    Eigen::Vector4d q;  ///< (theta1 rad, theta2 rad, z m, wrist rad)
    Elbow elbow = Elbow::Up;
};

/// A SCARA arm. q = (theta1, theta2, z, wrist). In the base frame the tool sits at
/// (a1 cos t1 + a2 cos(t1 + t2), a1 sin t1 + a2 sin(t1 + t2), z) with yaw t1 + t2 + wrist.
/// The planar part uses the two-link IK of ch. 4.3 (both elbows).
class ScaraArm {
  public:
    /// @throws std::invalid_argument naming the field and value for a bad length or limits.
    explicit ScaraArm(const ScaraParameters& parameters);

    const ScaraParameters& parameters() const { return p_; }
    std::vector<JointLimits> limits() const { return {p_.theta1, p_.theta2, p_.z, p_.wrist}; }
    bool withinLimits(const Eigen::Vector4d& q) const;

    /// World pose of the tool.
    Eigen::Isometry3d endEffector(const Eigen::Vector4d& q) const;
    /// World frames of link 1 (x along it), link 2 (x along it), the quill (at the end of link 2,
    /// raised by z) and the tool (the quill turned by the wrist): the same frames as toSerialChain().
    std::vector<Eigen::Isometry3d> linkFrames(const Eigen::Vector4d& q) const;

    /// Solutions for the tool at world position @p position with yaw @p yaw (rad, about the base
    /// z axis from the base x axis), Up first; empty when out of reach or outside the limits.
    std::vector<ScaraSolution> inverse(const Eigen::Vector3d& position, double yaw) const;

    SerialChain toSerialChain() const;

  private:
    ScaraParameters p_;
};

}  // namespace sensorplan
