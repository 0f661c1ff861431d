// CollisionWorld::allowContact (a link shape may touch one obstacle: MoveIt's allowed collision
// matrix against the world) and CollisionWorld::proximity (the first contact with its depth, or the
// nearest pair with its distance).
#include "sensorplan/collision/CollisionWorld.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sensorplan {
namespace {

Eigen::Isometry3d at(double x, double y, double z) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x, y, z);
    return t;
}

/// A one-joint arm turning about z: a base sphere (link 0, fixed at the origin, radius 0.1) and an
/// arm box (link 1) from x = 0.2 to 1.2, 0.1 thick.
ArmCollisionModel standingArm() {
    ArmCollisionModel arm(1, 2, [](const Eigen::VectorXd& q) {
        LinkFrames frames(2, Eigen::Isometry3d::Identity());
        frames[1].rotate(Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()));
        return frames;
    });
    arm.addSphere(0, 0.1, Eigen::Isometry3d::Identity(), "base");
    arm.addBox(1, Eigen::Vector3d(1.0, 0.1, 0.1), at(0.7, 0, 0), "arm");
    return arm;
}

/// The arm on a floor its base sphere sinks 0.04 m into (top at z = -0.06, below the arm box's
/// bottom at -0.05), with a post at x 0.9..1.1, y -0.1..0.1.
CollisionWorld worldOnFloor() {
    CollisionWorld world;
    world.setArm(standingArm());
    world.addBox(Eigen::Vector3d(4, 4, 0.1), at(0, 0, -0.11), "floor");
    world.addBox(Eigen::Vector3d(0.2, 0.2, 1.0), at(1.0, 0, 0), "post");
    return world;
}

const Eigen::VectorXd kAwayFromPost = Eigen::VectorXd::Constant(1, M_PI / 2);
const Eigen::VectorXd kIntoPost = Eigen::VectorXd::Zero(1);

GTEST_TEST(AllowedContacts, AnAllowedPairIsNoContactForAnyCheck) {
    // Setup: the base sphere touches the floor everywhere; allowed, only the post remains.
    CollisionWorld world = worldOnFloor();
    ASSERT_TRUE(world.contact(kAwayFromPost));
    EXPECT_EQ(world.contact(kAwayFromPost)->second, "floor");
    world.allowContact(0, 0);  // base, floor
    EXPECT_TRUE(world.contactAllowed(0, 0));
    EXPECT_FALSE(world.contactAllowed(1, 0));
    EXPECT_FALSE(world.contactAllowed(0, 1));
    EXPECT_TRUE(world.stateValid(kAwayFromPost));
    const std::optional<Contact> c = world.contact(kIntoPost);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->first, "arm");
    EXPECT_EQ(c->second, "post");
    // motionFree agrees: a quarter turn away from the post is free, one through it is not.
    EXPECT_TRUE(world.motionFree(kAwayFromPost, Eigen::VectorXd::Constant(1, 3.0), 0.01));
    MotionStop stop;
    EXPECT_FALSE(world.motionFree(kAwayFromPost, Eigen::VectorXd::Constant(1, -0.5), 0.01, &stop));
    EXPECT_EQ(stop.contact.second, "post");
}

GTEST_TEST(AllowedContacts, OnlyThatObstacleIsAllowed) {
    // The arm box allowed to touch the floor (which it does not) still hits the post.
    CollisionWorld world = worldOnFloor();
    world.allowContact(0, 0);
    world.allowContact(1, 0);
    EXPECT_FALSE(world.stateValid(kIntoPost));
    world.allowContact(1, 1);
    EXPECT_TRUE(world.stateValid(kIntoPost));
}

GTEST_TEST(AllowedContacts, SetArmForgetsThem) {
    CollisionWorld world = worldOnFloor();
    world.allowContact(0, 0);
    world.setArm(standingArm());
    EXPECT_FALSE(world.contactAllowed(0, 0));
    EXPECT_FALSE(world.stateValid(kAwayFromPost));
}

GTEST_TEST(AllowedContacts, BadIndicesAreTheCallersMistake) {
    CollisionWorld world = worldOnFloor();
    EXPECT_THROW(world.allowContact(2, 0), std::out_of_range);
    EXPECT_THROW(world.allowContact(0, 2), std::out_of_range);
    CollisionWorld empty;
    EXPECT_THROW(empty.allowContact(0, 0), std::logic_error);
}

GTEST_TEST(Proximity, TheFirstContactWithItsDepth) {
    // Setup: the base sphere (radius 0.1 at the origin) sinks 0.04 m into the floor's top at z = -0.06.
    CollisionWorld world = worldOnFloor();
    const std::optional<Proximity> p = world.proximity(kAwayFromPost);
    ASSERT_TRUE(p);
    EXPECT_TRUE(p->touching);
    EXPECT_EQ(p->pair.first, "base");
    EXPECT_EQ(p->pair.second, "floor");
    EXPECT_EQ(p->shape, 0u);
    EXPECT_NEAR(p->distance, -0.04, 1e-6);
    EXPECT_EQ(world.counters().stateChecks, 0u);  // diagnosis, not a check
}

GTEST_TEST(Proximity, TheNearestPairWhenFree) {
    // Setup: floor allowed; the arm turned a quarter (its box along y, 0.85 m and more from the post):
    // the nearest pair is the base sphere (radius 0.1 at the origin) and the post's face at x = 0.9.
    CollisionWorld world = worldOnFloor();
    world.allowContact(0, 0);
    world.allowContact(1, 0);
    const std::optional<Proximity> p = world.proximity(kAwayFromPost);
    ASSERT_TRUE(p);
    EXPECT_FALSE(p->touching);
    EXPECT_EQ(p->pair.first, "base");
    EXPECT_EQ(p->pair.second, "post");
    EXPECT_NEAR(p->distance, 0.8, 1e-6);
    // The same pair as contact() finds when it touches.
    const std::optional<Proximity> hit = world.proximity(kIntoPost);
    ASSERT_TRUE(hit);
    EXPECT_TRUE(hit->touching);
    EXPECT_EQ(hit->pair.first, world.contact(kIntoPost)->first);
    EXPECT_EQ(hit->pair.second, "post");
    EXPECT_LT(hit->distance, 0.0);
}

GTEST_TEST(Proximity, NothingToBeNearWithoutObstacles) {
    CollisionWorld world;
    world.setArm(standingArm());
    EXPECT_FALSE(world.proximity(kIntoPost));
    EXPECT_THROW(world.proximity(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan
