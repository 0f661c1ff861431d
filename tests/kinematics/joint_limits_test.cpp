// Angle wrapping, limit fitting and joint-space differences.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sensorplan/kinematics/JointLimits.h"

namespace sensorplan {
namespace {

GTEST_TEST(WrapAngle, IntoHalfOpenInterval) {
    EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
    EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
    EXPECT_DOUBLE_EQ(wrapAngle(3 * kPi), kPi);
    EXPECT_NEAR(wrapAngle(kTwoPi + 0.25), 0.25, 1e-15);
    EXPECT_NEAR(wrapAngle(-kTwoPi - 0.25), -0.25, 1e-15);
    EXPECT_NEAR(wrapAngle(7 * kPi / 4), -kPi / 4, 1e-15);
    for (double a = -20.0; a < 20.0; a += 0.0137) {
        const double w = wrapAngle(a);
        EXPECT_GT(w, -kPi);
        EXPECT_LE(w, kPi);
        EXPECT_NEAR(std::remainder(w - a, kTwoPi), 0.0, 1e-12);
    }
}

GTEST_TEST(JointLimits, ContainsAndFullTurn) {
    const JointLimits l = JointLimits::bounded(-1.0, 2.0);
    EXPECT_TRUE(l.contains(-1.0));
    EXPECT_TRUE(l.contains(2.0));
    EXPECT_FALSE(l.contains(2.001));
    EXPECT_FALSE(l.contains(std::nan("")));
    EXPECT_FALSE(l.fullTurn());
    EXPECT_TRUE(JointLimits::unlimited().contains(100.0));
    EXPECT_TRUE(JointLimits::unlimited().fullTurn());
    EXPECT_TRUE(JointLimits::bounded(-kPi, kPi).fullTurn());
}

GTEST_TEST(JointLimits, FitAngleNormalisesThenChecks) {
    const JointLimits thesis = JointLimits::bounded(-2 * kPi / 3, 2 * kPi / 3);
    EXPECT_NEAR(*thesis.fitAngle(kTwoPi + 0.5), 0.5, 1e-12);
    EXPECT_FALSE(thesis.fitAngle(2.5).has_value());
    EXPECT_FALSE(thesis.fitAngle(-2.5 + kTwoPi * 3).has_value());
    // Limits beyond (-pi, pi]: the representative inside.
    const JointLimits positive = JointLimits::bounded(0.0, kTwoPi);
    EXPECT_NEAR(*positive.fitAngle(-kPi / 2), 3 * kPi / 2, 1e-12);
    const JointLimits high = JointLimits::bounded(3.0, 4.0);
    EXPECT_NEAR(*high.fitAngle(3.5 - kTwoPi), 3.5, 1e-12);
    // Just past a limit by rounding noise: clamped onto it.
    EXPECT_DOUBLE_EQ(*thesis.fitAngle(2 * kPi / 3 + 1e-14), 2 * kPi / 3);
    EXPECT_NEAR(*JointLimits::unlimited().fitAngle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
}

GTEST_TEST(JointLimits, ValidateNamesFieldAndValue) {
    try {
        JointLimits::bounded(1.5, -0.25).validate("arm.joint 2");
        FAIL() << "lo > hi accepted";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("arm.joint 2"), std::string::npos) << m;
        EXPECT_NE(m.find("1.5"), std::string::npos) << m;
        EXPECT_NE(m.find("-0.25"), std::string::npos) << m;
    }
    EXPECT_THROW(JointLimits::bounded(std::nan(""), 1.0).validate("j"), std::invalid_argument);
    EXPECT_THROW(JointLimits::bounded(0.0, std::numeric_limits<double>::infinity()).validate("j"),
                 std::invalid_argument);
    EXPECT_NO_THROW(JointLimits::bounded(0.5, 0.5).validate("j"));
    EXPECT_NO_THROW(JointLimits::unlimited().validate("j"));
}

GTEST_TEST(JointDifference, WrapsOnlyContinuousJoints) {
    const std::vector<JointLimits> limits{JointLimits::unlimited(), JointLimits::bounded(-4.0, 4.0)};
    const Eigen::VectorXd a = Eigen::Vector2d(3.0, 3.0), b = Eigen::Vector2d(-3.0, -3.0);
    const Eigen::VectorXd d = jointDifference(limits, a, b);
    EXPECT_NEAR(d[0], kTwoPi - 6.0, 1e-12);  // the short way over +-pi
    EXPECT_NEAR(d[1], -6.0, 1e-12);          // a bounded joint must sweep through 0
    const Eigen::VectorXd mid = interpolateJoints(limits, a, b, 0.5);
    EXPECT_NEAR(std::abs(mid[0]), kPi, 1e-12);
    EXPECT_NEAR(mid[1], 0.0, 1e-12);
    EXPECT_NEAR(jointDistance(limits, a, b), std::hypot(kTwoPi - 6.0, 6.0), 1e-12);
    EXPECT_THROW(jointDifference(limits, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan
