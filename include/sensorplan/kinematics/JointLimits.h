#pragma once
/// @file Joint ranges and joint-space differences shared by every arm model (angles: core/Angles.h).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/core/Angles.h"

namespace sensorplan {

/// Slack (rad or m) allowed when a value computed by inverse kinematics lands on a limit; values
/// within it are clamped onto the limit rather than dropped.
inline constexpr double kLimitTolerance = 1e-12;

/// Range of one joint: [lo, hi] in rad (revolute) or m (prismatic). A continuous joint (a
/// revolute joint without stops) accepts every angle; its lo is only the origin of angle grids
/// (JointLattice covers [lo, lo + 2 pi)) and hi is ignored.
struct JointLimits {
    double lo = -kPi;
    double hi = kPi;
    bool continuous = false;

    /// A joint with stops at @p lo and @p hi.
    static JointLimits bounded(double lo, double hi) { return JointLimits{lo, hi, false}; }
    /// A revolute joint without stops; @p origin is where angle grids start.
    static JointLimits unlimited(double origin = -kPi) { return JointLimits{origin, origin + kTwoPi, true}; }

    /// True when @p value is allowed (always for a finite value on a continuous joint).
    bool contains(double value, double tolerance = kLimitTolerance) const;

    /// True when the joint can turn all the way round: continuous, or stops at least 2 pi apart.
    /// This is the thesis's "no joint limitation" (ch. 4.3, eq. 4.5).
    bool fullTurn() const { return continuous || hi - lo >= kTwoPi - kLimitTolerance; }

    /// The representative of the angle @p angle (mod 2 pi) inside the limits: wrapped into
    /// (-pi, pi] first, and when that lies outside [lo, hi] the representative angle + 2 pi k
    /// inside closest to it. std::nullopt when no representative fits. Continuous joints give
    /// wrapAngle(angle).
    std::optional<double> fitAngle(double angle) const;

    /// @throws std::invalid_argument naming @p field and the value when lo or hi is NaN, a bounded
    /// limit is infinite or lo > hi.
    void validate(const std::string& field) const;
};

/// True when @p q has one value per joint and every value is within its joint's limits
/// (JointLimits::contains).
bool withinLimits(const std::vector<JointLimits>& limits, const Eigen::VectorXd& q);

/// The joint-space motion from @p from to @p to: to - from, with the difference on continuous
/// joints wrapped into (-pi, pi] (the short way round). Every edge of SheetGraph and
/// JointLattice is this straight motion.
/// @pre the three sizes agree
Eigen::VectorXd jointDifference(const std::vector<JointLimits>& limits, const Eigen::VectorXd& from,
                                const Eigen::VectorXd& to);

/// Euclidean norm of jointDifference() (rad and m mixed as they come).
double jointDistance(const std::vector<JointLimits>& limits, const Eigen::VectorXd& from, const Eigen::VectorXd& to);

/// The point at fraction @p t of the straight motion from @p from to @p to (see jointDifference).
Eigen::VectorXd interpolateJoints(const std::vector<JointLimits>& limits, const Eigen::VectorXd& from,
                                  const Eigen::VectorXd& to, double t);

}  // namespace sensorplan
