// CollisionWorld: link shapes against obstacles, motions, counters, self-collision, mesh vs primitive.
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sensorplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string meshPath(const std::string& name) {
    return std::string(SENSORPLAN_DATA_DIR) + "/meshes/" + name;
}

Eigen::Isometry3d at(double x, double y, double z) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x, y, z);
    return t;
}

Eigen::Isometry3d at(double x, double y, double z, const Eigen::Vector3d& axis, double angle) {
    Eigen::Isometry3d t = at(x, y, z);
    t.rotate(Eigen::AngleAxisd(angle, axis.normalized()));
    return t;
}

Eigen::VectorXd joints(std::initializer_list<double> values) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
    Eigen::Index i = 0;
    for (double v : values) q[i++] = v;
    return q;
}

/// Planar revolute chain in the xy plane: link i's frame sits at joint i, rotated by q_0 + ... + q_i about z.
ForwardKinematics planarFk(std::vector<double> lengths) {
    return [lengths](const Eigen::VectorXd& q) {
        LinkFrames frames;
        Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
        for (std::size_t i = 0; i < lengths.size(); ++i) {
            frame.rotate(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], Eigen::Vector3d::UnitZ()));
            frames.push_back(frame);
            frame.translate(Eigen::Vector3d(lengths[i], 0, 0));
        }
        return frames;
    };
}

/// A planar arm whose links are capsules from joint to joint, named link0, link1, ...
ArmCollisionModel planarArm(const std::vector<double>& lengths, double radius) {
    ArmCollisionModel arm(lengths.size(), lengths.size(), planarFk(lengths));
    for (std::size_t i = 0; i < lengths.size(); ++i)
        arm.addCapsuleBetween(i, radius, Eigen::Vector3d::Zero(), Eigen::Vector3d(lengths[i], 0, 0),
                              "link" + std::to_string(i));
    return arm;
}

/// A free-flying probe: 3 joints = its position, a fixed orientation, one shape added by the caller.
ArmCollisionModel probeArm(const Eigen::Matrix3d& orientation) {
    return ArmCollisionModel(3, 1, [orientation](const Eigen::VectorXd& q) {
        Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
        frame.linear() = orientation;
        frame.translation() = q;
        return LinkFrames{frame};
    });
}

std::string inputError(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("<not an InputError: ") + e.what() + ">";
    }
    return "<no exception>";
}

// Setup: one link, a capsule r = 0.05 from the origin to (1, 0, 0); a 0.2 box centred at (0.5, 0, 0).
// Expect a contact naming the link and the box.
GTEST_TEST(CollisionWorld, CapsuleSurelyHitsBox) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.2, 0.2, 0.2), at(0.5, 0, 0), "crate");
    world.setArm(planarArm({1.0}, 0.05));
    const auto contact = world.contact(joints({0.0}));
    ASSERT_TRUE(contact.has_value());
    EXPECT_EQ(contact->first, "link0");
    EXPECT_EQ(contact->second, "crate");
    EXPECT_FALSE(contact->self);
    EXPECT_FALSE(world.stateValid(joints({0.0})));
}

// Setup: the same link and a 0.2 box at (0.5, 0.5, 0), off the link's line. Expect no contact at q = 0,
// and a contact at q = pi/4, where the link points at the box.
GTEST_TEST(CollisionWorld, CapsuleSurelyMissesBox) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.2, 0.2, 0.2), at(0.5, 0.5, 0));
    world.setArm(planarArm({1.0}, 0.05));
    EXPECT_TRUE(world.stateValid(joints({0.0})));
    EXPECT_FALSE(world.stateValid(joints({kPi / 4})));
}

// Setup: a 1 m link sweeping from q = 0 to q = pi past a 1 cm thick wall standing across +y at (0, 0.6).
// Expect both endpoints free, the motion (either way) invalid at 0.05 rad, and - as documented - valid when
// the resolution is so coarse that only the endpoints are checked.
GTEST_TEST(CollisionWorld, MotionThroughThinWallIsInvalid) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.01, 0.3, 0.3), at(0, 0.6, 0), "wall");
    world.setArm(planarArm({1.0}, 0.02));
    const Eigen::VectorXd q0 = joints({0.0}), q1 = joints({kPi});
    ASSERT_TRUE(world.stateValid(q0));
    ASSERT_TRUE(world.stateValid(q1));
    EXPECT_FALSE(world.stateValid(joints({kPi / 2})));
    EXPECT_FALSE(world.motionFree(q0, q1, 0.05));
    EXPECT_FALSE(world.motionFree(q1, q0, 0.05));
    EXPECT_EQ(world.motionSteps(q0, q1, 10.0), 2u);
    EXPECT_TRUE(world.motionFree(q0, q1, 10.0));
}

// Setup: the 1 m link sweeping 0 -> pi past the thin wall at (0, 0.6), watched by an observer. Expect the
// motion asked either way to check the same configurations in the same order with the same verdict, and
// with a stop report, walked from the caller's start: the last free state before the wall, free itself,
// its fraction (k - 1) / n, and the wall named, from either end.
GTEST_TEST(CollisionWorld, MotionFreeIsTheSameBothWaysAndSaysWhereItStopped) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.01, 0.3, 0.3), at(0, 0.6, 0), "wall");
    world.setArm(planarArm({1.0}, 0.02));
    std::vector<MotionRecord> seen;
    world.observeMotions([&seen](const MotionRecord& m) { seen.push_back(m); });
    const Eigen::VectorXd q0 = joints({0.0}), q1 = joints({kPi});
    EXPECT_FALSE(world.motionFree(q0, q1, 0.05));
    EXPECT_FALSE(world.motionFree(q1, q0, 0.05));
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0].from, seen[1].from);
    EXPECT_EQ(seen[0].to, seen[1].to);
    EXPECT_EQ(seen[0].states, seen[1].states);
    EXPECT_FALSE(seen[0].free);
    world.observeMotions({});
    const std::size_t n = world.motionSteps(q0, q1, 0.05) - 1;
    for (const Eigen::VectorXd* from : {&q0, &q1}) {
        const Eigen::VectorXd& to = from == &q0 ? q1 : q0;
        MotionStop stop;
        EXPECT_FALSE(world.motionFree(*from, to, 0.05, &stop));
        EXPECT_EQ(stop.states, n + 1);
        ASSERT_GT(stop.firstContactStep, 0u);
        EXPECT_DOUBLE_EQ(stop.lastFreeFraction, static_cast<double>(stop.firstContactStep - 1) / n);
        EXPECT_LT(stop.lastFreeFraction, 0.5);  // the wall is at pi / 2, past half way from either end
        EXPECT_TRUE(world.stateValid(stop.lastFree));
        EXPECT_NEAR(std::abs(stop.lastFree[0] - (*from)[0]), stop.lastFreeFraction * kPi, 1e-12);
        EXPECT_EQ(stop.contact.second, "wall");
    }
}

// Setup: a free 1-joint motion 0 -> 1 rad at resolution 0.125, then a state check, then a motion ending in
// a box. Expect 9 states (n = 8), counters 9/1, +1 for the state, +2 states for the blocked motion (the
// canonical segment runs from the smaller configuration, -pi/2 in the box, to 0: its end 0 is checked
// first, then its start), zeros after reset; motionSteps counts nothing.
GTEST_TEST(CollisionWorld, CountersCount) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.2, 0.2, 0.2), at(0, -0.5, 0));
    world.setArm(planarArm({1.0}, 0.05));
    EXPECT_EQ(world.counters().stateChecks, 0u);
    EXPECT_EQ(world.motionSteps(joints({0.0}), joints({1.0}), 0.125), 9u);
    EXPECT_EQ(world.counters().stateChecks, 0u);
    EXPECT_TRUE(world.motionFree(joints({0.0}), joints({1.0}), 0.125));
    EXPECT_EQ(world.counters().stateChecks, 9u);
    EXPECT_EQ(world.counters().motionChecks, 1u);
    EXPECT_TRUE(world.stateValid(joints({0.5})));
    EXPECT_EQ(world.counters().stateChecks, 10u);
    EXPECT_FALSE(world.motionFree(joints({0.0}), joints({-kPi / 2}), 0.01));
    EXPECT_EQ(world.counters().stateChecks, 12u);
    EXPECT_EQ(world.counters().motionChecks, 2u);
    EXPECT_TRUE(world.framesValid(planarFk({1.0})(joints({0.0}))));
    EXPECT_EQ(world.counters().stateChecks, 13u);
    EXPECT_TRUE(world.motionFree(joints({0.3}), joints({0.3}), 0.01));  // q0 == q1: one state
    EXPECT_EQ(world.counters().stateChecks, 14u);
    world.resetCounters();
    EXPECT_EQ(world.counters().stateChecks, 0u);
    EXPECT_EQ(world.counters().motionChecks, 0u);
}

// Setup: a free motion 0 -> 0.875 rad at 0.125 rad, with forward kinematics that records what it is asked.
// Expect exactly the 8 configurations k * 0.125, k = 0..7, each once, the end first and the start second.
GTEST_TEST(CollisionWorld, MotionChecksEvenlySpacedConfigurationsOnce) {
    auto asked = std::make_shared<std::vector<double>>();
    const ForwardKinematics fk = planarFk({1.0});
    ArmCollisionModel arm(1, 1, [asked, fk](const Eigen::VectorXd& q) {
        asked->push_back(q[0]);
        return fk(q);
    });
    arm.addCapsuleBetween(0, 0.05, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0));
    CollisionWorld world;
    world.setArm(arm);
    EXPECT_TRUE(world.motionFree(joints({0.0}), joints({0.875}), 0.125));
    ASSERT_EQ(asked->size(), 8u);
    EXPECT_EQ((*asked)[0], 0.875);
    EXPECT_EQ((*asked)[1], 0.0);
    std::vector<double> sorted = *asked;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < sorted.size(); ++k) EXPECT_NEAR(sorted[k], 0.125 * static_cast<double>(k), 1e-12);
}

// Setup: a wall across +x at (0.6, 0) and a continuous joint moving 3.0 -> -3.0 rad at 0.125 rad. Expect
// the long way (through 0, no wrap: 48 + 1 states) to hit the wall and the short way (through pi, wrap on:
// ceil(0.283 / 0.125) + 1 = 4 states) to be free.
GTEST_TEST(CollisionWorld, WrappingJointTakesTheShorterArc) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.3, 0.01, 0.3), at(0.6, 0, 0), "wall");
    ArmCollisionModel arm = planarArm({1.0}, 0.02);
    world.setArm(arm);
    const Eigen::VectorXd q0 = joints({3.0}), q1 = joints({-3.0});
    ASSERT_TRUE(world.stateValid(q0));
    ASSERT_TRUE(world.stateValid(q1));
    EXPECT_FALSE(world.motionFree(q0, q1, 0.125));
    EXPECT_EQ(world.motionSteps(q0, q1, 0.125), 49u);
    arm.setWrap({true});
    world.setArm(arm);
    EXPECT_EQ(world.motionSteps(q0, q1, 0.125), 4u);
    EXPECT_TRUE(world.motionFree(q0, q1, 0.125));
    world.resetCounters();
    EXPECT_TRUE(world.motionFree(q0, q1, 0.125));
    EXPECT_EQ(world.counters().stateChecks, 4u);
    // the same arc seen from the wall's side still fails when it crosses 0
    EXPECT_FALSE(world.motionFree(joints({-0.5}), joints({0.5}), 0.1));
}

