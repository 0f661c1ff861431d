// Planar arm FK and the thesis's analytic IK (eqs. 4.1-4.3 for 2 links, 4.6-4.7 for 3 links).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "sensorplan/kinematics/PlanarArm.h"

namespace sensorplan {
namespace {

const JointLimits kThesisLimits = JointLimits::bounded(-2 * kPi / 3, 2 * kPi / 3);

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

// Two links a1 = a2 = 1, target (1, 1): elbow up (theta2 < 0) reaches with theta1 = pi/2,
// theta2 = -pi/2; elbow down with theta1 = 0, theta2 = pi/2.
GTEST_TEST(PlanarArm, TwoLinkKnownSolution) {
    const PlanarArm arm({1.0, 1.0});
    const auto sols = arm.inverse(Eigen::Vector2d(1.0, 1.0));
    ASSERT_EQ(sols.size(), 2u);
    EXPECT_EQ(sols[0].elbow, Elbow::Up);
    EXPECT_NEAR(sols[0].q[0], kPi / 2, 1e-12);
    EXPECT_NEAR(sols[0].q[1], -kPi / 2, 1e-12);
    EXPECT_EQ(sols[1].elbow, Elbow::Down);
    EXPECT_NEAR(sols[1].q[0], 0.0, 1e-12);
    EXPECT_NEAR(sols[1].q[1], kPi / 2, 1e-12);
    EXPECT_NEAR(arm.reach(), 2.0, 0.0);
}

// Dense sample of [-9, 9]^2 around a base at (1, -2) with links 5 and 3 and no limits: inside the
// annulus 2 <= r <= 8 both elbows exist and FK gives the point back; outside there is nothing.
GTEST_TEST(PlanarArm, TwoLinkForwardOfInverseIsIdentity) {
    const Eigen::Vector2d base(1.0, -2.0);
    const PlanarArm arm({5.0, 3.0}, {}, base);
    int inside = 0;
    for (double x = -9.0; x <= 9.0; x += 0.07)
        for (double y = -9.0; y <= 9.0; y += 0.07) {
            const Eigen::Vector2d p = base + Eigen::Vector2d(x, y);
            const double r = std::hypot(x, y);
            const auto sols = arm.inverse(p);
            if (r < 2.0 - 1e-9 || r > 8.0 + 1e-9) {
                EXPECT_TRUE(sols.empty()) << x << ", " << y;
                continue;
            }
            if (r < 2.0 + 1e-9 || r > 8.0 - 1e-9) continue;  // too close to the boundary to be sure
            ++inside;
            ASSERT_EQ(sols.size(), 2u) << x << ", " << y;
            EXPECT_EQ(sols[0].elbow, Elbow::Up);
            EXPECT_LE(sols[0].q[1], 0.0);
            EXPECT_EQ(sols[1].elbow, Elbow::Down);
            EXPECT_GE(sols[1].q[1], 0.0);
            for (const auto& s : sols) EXPECT_LT((arm.endEffector(s.q) - p).norm(), 1e-9) << x << ", " << y;
        }
    EXPECT_GT(inside, 10000);
}

// With the thesis's limits [-2pi/3, 2pi/3] a solution is kept exactly when the unlimited arm's
// solution has both angles inside them.
GTEST_TEST(PlanarArm, TwoLinkRespectsLimits) {
    const PlanarArm free({5.0, 5.0});
    const PlanarArm limited({5.0, 5.0}, {kThesisLimits, kThesisLimits});
    int dropped = 0, kept = 0;
    for (double x = -10.5; x <= 10.5; x += 0.11)
        for (double y = -10.5; y <= 10.5; y += 0.11) {
            const Eigen::Vector2d p(x, y);
            const auto all = free.inverse(p);
            const auto sols = limited.inverse(p);
            std::size_t expected = 0;
            for (const auto& s : all) {
                const bool in = std::abs(s.q[0]) <= 2 * kPi / 3 && std::abs(s.q[1]) <= 2 * kPi / 3;
                if (in) {
                    ASSERT_LT(expected, sols.size());
                    EXPECT_EQ(sols[expected].elbow, s.elbow);
                    EXPECT_LT((sols[expected].q - s.q).norm(), 1e-12);
                    ++expected;
                    ++kept;
                } else {
                    ++dropped;
                }
            }
            EXPECT_EQ(sols.size(), expected);
            for (const auto& s : sols) {
                EXPECT_TRUE(limited.withinLimits(s.q));
                EXPECT_LT((limited.endEffector(s.q) - p).norm(), 1e-9);
            }
        }
    EXPECT_GT(dropped, 1000);
    EXPECT_GT(kept, 1000);
}

// Singular cases: fully extended (r = a1 + a2), fully folded (r = |a1 - a2|) and the base with
// a1 = a2 (r = 0, theta1 free), plus a point just out of reach.
GTEST_TEST(PlanarArm, TwoLinkSingularities) {
    const PlanarArm arm({5.0, 3.0});
    auto ext = arm.inverse(Eigen::Vector2d(0.0, 8.0));
    ASSERT_EQ(ext.size(), 2u);
    for (const auto& s : ext) {
        EXPECT_NEAR(s.q[0], kPi / 2, 1e-12);
        EXPECT_NEAR(s.q[1], 0.0, 1e-12);
    }
    auto folded = arm.inverse(Eigen::Vector2d(-2.0, 0.0));
    ASSERT_EQ(folded.size(), 2u);
    for (const auto& s : folded) {
        EXPECT_NEAR(std::abs(s.q[1]), kPi, 1e-12);
        EXPECT_LT((arm.endEffector(s.q) - Eigen::Vector2d(-2.0, 0.0)).norm(), 1e-12);
    }
    EXPECT_TRUE(arm.inverse(Eigen::Vector2d(0.0, 8.0 + 1e-6)).empty());
    EXPECT_TRUE(arm.inverse(Eigen::Vector2d(0.0, 2.0 - 1e-6)).empty());
    EXPECT_TRUE(arm.inverse(Eigen::Vector2d(0.0, 0.0)).empty());

    const auto raw = solveTwoLink(2.0, 2.0, Eigen::Vector2d::Zero());
    ASSERT_EQ(raw.size(), 2u);
    EXPECT_TRUE(raw[0].theta1Free);
    EXPECT_NEAR(raw[0].theta2, -kPi, 1e-12);
    EXPECT_NEAR(raw[1].theta2, kPi, 1e-12);
    // The free theta1 takes the allowed value closest to 0.
    const PlanarArm equal({2.0, 2.0}, {JointLimits::bounded(0.5, 1.0), JointLimits::bounded(-kPi, kPi)},
                          Eigen::Vector2d(3.0, 4.0));
    const auto atBase = equal.inverse(Eigen::Vector2d(3.0, 4.0));
    ASSERT_EQ(atBase.size(), 2u);
    for (const auto& s : atBase) {
        EXPECT_DOUBLE_EQ(s.q[0], 0.5);
        EXPECT_LT((equal.endEffector(s.q) - Eigen::Vector2d(3.0, 4.0)).norm(), 1e-12);
    }
}

// Three links 4, 3, 2 with no limits: for every sampled point and each phi = k pi/4 whose wrist
// point G lies inside link 1-2's annulus, both elbows exist; FK(IK(p)) = p, and the tool angle is phi.
GTEST_TEST(PlanarArm, ThreeLinkForwardOfInverseIsIdentity) {
    const PlanarArm arm({4.0, 3.0, 2.0});
    int solutions = 0;
    for (double x = -9.5; x <= 9.5; x += 0.13)
        for (double y = -9.5; y <= 9.5; y += 0.13) {
            const Eigen::Vector2d p(x, y);
            const auto sols = arm.inverse(p);
            std::size_t expected = 0;
            bool onBoundary = false;  // too close to a boundary circle to predict the count
            for (int k = 0; k < 8; ++k) {
                const double phi = k * kPi / 4;
                const double rg = (p - 2.0 * Eigen::Vector2d(std::cos(phi), std::sin(phi))).norm();
                if (rg >= 1.0 && rg <= 7.0) expected += 2;
                onBoundary = onBoundary || std::abs(rg - 1.0) < 1e-9 || std::abs(rg - 7.0) < 1e-9;
            }
            if (!onBoundary) {
                EXPECT_EQ(sols.size(), expected) << x << ", " << y;
            }
            std::set<std::pair<int, int>> tags;
            for (const auto& s : sols) {
                ++solutions;
                EXPECT_TRUE(tags.insert({s.phiIndex, static_cast<int>(s.elbow)}).second);
                EXPECT_LT((arm.endEffector(s.q) - p).norm(), 1e-9) << x << ", " << y;
                EXPECT_NEAR(wrapAngle(s.q.sum() - s.phiIndex * kPi / 4), 0.0, 1e-9);
                EXPECT_EQ(s.q[1] <= 0.0, s.elbow == Elbow::Up);
                // The single-sheet query agrees.
                const auto one = arm.inverse(p, s.elbow, s.phiIndex);
                ASSERT_TRUE(one.has_value());
                EXPECT_LT((*one - s.q).norm(), 1e-12);
            }
            EXPECT_LE(sols.size(), 16u);
        }
    EXPECT_GT(solutions, 100000);
}

// Three links with limits on every joint: each kept solution is inside them, and it is kept
// exactly when the unlimited solution's angles (theta3 normalised to (-pi, pi]) are inside.
GTEST_TEST(PlanarArm, ThreeLinkRespectsLimits) {
    const PlanarArm free({4.0, 3.0, 2.0});
    const JointLimits l3 = JointLimits::bounded(-kPi / 2, kPi / 2);
    const PlanarArm limited({4.0, 3.0, 2.0}, {kThesisLimits, kThesisLimits, l3});
    int kept = 0, dropped = 0;
    for (double x = -9.5; x <= 9.5; x += 0.21)
        for (double y = -9.5; y <= 9.5; y += 0.21) {
            const Eigen::Vector2d p(x, y);
            std::size_t expected = 0;
            for (const auto& s : free.inverse(p)) {
                const bool in = std::abs(s.q[0]) <= 2 * kPi / 3 && std::abs(s.q[1]) <= 2 * kPi / 3 &&
                                std::abs(wrapAngle(s.q[2])) <= kPi / 2;
                expected += in ? 1 : 0;
                (in ? kept : dropped) += 1;
            }
            const auto sols = limited.inverse(p);
            EXPECT_EQ(sols.size(), expected) << x << ", " << y;
            for (const auto& s : sols) {
                EXPECT_TRUE(limited.withinLimits(s.q));
                EXPECT_LT((limited.endEffector(s.q) - p).norm(), 1e-9);
            }
        }
    EXPECT_GT(kept, 1000);
    EXPECT_GT(dropped, 1000);
}

// theta3 limits [0, 2 pi] (not containing the negative half of (-pi, pi]): the fitted
// representative lies in them.
GTEST_TEST(PlanarArm, ThreeLinkFitsWideLimits) {
    const PlanarArm arm({4.0, 3.0, 2.0},
                        {JointLimits::unlimited(), JointLimits::unlimited(), JointLimits::bounded(0.0, kTwoPi)});
    const auto sols = arm.inverse(Eigen::Vector2d(3.0, 2.0));
    EXPECT_FALSE(sols.empty());
    for (const auto& s : sols) {
        EXPECT_GE(s.q[2], 0.0);
        EXPECT_LE(s.q[2], kTwoPi);
        EXPECT_LT((arm.endEffector(s.q) - Eigen::Vector2d(3.0, 2.0)).norm(), 1e-9);
    }
}

// Link frames: frame i sits on joint i with its x axis pointing at joint i + 1; the serial-chain
// form of the arm gives the same frames and end effector.
GTEST_TEST(PlanarArm, LinkFramesAndSerialChain) {
    const PlanarArm arm({2.0, 1.5, 0.5}, {}, Eigen::Vector2d(-1.0, 0.5));
    const Eigen::VectorXd q = Eigen::Vector3d(0.3, -1.1, 2.0);
    const auto joints = arm.jointPositions(q);
    const auto frames = arm.linkFrames(q);
    ASSERT_EQ(joints.size(), 4u);
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_LT((joints[0] - arm.base()).norm(), 1e-15);
    const SerialChain chain = arm.toSerialChain();
    const auto chainFrames = chain.linkFrames(q);
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d next = frames[i] * Eigen::Vector3d(arm.length(i), 0.0, 0.0);
        EXPECT_LT((next.head<2>() - joints[i + 1]).norm(), 1e-12);
        EXPECT_NEAR(next.z(), 0.0, 1e-15);
        EXPECT_LT((frames[i].matrix() - chainFrames[i].matrix()).norm(), 1e-12);
    }
    EXPECT_LT((chain.endEffector(q).translation().head<2>() - arm.endEffector(q)).norm(), 1e-12);
    const double heading = 0.3 - 1.1 + 2.0;
    EXPECT_LT((arm.endEffector(q) - joints[2] - 0.5 * Eigen::Vector2d(std::cos(heading), std::sin(heading))).norm(),
              1e-12);
}

GTEST_TEST(PlanarArm, BadLengthsThrowWithValue) {
    EXPECT_NE(messageOf([] { PlanarArm({5.0, -2.0}); }).find("-2"), std::string::npos);
    EXPECT_NE(messageOf([] { PlanarArm({5.0, -2.0}); }).find("link 1"), std::string::npos);
    EXPECT_NE(messageOf([] { PlanarArm({std::nan(""), 1.0}); }).find("nan"), std::string::npos);
    EXPECT_THROW(PlanarArm({0.0, 1.0}), std::invalid_argument);
    EXPECT_THROW(PlanarArm(std::vector<double>{}), std::invalid_argument);
}

GTEST_TEST(PlanarArm, BadLimitsThrowWithValue) {
    const std::string m = messageOf([] {
        PlanarArm({1.0, 1.0}, {JointLimits::unlimited(), JointLimits::bounded(0.75, -0.5)});
    });
    EXPECT_NE(m.find("joint 1"), std::string::npos) << m;
    EXPECT_NE(m.find("0.75"), std::string::npos) << m;
    EXPECT_NE(m.find("-0.5"), std::string::npos) << m;
    EXPECT_THROW(PlanarArm({1.0, 1.0}, {JointLimits::unlimited()}), std::invalid_argument);
    EXPECT_THROW(PlanarArm({1.0, 1.0}, {}, Eigen::Vector2d(std::nan(""), 0.0)), std::invalid_argument);
}

GTEST_TEST(PlanarArm, MisuseThrows) {
    const PlanarArm four({1.0, 1.0, 1.0, 1.0});
    EXPECT_THROW(four.inverse(Eigen::Vector2d(1.0, 1.0)), std::logic_error);
    const PlanarArm two({1.0, 1.0});
    EXPECT_THROW(two.endEffector(Eigen::Vector3d::Zero()), std::invalid_argument);
    EXPECT_THROW(two.inverse(Eigen::Vector2d(1.0, 1.0), 0), std::invalid_argument);
    EXPECT_THROW(two.inverse(Eigen::Vector2d(1.0, 1.0), Elbow::Up, 1), std::invalid_argument);
    EXPECT_FALSE(two.withinLimits(Eigen::Vector3d::Zero()));
}

}  // namespace
}  // namespace sensorplan
