// crossSection: obstacle outlines in a horizontal plane, checked against shapes whose sections are known.
#include "sensorplan/collision/CrossSection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Angles.h"

namespace {

using namespace sensorplan;

double perimeter(const std::vector<SectionEdge>& edges) {
    double sum = 0.0;
    for (const SectionEdge& e : edges) sum += (e.ends[1] - e.ends[0]).norm();
    return sum;
}

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0, double roll = 0.0) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(x, y, z);
    p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return p;
}

// Setup: a 2 x 1 x 1 box turned 45 degrees about z, centred at (3, 1, 0). Expect its z = 0.2 section to
// be the turned 2 x 1 rectangle: perimeter 6, every edge end on the rectangle's outline, and
// nothing above its top (z = 0.5).
GTEST_TEST(CrossSection, ARotatedBoxIsCutAsItsRotatedRectangle) {
    CollisionWorld world;
    world.addBox(Eigen::Vector3d(2, 1, 1), at(3, 1, 0, kPi / 4), "turned");
    const auto edges = crossSection(world, 0.2);
    ASSERT_FALSE(edges.empty());
    EXPECT_NEAR(perimeter(edges), 6.0, 1e-9);
    const Eigen::Rotation2Dd back(-kPi / 4);
    for (const SectionEdge& e : edges) {
        EXPECT_EQ(e.obstacle, 0u);
        for (const Eigen::Vector2d& p : e.ends) {
            const Eigen::Vector2d local = back * (p - Eigen::Vector2d(3, 1));
            const double onOutline = std::min(std::abs(std::abs(local.x()) - 1.0), std::abs(std::abs(local.y()) - 0.5));
            EXPECT_LT(onOutline, 1e-9) << p.transpose();
            EXPECT_LE(std::abs(local.x()), 1.0 + 1e-9);
            EXPECT_LE(std::abs(local.y()), 0.5 + 1e-9);
        }
    }
    EXPECT_TRUE(crossSection(world, 0.6).empty());
}

// Setup: a sphere of radius 1 centred at z = 0.5, and a cylinder (radius 0.5, length 2) lying along y
// on the axis z = 0, both cut at z = 0.1 (off the tessellation's corners). Expect a circle of radius
// sqrt(1 - 0.4^2) and a 2 x 2 sqrt(0.5^2 - 0.1^2) rectangle, within the 64-gon's error.
GTEST_TEST(CrossSection, SpheresAndCylindersCutAsCirclesAndRectangles) {
    CollisionWorld world;
    world.addSphere(1.0, at(0, 0, 0.5), "ball");
    world.addCylinder(0.5, 2.0, at(5, 0, 0, 0, kPi / 2), "log");
    const auto edges = crossSection(world, 0.1);
    std::vector<SectionEdge> ball, log;
    for (const SectionEdge& e : edges) (e.obstacle == 0 ? ball : log).push_back(e);
    const double r = std::sqrt(1.0 - 0.4 * 0.4), w = 2 * std::sqrt(0.25 - 0.01);
    EXPECT_NEAR(perimeter(ball), 2 * kPi * r, 2 * kPi * r * 2e-3);
    for (const SectionEdge& e : ball) EXPECT_NEAR(e.ends[0].norm(), r, 1e-9);
    EXPECT_NEAR(perimeter(log), 2 * (w + 2), 2 * (w + 2) * 2e-3);
    for (const SectionEdge& e : log)
        for (const Eigen::Vector2d& p : e.ends) {
            EXPECT_LE(std::abs(p.x() - 5), w / 2 + 1e-9);
            EXPECT_LE(std::abs(p.y()), 1.0 + 1e-9);
        }
    EXPECT_TRUE(crossSection(world, 1.6).empty());
}

// Setup: the bundled box mesh (1 x 0.6 x 0.4 m, centred at the origin) placed at (0, 0, 0.1). Expect
// its section at z = 0 to be the 1 x 0.6 rectangle (perimeter 3.2) and nothing at z = 0.31.
GTEST_TEST(CrossSection, AMeshIsSlicedTriangleByTriangle) {
    CollisionWorld world;
    world.addMesh(std::string(SENSORPLAN_DATA_DIR) + "/meshes/box.obj", at(0, 0, 0.1), Eigen::Vector3d::Ones(),
                  "crate");
    const auto edges = crossSection(world, 0.0);
    EXPECT_NEAR(perimeter(edges), 3.2, 1e-6);
    for (const SectionEdge& e : edges)
        for (const Eigen::Vector2d& p : e.ends) {
            EXPECT_LE(std::abs(p.x()), 0.5 + 1e-6);
            EXPECT_LE(std::abs(p.y()), 0.3 + 1e-6);
        }
    EXPECT_TRUE(crossSection(world, 0.31).empty());
}

}  // namespace