// Setup: 3-link planar arm (1 m links, r = 0.1), folded so link 2 crosses link 0; no obstacles.
// Expect valid without self-collision, invalid with it (contact link0/link2), valid again once (0, 2) is
// allowed; a pose where only adjacent links overlap (at their joint) stays valid.
GTEST_TEST(CollisionWorld, SelfCollisionSkipsAdjacentLinks) {
    CollisionWorld world;
    world.setArm(planarArm({1.0, 1.0, 1.0}, 0.1));
    const Eigen::VectorXd crossed = joints({0.0, 2.9, -kPi / 2 - 2.9});
    const Eigen::VectorXd folded = joints({0.0, 2.9, 0.0});
    EXPECT_TRUE(world.stateValid(crossed));
    world.setSelfCollision(true);
    const auto contact = world.contact(crossed);
    ASSERT_TRUE(contact.has_value());
    EXPECT_TRUE(contact->self);
    EXPECT_EQ(contact->first, "link0");
    EXPECT_EQ(contact->second, "link2");
    EXPECT_TRUE(world.stateValid(folded));
    ArmCollisionModel arm = planarArm({1.0, 1.0, 1.0}, 0.1);
    EXPECT_TRUE(arm.collisionAllowed(1, 0));
    EXPECT_FALSE(arm.collisionAllowed(0, 2));
    arm.allowCollision(2, 0);
    EXPECT_TRUE(arm.collisionAllowed(0, 2));
    world.setArm(arm);
    EXPECT_TRUE(world.stateValid(crossed));
}

/// Mesh obstacle vs the primitive it models, probed over a grid. A probe position counts only where the
/// primitive's answer is the same for the probe 1 cm thinner and 1 cm thicker (so the 48-gon cylinder's
/// 0.6 mm shortfall cannot matter). Probes are too big to lie wholly inside either solid, where a surface
/// mesh (unlike the primitive) reports nothing.
struct Probe {
    std::string name;
    std::function<void(ArmCollisionModel&, double inflate)> add;
    Eigen::Matrix3d orientation;
};

void compareOverGrid(const std::string& meshFile, const std::function<void(CollisionWorld&)>& addPrimitive,
                     const Eigen::Isometry3d& pose, const std::vector<Probe>& probes) {
    CollisionWorld meshWorld;
    meshWorld.addMesh(meshPath(meshFile), pose, Eigen::Vector3d::Ones(), "mesh");
    for (const Probe& probe : probes) {
        std::vector<CollisionWorld> primitive(3);  // thinner, nominal, thicker probe
        for (int k = 0; k < 3; ++k) {
            addPrimitive(primitive[k]);
            ArmCollisionModel arm = probeArm(probe.orientation);
            probe.add(arm, 0.01 * (k - 1));
            primitive[k].setArm(arm);
            if (k == 1) meshWorld.setArm(arm);
        }
        int hits = 0, misses = 0, skipped = 0;
        for (double x = -0.9; x <= 0.91; x += 0.15)
            for (double y = -0.9; y <= 0.91; y += 0.15)
                for (double z = -0.9; z <= 0.91; z += 0.15) {
                    const Eigen::Vector3d q = pose * Eigen::Vector3d(x + 0.013, y - 0.007, z + 0.004);
                    const bool thinHit = !primitive[0].stateValid(q), thickHit = !primitive[2].stateValid(q);
                    if (thinHit != thickHit) {
                        ++skipped;
                        continue;
                    }
                    ASSERT_EQ(!primitive[1].stateValid(q), thinHit) << "primitive not monotone at " << q.transpose();
                    ASSERT_EQ(!meshWorld.stateValid(q), thinHit)
                        << meshFile << ", probe " << probe.name << " at " << q.transpose();
                    (thinHit ? hits : misses) += 1;
                }
        EXPECT_GT(hits, 100) << meshFile << " " << probe.name;
        EXPECT_GT(misses, 100) << meshFile << " " << probe.name;
        EXPECT_LT(skipped, (hits + misses) / 10) << meshFile << " " << probe.name;
    }
}

std::vector<Probe> standardProbes() {
    const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
    return {
        {"sphere r=0.35",
         [](ArmCollisionModel& arm, double d) { arm.addSphere(0, 0.35 + d, Eigen::Isometry3d::Identity()); },
         Eigen::Matrix3d::Identity()},
        {"capsule r=0.08 l=1.3",
         [](ArmCollisionModel& arm, double d) { arm.addCapsule(0, 0.08 + d, 1.3, Eigen::Isometry3d::Identity()); },
         tilted},
    };
}

