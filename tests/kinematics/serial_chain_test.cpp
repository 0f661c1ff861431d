// General serial chains: a 6-DOF anthropomorphic arm, DH rows, prismatic joints and validation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensorplan/kinematics/PlanarArm.h"
#include "sensorplan/kinematics/SerialChain.h"

namespace sensorplan {
namespace {

Eigen::Isometry3d translation(double x, double y, double z) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(x, y, z));
    return t;
}

Joint revolute(const std::string& name, const Eigen::Vector3d& axis, const Eigen::Isometry3d& origin) {
    Joint j;
    j.name = name;
    j.axis = axis;
    j.origin = origin;
    j.limits = JointLimits::bounded(-kPi, kPi);
    return j;
}

// Shoulder height h = 0.4 (yaw about z), shoulder and elbow pitch about y, upper arm 0.5, forearm
// 0.4, spherical wrist (x, y, x), tool 0.1 along x. A pitch a about y turns x into
// (cos a, 0, -sin a), so the wrist centre is Rz(q0) (L1 cos q1 + L2 cos(q1 + q2), 0,
// -(L1 sin q1 + L2 sin(q1 + q2))) + (0, 0, h).
SerialChain anthropomorphic() {
    std::vector<Joint> joints{
        revolute("yaw", Eigen::Vector3d::UnitZ(), translation(0, 0, 0.4)),
        revolute("shoulder", Eigen::Vector3d::UnitY(), Eigen::Isometry3d::Identity()),
        revolute("elbow", Eigen::Vector3d::UnitY(), translation(0.5, 0, 0)),
        revolute("roll", Eigen::Vector3d::UnitX(), translation(0.4, 0, 0)),
        revolute("pitch", Eigen::Vector3d::UnitY(), Eigen::Isometry3d::Identity()),
        revolute("twist", Eigen::Vector3d::UnitX(), Eigen::Isometry3d::Identity()),
    };
    return SerialChain(joints, Eigen::Isometry3d::Identity(), translation(0.1, 0, 0));
}

GTEST_TEST(SerialChain, SixDofArmMatchesHandFormula) {
    const SerialChain chain = anthropomorphic();
    ASSERT_EQ(chain.dof(), 6);
    for (double q0 : {-2.0, 0.0, 0.7})
        for (double q1 : {-0.5, 0.3})
            for (double q2 : {-1.2, 0.0, 0.9}) {
                Eigen::VectorXd q(6);
                q << q0, q1, q2, 0.4, -0.8, 1.3;
                const auto frames = chain.linkFrames(q);
                ASSERT_EQ(frames.size(), 6u);
                const double rho = 0.5 * std::cos(q1) + 0.4 * std::cos(q1 + q2);
                const double zed = 0.4 - (0.5 * std::sin(q1) + 0.4 * std::sin(q1 + q2));
                const Eigen::Vector3d wrist(rho * std::cos(q0), rho * std::sin(q0), zed);
                EXPECT_LT((frames[3].translation() - wrist).norm(), 1e-12);
                const Eigen::Vector3d tool = chain.endEffector(q).translation();
                EXPECT_NEAR((tool - wrist).norm(), 0.1, 1e-12);
                EXPECT_LT((chain.endEffector(q).linear().transpose() * chain.endEffector(q).linear() -
                           Eigen::Matrix3d::Identity())
                              .norm(),
                          1e-12);
                // With the wrist roll and twist at 0 the tool points along the total pitch.
                q[3] = 0.0;
                q[5] = 0.0;
                const double pitch = q1 + q2 - 0.8;
                const Eigen::Vector3d dir(std::cos(pitch) * std::cos(q0), std::cos(pitch) * std::sin(q0),
                                          -std::sin(pitch));
                EXPECT_LT((chain.endEffector(q).translation() - wrist - 0.1 * dir).norm(), 1e-12);
            }
}

GTEST_TEST(SerialChain, DhRowsMatchPlanarArm) {
    const std::vector<DhRow> rows{DhRow{0, 0, 0, 0, JointType::Revolute, JointLimits::unlimited()},
                                  DhRow{0, 2.0, 0, 0, JointType::Revolute, JointLimits::unlimited()}};
    const SerialChain chain = SerialChain::fromDh(rows, Eigen::Isometry3d::Identity(), translation(1.5, 0, 0));
    const PlanarArm arm({2.0, 1.5});
    for (double a = -3.0; a < 3.0; a += 0.37)
        for (double b = -3.0; b < 3.0; b += 0.41) {
            const Eigen::VectorXd q = Eigen::Vector2d(a, b);
            EXPECT_LT((chain.endEffector(q).translation().head<2>() - arm.endEffector(q)).norm(), 1e-12);
        }
}

// Row 0: d = 0.3 (joint about world z at height 0.3); row 1: alpha = -pi/2, a = 0.2, so joint 1
// sits 0.2 out along link 0's x axis and turns about link 0's y axis.
GTEST_TEST(SerialChain, DhTwistAndOffset) {
    const std::vector<DhRow> rows{DhRow{0, 0, 0.3, 0, JointType::Revolute, JointLimits::unlimited()},
                                  DhRow{-kPi / 2, 0.2, 0, 0, JointType::Revolute, JointLimits::unlimited()}};
    const SerialChain chain = SerialChain::fromDh(rows);
    const double q0 = 0.8;
    const auto frames = chain.linkFrames(Eigen::Vector2d(q0, 0.5));
    EXPECT_LT((frames[1].translation() - Eigen::Vector3d(0.2 * std::cos(q0), 0.2 * std::sin(q0), 0.3)).norm(), 1e-12);
    const Eigen::Vector3d axis1 = frames[1].linear() * Eigen::Vector3d::UnitZ();
    EXPECT_LT((axis1 - Eigen::Vector3d(-std::sin(q0), std::cos(q0), 0.0)).norm(), 1e-12);
}

GTEST_TEST(SerialChain, PrismaticJointSlidesAlongNormalisedAxis) {
    Joint slide;
    slide.name = "lift";
    slide.type = JointType::Prismatic;
    slide.axis = Eigen::Vector3d(0, 0, 2.0);
    slide.limits = JointLimits::bounded(0.0, 1.0);
    const SerialChain chain({slide}, translation(1, 2, 3));
    EXPECT_LT((chain.joints()[0].axis - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
    Eigen::VectorXd q(1);
    q << 0.7;
    EXPECT_LT((chain.endEffector(q).translation() - Eigen::Vector3d(1, 2, 3.7)).norm(), 1e-12);
    EXPECT_TRUE(chain.withinLimits(q));
    q << 1.2;
    EXPECT_FALSE(chain.withinLimits(q));
}

std::string messageOf(std::vector<Joint> joints) {
    try {
        SerialChain chain(std::move(joints));
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

GTEST_TEST(SerialChain, ZeroAxisThrows) {
    Joint j = revolute("wrist", Eigen::Vector3d::Zero(), Eigen::Isometry3d::Identity());
    const std::string m = messageOf({j});
    EXPECT_NE(m.find("wrist"), std::string::npos) << m;
    EXPECT_NE(m.find("(0, 0, 0)"), std::string::npos) << m;
    j.axis = Eigen::Vector3d(std::nan(""), 0, 1);
    EXPECT_NE(messageOf({j}).find("nan"), std::string::npos);
}

GTEST_TEST(SerialChain, BadLimitsThrowWithValue) {
    Joint j = revolute("elbow", Eigen::Vector3d::UnitY(), Eigen::Isometry3d::Identity());
    j.limits = JointLimits::bounded(2.5, -1.25);
    const std::string m = messageOf({revolute("a", Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity()), j});
    EXPECT_NE(m.find("joint 1 'elbow'"), std::string::npos) << m;
    EXPECT_NE(m.find("2.5"), std::string::npos) << m;
    EXPECT_NE(m.find("-1.25"), std::string::npos) << m;
    j.limits = JointLimits::bounded(std::nan(""), 1.0);
    EXPECT_NE(messageOf({j}).find("nan"), std::string::npos);
    j.limits = JointLimits::unlimited();
    j.type = JointType::Prismatic;
    EXPECT_NE(messageOf({j}).find("continuous"), std::string::npos);
}

GTEST_TEST(SerialChain, BadOriginAndSizesThrow) {
    Joint j = revolute("j", Eigen::Vector3d::UnitZ(), Eigen::Isometry3d::Identity());
    j.origin.linear() *= 2.0;  // a scaling, not a rotation
    EXPECT_NE(messageOf({j}).find("rotation"), std::string::npos);
    j.origin = translation(std::nan(""), 0, 0);
    EXPECT_NE(messageOf({j}).find("non-finite"), std::string::npos);
    EXPECT_NE(messageOf({}).find("no joints"), std::string::npos);
    EXPECT_THROW(anthropomorphic().linkFrames(Eigen::VectorXd::Zero(5)), std::invalid_argument);
    const DhRow bad{0, std::nan(""), 0, 0, JointType::Revolute, JointLimits::unlimited()};
    EXPECT_THROW(SerialChain::fromDh({bad}), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan
