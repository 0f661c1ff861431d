// Random worlds and problems: seeded, obstacle amounts as specified, goals reachable.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/eval/Random.h"

namespace sensorplan::eval {
namespace {

TEST(Rng, SameStreamSameNumbersOtherStreamOtherNumbers) {
    Rng a = Rng::forTrial(1, "x", 5), b = Rng::forTrial(1, "x", 5), c = Rng::forTrial(1, "x", 6),
        d = Rng::forTrial(2, "x", 5), e = Rng::forTrial(1, "y", 5);
    const std::uint64_t first = a.next();
    EXPECT_EQ(first, b.next());
    EXPECT_NE(first, c.next());
    EXPECT_NE(first, d.next());
    EXPECT_NE(first, e.next());
    std::set<std::uint64_t> seen;
    for (int i = 0; i < 2000; ++i) {
        const std::uint64_t v = a.below(7);
        ASSERT_LT(v, 7u);
        seen.insert(v);
        const double u = a.unit();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        const int k = a.between(-3, 3);
        ASSERT_GE(k, -3);
        ASSERT_LE(k, 3);
    }
    EXPECT_EQ(seen.size(), 7u);
}

TEST(GridWorlds, CutEdgesCloseExactlyTheTargetFraction) {
    for (std::uint64_t i = 0; i < 20; ++i) {
        Rng rng = Rng::forTrial(3, "worlds", i);
        const GridWorldSpec spec;  // 20 x 20, f ~ U[0, 0.4]
        const GridWorld w = randomGridWorld(spec, rng);
        const double edges = 2.0 * 20 * 19;
        EXPECT_EQ(w.closedEdgeCount, static_cast<std::size_t>(std::llround(w.targetFraction * edges)));
        EXPECT_EQ(w.grid.cutEdgeCount(), w.closedEdgeCount);
        EXPECT_GE(w.targetFraction, 0.0);
        EXPECT_LT(w.targetFraction, 0.4);
    }
}

TEST(GridWorlds, BlockedClustersCloseAtLeastTheTarget) {
    for (std::uint64_t i = 0; i < 20; ++i) {
        Rng rng = Rng::forTrial(3, "clusters", i);
        GridWorldSpec spec;
        spec.obstacles = ObstacleKind::BlockedClusters;
        const GridWorld w = randomGridWorld(spec, rng);
        EXPECT_GE(static_cast<double>(w.closedEdgeCount) + 0.5, w.targetFraction * 760.0);
        EXPECT_EQ(w.grid.cutEdgeCount(), 0u);
        std::size_t blocked = 0;
        for (VertexId v = 0; v < w.grid.idBound(); ++v) blocked += w.grid.blocked(v);
        if (w.obstacleCount > 0) {
            EXPECT_GE(blocked, 4u);  // every rectangle is at least 2 x 2
        }
    }
}

GTEST_TEST(GridWorlds, CutWallsAreStraightRunsOfCutEdgesUpToTheTarget) {
    // Setup: 20 worlds of walls of 3..5 cut edges on 20x20. Expect: no blocked cell; at least
    // round(f E) edges cut, and fewer than one wall more (a wall adds at most 5); every cut edge
    // has a parallel cut neighbour along its wall line (no wall is a single edge), so they are
    // not the small obstacles of fig. 7-15.
    for (std::uint64_t i = 0; i < 20; ++i) {
        Rng rng = Rng::forTrial(5, "walls", i);
        GridWorldSpec spec;
        spec.obstacles = ObstacleKind::CutWalls;
        spec.minWallLength = 3;
        spec.maxWallLength = 5;
        const GridWorld w = randomGridWorld(spec, rng);
        const GridGraph& g = w.grid;
        const auto target = static_cast<std::size_t>(std::llround(w.targetFraction * 760.0));
        EXPECT_GE(w.closedEdgeCount, target);
        EXPECT_LT(w.closedEdgeCount, target + 5);
        EXPECT_EQ(w.grid.cutEdgeCount(), w.closedEdgeCount);
        for (VertexId v = 0; v < g.idBound(); ++v) EXPECT_FALSE(g.blocked(v));
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 20; ++x) {
                // A vertical edge (x,y)-(x,y+1) lies on a horizontal wall: its row neighbours x-1, x+1.
                if (y + 1 < 20 && g.cut(g.id(x, y), g.id(x, y + 1))) {
                    const bool left = x > 0 && g.cut(g.id(x - 1, y), g.id(x - 1, y + 1));
                    const bool right = x + 1 < 20 && g.cut(g.id(x + 1, y), g.id(x + 1, y + 1));
                    EXPECT_TRUE(left || right) << "world " << i << ": lone cut at " << x << "," << y;
                }
                if (x + 1 < 20 && g.cut(g.id(x, y), g.id(x + 1, y))) {
                    const bool up = y > 0 && g.cut(g.id(x, y - 1), g.id(x + 1, y - 1));
                    const bool down = y + 1 < 20 && g.cut(g.id(x, y + 1), g.id(x + 1, y + 1));
                    EXPECT_TRUE(up || down) << "world " << i << ": lone cut at " << x << "," << y;
                }
            }
    }
    GridWorldSpec bad;
    bad.minWallLength = 4;
    bad.maxWallLength = 3;
    Rng rng(1);
    EXPECT_THROW(randomGridWorld(bad, rng), std::invalid_argument);
}

TEST(GridWorlds, FindProblemsHaveReachableGoalsAndRepeatPerSeed) {
    for (std::uint64_t i = 0; i < 30; ++i) {
        Rng a = Rng::forTrial(11, "find", i), b = Rng::forTrial(11, "find", i);
        GridWorldSpec spec;
        spec.width = spec.height = 10;
        const GridFindProblem p = randomFindProblem(spec, a), q = randomFindProblem(spec, b);
        EXPECT_NE(p.start, p.goal);
        EXPECT_TRUE(reachableCells(p.world.grid, p.start)[p.goal]);
        EXPECT_EQ(p.start, q.start);
        EXPECT_EQ(p.goal, q.goal);
        EXPECT_EQ(p.world.closedEdgeCount, q.world.closedEdgeCount);
        EXPECT_EQ(p.rejectedDraws, q.rejectedDraws);
    }
}

TEST(GridWorlds, BadSpecThrowsNamingTheField) {
    Rng rng(1);
    GridWorldSpec spec;
    spec.width = 1;
    EXPECT_THROW(randomGridWorld(spec, rng), std::invalid_argument);
    spec = GridWorldSpec();
    spec.maxClosedFraction = 1.5;
    try {
        randomGridWorld(spec, rng);
        FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("maxClosedFraction"), std::string::npos) << e.what();
    }
    spec = GridWorldSpec();
    spec.minClusterSide = 3;
    spec.maxClusterSide = 2;
    EXPECT_THROW(randomGridWorld(spec, rng), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan::eval
