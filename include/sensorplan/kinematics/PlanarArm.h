#pragma once
/// @file Planar N-link arm: forward kinematics, and the thesis's analytic IK for 2 and 3 links (ch. 4.3-4.4).
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sensorplan/kinematics/JointLimits.h"
#include "sensorplan/kinematics/SerialChain.h"

namespace sensorplan {

/// The two branches of two-link inverse kinematics (thesis fig. 4-2): elbow up has theta2 < 0,
/// elbow down theta2 > 0. For a 3-link arm the elbow is that of links 1 and 2.
enum class Elbow : std::uint8_t { Up = 0, Down = 1 };

/// "up" or "down".
const char* toString(Elbow elbow);

/// One raw solution of two-link IK, before joint limits.
struct TwoLinkSolution {
    double theta1 = 0.0;  ///< rad, in (-pi, pi]
    double theta2 = 0.0;  ///< rad, in [-pi, pi]; <= 0 for Elbow::Up, >= 0 for Elbow::Down
    Elbow elbow = Elbow::Up;
    bool theta1Free = false;  ///< target at the base (r = 0, only when a1 = a2): every theta1 solves it
};

/// Two-link inverse kinematics, eqs. 4.1-4.3, for a target @p g relative to the base. Returns
/// both branches (Up first) when |a1 - a2| <= |g| <= a1 + a2 (up to a relative slack of 1e-12),
/// nothing otherwise. On the singular circles r = a1 + a2 (theta2 = 0) and r = |a1 - a2|
/// (theta2 = -pi / +pi) the two branches coincide in the arm's pose and both are returned. At
/// r = 0 theta1 is free and reported as 0 with theta1Free set.
/// theta1 is computed as atan2(g_y, g_x) - atan2(a2 sin theta2, a1 + a2 cos theta2), which is eq.
/// 4.3 with the thesis's typo in cos theta1 corrected ((a1 + a2 cos theta2) g_x + a2 sin theta2 g_y).
/// @pre a1 > 0, a2 > 0
std::vector<TwoLinkSolution> solveTwoLink(double a1, double a2, const Eigen::Vector2d& g);

/// An IK solution of a planar arm inside the joint limits, tagged with its sheet.
struct PlanarIkSolution {
    Eigen::VectorXd q;  ///< rad; each angle as returned by JointLimits::fitAngle
    Elbow elbow = Elbow::Up;
    int phiIndex = 0;  ///< 3-link: phi = 2 pi phiIndex / phiSamples; 2-link: 0
};

/// A planar arm of N revolute joints in the z = 0 plane: link i of length a_i turns about the
/// world z axis at joint i; joint 0 sits at the base. Angles are relative (theta_i measured from
/// link i-1), so the end effector is at base + sum_i a_i (cos, sin)(theta_1 + ... + theta_i).
/// Inverse kinematics exists for 2 links (eqs. 4.1-4.3, both elbows) and for 3 links with the
/// tool angle phi = theta1 + theta2 + theta3 sampled at 2 pi k / phiSamples, k = 0..phiSamples-1
/// (eqs. 4.6-4.7; the thesis's 0, pi/4, ..., 7 pi/4 for 8 samples). Solutions outside the
/// limits are dropped.
class PlanarArm {
  public:
    static constexpr int kDefaultPhiSamples = 8;

    /// @param lengths link lengths, m, each positive and finite
    /// @param limits one per link; empty means every joint is continuous
    /// @param base position of joint 0 in the plane, m
    /// @throws std::invalid_argument naming the link or joint and the value for a bad length,
    ///         bad limits, a limits count that differs from the link count, or a non-finite base.
    PlanarArm(std::vector<double> lengths, std::vector<JointLimits> limits = {},
              const Eigen::Vector2d& base = Eigen::Vector2d::Zero());

    int dof() const { return static_cast<int>(lengths_.size()); }
    double length(int link) const { return lengths_.at(static_cast<std::size_t>(link)); }
    const std::vector<double>& lengths() const { return lengths_; }
    const std::vector<JointLimits>& limits() const { return limits_; }
    const Eigen::Vector2d& base() const { return base_; }
    /// a_1 + ... + a_N.
    double reach() const;

    /// True when @p q has dof() finite values inside the limits.
    bool withinLimits(const Eigen::VectorXd& q) const;

    /// End-effector position, m.
    /// @throws std::invalid_argument when q.size() != dof()
    Eigen::Vector2d endEffector(const Eigen::VectorXd& q) const;

    /// Base, every joint and the end effector: dof() + 1 points, m.
    std::vector<Eigen::Vector2d> jointPositions(const Eigen::VectorXd& q) const;

    /// Pose of every link for collision: frame i at joint i (z = 0), x axis along link i, z axis
    /// the world z axis.
    std::vector<Eigen::Isometry3d> linkFrames(const Eigen::VectorXd& q) const;

    /// The same arm as a SerialChain (joint i at x = a_{i-1} of link i-1, tool at x = a_N).
    SerialChain toSerialChain() const;

    /// The sampled tool angle phi of sheet @p phiIndex, rad.
    static double phiValue(int phiIndex, int phiSamples = kDefaultPhiSamples);

    /// Wrist point G = P - a3 (cos phi, sin phi) of a 3-link arm (eq. 4.7).
    /// @pre dof() == 3
    Eigen::Vector2d wristPoint(const Eigen::Vector2d& p, double phi) const;

    /// Every IK solution inside the limits for the end-effector position @p p (m, world), ordered
    /// by phi index, then Up before Down. 2 links: up to 2; 3 links: up to 2 * phiSamples.
    /// At r = 0 (the free theta1 case) theta1 is the allowed value closest to 0.
    /// @throws std::logic_error for arms other than 2 or 3 links; std::invalid_argument for phiSamples < 1.
    std::vector<PlanarIkSolution> inverse(const Eigen::Vector2d& p, int phiSamples = kDefaultPhiSamples) const;

    /// The solution of one sheet, or std::nullopt when it is out of reach or outside the limits.
    std::optional<Eigen::VectorXd> inverse(const Eigen::Vector2d& p, Elbow elbow, int phiIndex = 0,
                                           int phiSamples = kDefaultPhiSamples) const;

  private:
    void checkSize(const Eigen::VectorXd& q) const;
    /// @throws std::logic_error for an arm that is not 2- or 3-link, std::invalid_argument for phiSamples < 1.
    void checkInverse(int phiSamples) const;
    /// Limits-fitted (theta1, theta2[, theta3]) for a raw two-link solution at wrist angle phi.
    std::optional<Eigen::VectorXd> fit(const TwoLinkSolution& s, double phi) const;

    std::vector<double> lengths_;
    std::vector<JointLimits> limits_;
    Eigen::Vector2d base_;
};

}  // namespace sensorplan