// Setup: the 1 x 0.6 x 0.4 box mesh (every format) and an fcl box at the same tilted pose; sphere and
// capsule probes on a 13^3 grid. Expect identical answers wherever the answer is not within 1 cm of a
// touch, with plenty of hits and misses.
GTEST_TEST(CollisionWorld, MeshBoxMatchesPrimitiveBoxInEveryFormat) {
    const Eigen::Isometry3d pose = at(0.1, -0.2, 0.05, Eigen::Vector3d(0.3, -1, 2), 0.9);
    for (const std::string format : {".stl", "_binary.stl", ".obj", ".ply", ".dae"}) {
        SCOPED_TRACE("box" + format);
        ASSERT_NO_FATAL_FAILURE(compareOverGrid(
            "box" + format, [&](CollisionWorld& w) { w.addBox(Eigen::Vector3d(1.0, 0.6, 0.4), pose); }, pose,
            standardProbes()));
    }
}

// Setup: as above with the 48-sided cylinder mesh (r = 0.3, length 0.8) against an fcl cylinder.
GTEST_TEST(CollisionWorld, MeshCylinderMatchesPrimitiveCylinderInEveryFormat) {
    const Eigen::Isometry3d pose = at(-0.1, 0.05, 0.2, Eigen::Vector3d(1, 1, 0), 0.6);
    for (const std::string format : {".stl", "_binary.stl", ".obj", ".ply", ".dae"}) {
        SCOPED_TRACE("cylinder" + format);
        ASSERT_NO_FATAL_FAILURE(compareOverGrid(
            "cylinder" + format, [&](CollisionWorld& w) { w.addCylinder(0.3, 0.8, pose); }, pose, standardProbes()));
    }
}

// Setup: the same mesh added as two obstacles, and as an arm link, through one cache. Expect one shared
// BVH (pointer equality, use count above the holders) and a single file read.
GTEST_TEST(CollisionWorld, MeshGeometryIsShared) {
    auto cache = std::make_shared<MeshCache>();
    CollisionWorld world(cache);
    world.addMesh(meshPath("box.dae"), at(0, 0, 0));
    world.addMesh(meshPath("box.dae"), at(3, 0, 0));
    ArmCollisionModel arm = probeArm(Eigen::Matrix3d::Identity());
    arm.addMesh(0, meshPath("box.dae"), Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), "tool", cache);
    EXPECT_EQ(world.obstacle(0).collisionGeometry().get(), world.obstacle(1).collisionGeometry().get());
    EXPECT_EQ(world.obstacle(0).collisionGeometry().get(), arm.shapes()[0].geometry.get());
    EXPECT_GE(world.obstacle(0).collisionGeometry().use_count(), 4);  // cache + 2 obstacles + link
    EXPECT_EQ(cache->fileLoads(), 1u);
    world.addMesh(meshPath("box.dae"), at(6, 0, 0), Eigen::Vector3d(2, 2, 2));
    EXPECT_NE(world.obstacle(2).collisionGeometry().get(), world.obstacle(0).collisionGeometry().get());
    EXPECT_EQ(cache->fileLoads(), 2u);
}

// Setup: a mesh box (1 x 0.6 x 0.4) as the link, against a box and a mesh cylinder. Expect mesh-primitive
// and mesh-mesh contacts where they overlap by 5 cm and none 5 cm apart.
GTEST_TEST(CollisionWorld, MeshLinkAgainstPrimitiveAndMesh) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.2, 0.2, 0.2), at(0, 0, 0), "block");
    world.addMesh(meshPath("cylinder.obj"), at(3, 0, 0), Eigen::Vector3d::Ones(), "drum");
    ArmCollisionModel arm = probeArm(Eigen::Matrix3d::Identity());
    arm.addMesh(0, meshPath("box.stl"), Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), "tool");
    world.setArm(arm);
    EXPECT_FALSE(world.stateValid(joints({0.55, 0, 0})));  // box face at x = 0.05 inside the block's 0.1
    EXPECT_TRUE(world.stateValid(joints({0.65, 0, 0})));
    const auto contact = world.contact(joints({3.0 - 0.75, 0, 0}));  // tool face 5 cm into the drum
    ASSERT_TRUE(contact.has_value());
    EXPECT_EQ(contact->second, "drum");
    EXPECT_TRUE(world.stateValid(joints({3.0 - 0.85, 0, 0})));
}

