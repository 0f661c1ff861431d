// The arm's disc world: link segments against discs, motions, and the sensor on the sheet graph.
#include <gtest/gtest.h>

#include "sensorplan/eval/DiscWorld.h"

namespace sensorplan::eval {
namespace {

TEST(DiscWorld, SegmentDistance) {
    const Eigen::Vector2d a(0, 0), b(4, 0);
    EXPECT_NEAR(segmentDistance({2, 3}, a, b), 3.0, 1e-12);   // above the middle
    EXPECT_NEAR(segmentDistance({-3, 4}, a, b), 5.0, 1e-12);  // beyond the end a
    EXPECT_NEAR(segmentDistance({1, 1}, a, a), std::sqrt(2.0), 1e-12);
}

// Arm straight along +x (q = 0): link 1 from (0,0) to (5,0), link 2 to (10,0).
TEST(DiscWorld, LinksCollideWithDiscsTheyTouch) {
    const PlanarArm arm = thesisArm(ArmWorldSpec());
    const Eigen::VectorXd straight = Eigen::Vector2d(0, 0);
    EXPECT_TRUE(DiscWorld(arm, {{Eigen::Vector2d(3, 0.5), 0.6}}).collides(straight));   // on link 1
    EXPECT_TRUE(DiscWorld(arm, {{Eigen::Vector2d(8, -0.9), 1.0}}).collides(straight));  // on link 2
    EXPECT_FALSE(DiscWorld(arm, {{Eigen::Vector2d(8, 2.0), 1.0}}).collides(straight));
    EXPECT_FALSE(DiscWorld(arm, {}).collides(straight));
}

// Sweeping joint 1 from -0.5 to 0.5 rad passes the straight arm through a disc at (7, 0); the
// endpoints are clear of it, so only the sampled motion finds the contact, in both directions.
TEST(DiscWorld, MotionsAreSampledAndSymmetric) {
    const PlanarArm arm = thesisArm(ArmWorldSpec());
    const DiscWorld world(arm, {{Eigen::Vector2d(7, 0), 0.3}});
    const Eigen::VectorXd a = Eigen::Vector2d(-0.5, 0), b = Eigen::Vector2d(0.5, 0);
    EXPECT_FALSE(world.collides(a));
    EXPECT_FALSE(world.collides(b));
    EXPECT_FALSE(world.motionFree(a, b, 0.02));
    EXPECT_FALSE(world.motionFree(b, a, 0.02));
    EXPECT_TRUE(world.motionFree(a, Eigen::Vector2d(-0.2, 0), 0.02));
    EXPECT_THROW(world.motionFree(a, b, 0.0), std::invalid_argument);
}

TEST(SheetDiscSensor, NoDiscsEverythingOpenDiscsCloseSymmetrically) {
    const ArmWorldSpec spec;
    const PlanarArm arm = thesisArm(spec);
    const SheetGraph graph(thesisTaskGrid(spec), arm);
    ASSERT_GT(graph.idBound(), 100u);
    const SheetDiscSensor none(graph, DiscWorld(arm, {}));
    EXPECT_EQ(none.closedEdgeCount(), 0u);
    EXPECT_EQ(none.freeVertexCount(), graph.idBound());
    const DiscWorld world(arm, {{Eigen::Vector2d(6.5, 1.0), 1.2}, {Eigen::Vector2d(-4, 6), 1.0}});
    SheetDiscSensor sensor(graph, world);
    EXPECT_GT(sensor.closedEdgeCount(), 0u);
    std::vector<VertexId> nbrs;
    std::size_t closed = 0;
    for (VertexId v = 0; v < graph.idBound(); ++v) {
        graph.neighbors(v, nbrs);
        for (VertexId w : nbrs) {
            EXPECT_EQ(sensor.passable(v, w), sensor.passable(w, v));
            EXPECT_EQ(sensor.tryMove(v, w), sensor.passable(v, w));
            if (!sensor.free(v) || !sensor.free(w)) {
                EXPECT_FALSE(sensor.passable(v, w));
            }
            if (v < w && !sensor.passable(v, w)) ++closed;
        }
    }
    EXPECT_EQ(closed, sensor.closedEdgeCount());
    EXPECT_THROW(SheetDiscSensor(graph, world, -1.0), std::invalid_argument);
}

TEST(SheetDiscSensor, RandomProblemsAreReachableAndSeeded) {
    const ArmWorldSpec spec;
    const PlanarArm arm = thesisArm(spec);
    const SheetGraph graph(thesisTaskGrid(spec), arm);
    for (std::uint64_t i = 0; i < 10; ++i) {
        Rng a = Rng::forTrial(5, "arm", i), b = Rng::forTrial(5, "arm", i);
        const ArmFindProblem p = randomArmFindProblem(spec, graph, a), q = randomArmFindProblem(spec, graph, b);
        EXPECT_EQ(p.start, q.start);
        EXPECT_EQ(p.goalCell, q.goalCell);
        ASSERT_EQ(p.discs.size(), q.discs.size());
        const SheetDiscSensor sensor(graph, DiscWorld(arm, p.discs), spec.motionStep);
        EXPECT_TRUE(sensor.free(p.start));
        EXPECT_NE(graph.cell(p.start), p.goalCell);
        const std::vector<char> reach = sensor.reachable(p.start);
        bool any = false;
        for (VertexId v : graph.group(p.goalCell)) any = any || reach[v];
        EXPECT_TRUE(any);
        // Discs stop once the closed share reaches the drawn target, which is below 0.4.
        EXPECT_LE(sensor.closedEdgeCount(), graph.edgeCount());
        for (const Disc& d : p.discs) EXPECT_GE(d.centre.norm() - d.radius, spec.baseClearance);
    }
}

}  // namespace
}  // namespace sensorplan::eval
