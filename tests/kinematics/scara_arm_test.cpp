// SCARA arm: FK, both-elbow IK with limits, and agreement with its serial-chain form.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensorplan/kinematics/ScaraArm.h"

namespace sensorplan {
namespace {

ScaraParameters typical() {
    ScaraParameters p;
    p.a1 = 0.35;
    p.a2 = 0.25;
    p.theta1 = JointLimits::bounded(-2.5, 2.5);
    p.theta2 = JointLimits::bounded(-2.6, 2.6);
    p.z = JointLimits::bounded(-0.2, 0.0);
    p.wrist = JointLimits::unlimited();
    p.base = Eigen::Isometry3d::Identity();
    p.base.translate(Eigen::Vector3d(0.1, -0.2, 0.5));
    p.base.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
    return p;
}

GTEST_TEST(ScaraArm, ForwardOfInverseIsIdentity) {
    const ScaraArm arm(typical());
    int solved = 0;
    for (double x = -0.6; x <= 0.7; x += 0.031)
        for (double y = -0.8; y <= 0.5; y += 0.029)
            for (double z : {0.3, 0.41}) {
                const double yaw = 0.3 * x - y;
                const Eigen::Vector3d p(x, y, z);
                for (const ScaraSolution& s : arm.inverse(p, yaw)) {
                    ++solved;
                    EXPECT_TRUE(arm.withinLimits(s.q));
                    EXPECT_EQ(s.q[1] <= 0.0, s.elbow == Elbow::Up);
                    const Eigen::Isometry3d t = arm.endEffector(s.q);
                    EXPECT_LT((t.translation() - p).norm(), 1e-9);
                    const Eigen::Vector3d xTool = t.linear().col(0);
                    const Eigen::Vector3d xBase = arm.parameters().base.linear().col(0);
                    EXPECT_NEAR(wrapAngle(std::atan2(xBase.cross(xTool).z(), xBase.dot(xTool)) - yaw), 0.0, 1e-9);
                }
            }
    EXPECT_GT(solved, 1000);
}

GTEST_TEST(ScaraArm, LimitsAndReach) {
    const ScaraArm arm(typical());
    const Eigen::Isometry3d& b = arm.parameters().base;
    // Out of the quill's travel: base z + 0.1 is above z = 0.
    EXPECT_TRUE(arm.inverse(b * Eigen::Vector3d(0.4, 0.1, 0.1), 0.0).empty());
    // Out of reach: 0.61 > a1 + a2.
    EXPECT_TRUE(arm.inverse(b * Eigen::Vector3d(0.61, 0.0, -0.1), 0.0).empty());
    // Inside both: two elbows.
    EXPECT_EQ(arm.inverse(b * Eigen::Vector3d(0.4, 0.1, -0.1), 0.0).size(), 2u);
    // theta1 limited to [0, 1]: of theta1 = 0.894 (up) and -0.404 (down) only elbow up survives.
    ScaraParameters p = typical();
    p.theta1 = JointLimits::bounded(0.0, 1.0);
    const ScaraArm narrow(p);
    const auto sols = narrow.inverse(p.base * Eigen::Vector3d(0.4, 0.1, -0.1), 0.0);
    ASSERT_EQ(sols.size(), 1u);
    EXPECT_GE(sols[0].q[0], 0.0);
    EXPECT_LE(sols[0].q[0], 1.0);
    EXPECT_EQ(sols[0].elbow, Elbow::Up);
}

GTEST_TEST(ScaraArm, SerialChainAgrees) {
    const ScaraArm arm(typical());
    const SerialChain chain = arm.toSerialChain();
    const Eigen::Vector4d q(0.4, -1.2, -0.15, 2.2);
    const auto a = arm.linkFrames(q);
    const auto b = chain.linkFrames(q);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT((a[i].matrix() - b[i].matrix()).norm(), 1e-12) << i;
    EXPECT_LT((arm.endEffector(q).matrix() - chain.endEffector(q).matrix()).norm(), 1e-12);
}

std::string messageOf(const ScaraParameters& p) {
    try {
        ScaraArm arm(p);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

GTEST_TEST(ScaraArm, BadParametersThrowWithValue) {
    ScaraParameters p = typical();
    p.a2 = -0.3;
    EXPECT_NE(messageOf(p).find("a2 is -0.3"), std::string::npos) << messageOf(p);
    p = typical();
    p.a1 = std::nan("");
    EXPECT_NE(messageOf(p).find("a1 is nan"), std::string::npos) << messageOf(p);
    p = typical();
    p.z = JointLimits::bounded(0.4, 0.1);
    EXPECT_NE(messageOf(p).find("0.4"), std::string::npos);
    EXPECT_NE(messageOf(p).find("z"), std::string::npos);
    p = typical();
    p.z = JointLimits::unlimited();
    EXPECT_NE(messageOf(p).find("continuous"), std::string::npos);
}

}  // namespace
}  // namespace sensorplan