// Setup: the scene meshes as obstacles and small sphere probes. Expect hits on the belt top, a leg, the
// bucket wall, the table and a shelf board; misses above the belt, inside the bucket, above the table.
GTEST_TEST(CollisionWorld, SceneMeshesAreSolidWhereExpected) {
    struct Case {
        std::string mesh;
        Eigen::Vector3d where;
        double radius;
        bool hit;
    };
    const std::vector<Case> cases = {
        {"conveyor.dae", {0.0, 0.0, 0.85}, 0.1, true},  {"conveyor.dae", {0.0, 0.0, 1.0}, 0.1, false},
        {"conveyor.dae", {0.9, 0.2, 0.3}, 0.05, true},  {"conveyor.dae", {0.0, 0.0, 0.5}, 0.1, false},
        {"bucket.stl", {0.0, 0.0, 0.15}, 0.05, false},  {"bucket.stl", {0.14, 0.0, 0.15}, 0.02, true},
        {"workcell.obj", {0.0, 0.0, 0.77}, 0.05, true}, {"workcell.obj", {0.0, 0.0, 1.0}, 0.05, false},
        {"workcell.obj", {0.0, 0.6, 1.21}, 0.03, true},
    };
    for (const auto& c : cases) {
        CollisionWorld world;
        world.addMesh(meshPath(c.mesh));
        ArmCollisionModel arm = probeArm(Eigen::Matrix3d::Identity());
        arm.addSphere(0, c.radius, Eigen::Isometry3d::Identity());
        world.setArm(arm);
        EXPECT_EQ(!world.stateValid(c.where), c.hit) << c.mesh << " at " << c.where.transpose();
    }
}

// Setup: two threads checking the same world 2000 times each. Expect the single-thread answers and a
// combined state count of 4000.
GTEST_TEST(CollisionWorld, ConcurrentChecks) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(0.2, 0.2, 0.2), at(0.5, 0.5, 0));
    world.setArm(planarArm({1.0, 0.5}, 0.05));
    std::vector<int> wrong(2, 0);
    auto run = [&](int t) {
        for (int i = 0; i < 2000; ++i) {
            const double a = (i % 2 == 0) ? 0.0 : kPi / 4;
            if (world.stateValid(joints({a, 0.0})) != (i % 2 == 0)) ++wrong[static_cast<std::size_t>(t)];
        }
    };
    std::thread first(run, 0), second(run, 1);
    first.join();
    second.join();
    EXPECT_EQ(wrong[0] + wrong[1], 0);
    EXPECT_EQ(world.counters().stateChecks, 4000u);
}

