#pragma once
/// @file A general serial chain of revolute and prismatic joints: forward kinematics of every link.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sensorplan/kinematics/JointLimits.h"

namespace sensorplan {

enum class JointType { Revolute, Prismatic };

/// One joint of a serial chain. The joint frame sits at @c origin in the frame of the parent link
/// (the previous joint's link, or the chain's base); the joint turns about (or slides along)
/// @c axis, given in the joint frame. The child link's frame is the joint frame moved by the
/// joint value, so link geometry is posed in the frame returned by SerialChain::linkFrames.
struct Joint {
    std::string name;  ///< for messages; may be empty
    JointType type = JointType::Revolute;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< non-zero; normalised by SerialChain
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< joint frame in the parent link frame, m
    JointLimits limits;                                        ///< rad (revolute) or m (prismatic)
};

/// Modified (Craig) Denavit-Hartenberg row of one joint: the joint frame is
/// Rot_x(alpha) * Trans_x(a) * Trans_z(d) * Rot_z(theta) in the parent frame and the joint moves
/// about (revolute) or along (prismatic) its z axis; theta (rad) and d (m) are the offsets at zero.
struct DhRow {
    double alpha = 0.0;  ///< rad
    double a = 0.0;      ///< m
    double d = 0.0;      ///< m
    double theta = 0.0;  ///< rad
    JointType type = JointType::Revolute;
    JointLimits limits;
};

/// A serial chain (6-DOF industrial arms, SCARA, planar arms): base frame, joints, tool offset.
/// Forward kinematics only; the collision world poses link geometry with linkFrames(). Inputs are
/// checked at construction and bad values throw std::invalid_argument naming the joint, the field
/// and the value (the scene loader wraps these into InputError with the file name).
class SerialChain {
  public:
    /// @throws std::invalid_argument for no joints, a zero or non-finite axis, a non-finite or
    ///         non-rigid origin, bad limits (see JointLimits::validate) or a continuous prismatic joint.
    explicit SerialChain(std::vector<Joint> joints, const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                         const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity());

    /// A chain from modified DH rows (one per joint); @p tool is the flange offset of the last link.
    static SerialChain fromDh(const std::vector<DhRow>& rows,
                              const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                              const Eigen::Isometry3d& tool = Eigen::Isometry3d::Identity());

    int dof() const { return static_cast<int>(joints_.size()); }
    const std::vector<Joint>& joints() const { return joints_; }
    const std::vector<JointLimits>& limits() const { return limits_; }
    const Eigen::Isometry3d& base() const { return base_; }
    const Eigen::Isometry3d& tool() const { return tool_; }

    /// True when every value of @p q is finite and inside its joint's limits.
    bool withinLimits(const Eigen::VectorXd& q) const;

    /// World pose of every link: frames[i] is the frame of the link moved by joint i,
    /// base * origin_0 * motion_0(q_0) * ... * origin_i * motion_i(q_i).
    /// @throws std::invalid_argument when q.size() != dof()
    std::vector<Eigen::Isometry3d> linkFrames(const Eigen::VectorXd& q) const;

    /// World pose of the tool: linkFrames(q).back() * tool.
    Eigen::Isometry3d endEffector(const Eigen::VectorXd& q) const;

  private:
    void checkSize(const Eigen::VectorXd& q) const;
    std::vector<Joint> joints_;
    std::vector<JointLimits> limits_;
    Eigen::Isometry3d base_;
    Eigen::Isometry3d tool_;
};

}  // namespace sensorplan