// Setup: bad obstacle and link-shape values. Expect InputErrors naming the obstacle/shape and the value;
// for a link index the arm does not have, std::out_of_range naming it.
GTEST_TEST(CollisionWorld, BadObstaclesAndShapesThrow) {
    CollisionWorld world;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::string m = inputError([&] { world.addBox(Eigen::Vector3d(1, 0, 1), at(0, 0, 0), "crate"); });
    EXPECT_NE(m.find("crate"), std::string::npos) << m;
    EXPECT_NE(m.find("(1, 0, 1)"), std::string::npos) << m;
    m = inputError([&] { world.addCylinder(-0.5, 1.0, at(0, 0, 0), "drum"); });
    EXPECT_NE(m.find("drum"), std::string::npos) << m;
    EXPECT_NE(m.find("-0.5"), std::string::npos) << m;
    m = inputError([&] { world.addCylinder(0.5, 0.0, at(0, 0, 0), "drum"); });
    EXPECT_NE(m.find("length"), std::string::npos) << m;
    m = inputError([&] { world.addSphere(nan, at(0, 0, 0), "ball"); });
    EXPECT_NE(m.find("ball"), std::string::npos) << m;
    EXPECT_NE(m.find("nan"), std::string::npos) << m;
    m = inputError([&] { world.addBox(Eigen::Vector3d(1, 1, 1), at(nan, 0, 0), "crate"); });
    EXPECT_NE(m.find("pose"), std::string::npos) << m;
    m = inputError([&] { world.addMesh(meshPath("no_such.stl")); });
    EXPECT_NE(m.find(meshPath("no_such.stl")), std::string::npos) << m;
    EXPECT_EQ(world.obstacleCount(), 0u);

    ArmCollisionModel arm = planarArm({1.0}, 0.05);
    m = inputError([&] { arm.addCapsule(0, 0.0, 1.0, Eigen::Isometry3d::Identity(), "forearm"); });
    EXPECT_NE(m.find("forearm"), std::string::npos) << m;
    EXPECT_NE(m.find("radius"), std::string::npos) << m;
    m = inputError([&] { arm.addCapsule(0, 0.1, -1.0, Eigen::Isometry3d::Identity(), "forearm"); });
    EXPECT_NE(m.find("-1"), std::string::npos) << m;
    m = inputError([&] { arm.addBox(0, Eigen::Vector3d(0.1, -0.1, 0.1), Eigen::Isometry3d::Identity(), "hand"); });
    EXPECT_NE(m.find("hand"), std::string::npos) << m;
    try {  // a link the arm does not have: the caller's mistake, not the user's
        arm.addSphere(3, 0.1, Eigen::Isometry3d::Identity(), "tip");
        ADD_FAILURE() << "no exception for link index 3";
    } catch (const std::out_of_range& e) {
        EXPECT_NE(std::string(e.what()).find("link index 3"), std::string::npos) << e.what();
    }
    m = inputError(
        [&] { arm.addMesh(0, meshPath("box.obj"), Eigen::Vector3d(1, 1, 0), Eigen::Isometry3d::Identity()); });
    EXPECT_NE(m.find("scale"), std::string::npos) << m;
    try {
        arm.allowCollision(0, 7);
        ADD_FAILURE() << "no exception for link index 7";
    } catch (const std::out_of_range& e) {
        EXPECT_NE(std::string(e.what()).find("7"), std::string::npos) << e.what();
    }
    EXPECT_EQ(arm.shapes().size(), 1u);
}

// Setup: caller mistakes (wrong joint count, NaN joints, bad resolution, FK returning the wrong number of
// frames, checking without an arm). Expect std::invalid_argument / std::logic_error, and no count.
GTEST_TEST(CollisionWorld, CallerMistakesThrow) {
    CollisionWorld world;
    EXPECT_THROW(world.stateValid(joints({0.0})), std::logic_error);
    world.setArm(planarArm({1.0, 1.0}, 0.05));
    EXPECT_THROW(world.stateValid(joints({0.0})), std::invalid_argument);
    EXPECT_THROW(world.stateValid(joints({0.0, std::numeric_limits<double>::quiet_NaN()})), std::invalid_argument);
    EXPECT_THROW(world.motionFree(joints({0.0, 0.0}), joints({1.0, 0.0}), 0.0), std::invalid_argument);
    EXPECT_THROW(world.motionFree(joints({0.0, 0.0}), joints({1.0, 0.0}), -0.1), std::invalid_argument);
    EXPECT_THROW(world.motionFree(joints({0.0, 0.0}), joints({1.0}), 0.1), std::invalid_argument);
    EXPECT_THROW(world.framesValid(LinkFrames(3)), std::invalid_argument);
    EXPECT_EQ(world.counters().motionChecks, 0u);
    EXPECT_EQ(world.counters().stateChecks, 0u);
    ArmCollisionModel bad(2, 2, [](const Eigen::VectorXd&) { return LinkFrames(1); });
    world.setArm(bad);
    EXPECT_THROW(world.stateValid(joints({0.0, 0.0})), std::invalid_argument);
    EXPECT_THROW(ArmCollisionModel(0, 1, planarFk({})), std::invalid_argument);
    EXPECT_THROW(ArmCollisionModel(1, 1, ForwardKinematics()), std::invalid_argument);
    ArmCollisionModel arm = planarArm({1.0}, 0.05);
    EXPECT_THROW(arm.setWrap({true, false}), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan
