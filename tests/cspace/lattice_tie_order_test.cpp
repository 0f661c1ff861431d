// JointLattice::alongLine: the neighbour order of the straight line in joint space (the planners'
// tie_order = straight), which only reorders the graph order's neighbours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "sensorplan/cspace/JointLattice.h"

namespace sensorplan {
namespace {

// Setup: joint 0 bounded in 9 values, joint 1 bounded in 5, a line from [0, 0] to [8, 2]. Expect at
// its start (every share 1) joint order, each joint's step toward the goal first; after one step of
// joint 0 (share 7/8 left against joint 1's 2/2) joint 1 first; after one of each (7/8 against 1/2)
// joint 0 first again (its step toward the goal, then away), then joint 1's.
GTEST_TEST(AlongLine, JointsWithTheLargestShareLeftComeFirst) {
    const JointLattice plain({JointLimits::bounded(0.0, 8.0), JointLimits::bounded(0.0, 4.0)}, {9, 5});
    const JointLattice l = plain.alongLine(plain.id({0, 0}), plain.id({8, 2}));
    EXPECT_TRUE(l.ordersAlongLine());
    EXPECT_FALSE(plain.ordersAlongLine());
    std::vector<VertexId> n;
    l.neighbors(l.id({0, 0}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({1, 0}), l.id({0, 1})}));
    l.neighbors(l.id({1, 0}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({1, 1}), l.id({2, 0}), l.id({0, 0})}));
    l.neighbors(l.id({1, 1}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({2, 1}), l.id({0, 1}), l.id({1, 2}), l.id({1, 0})}));
    // Equal shares (4/8 and 1/2) keep joint order.
    l.neighbors(l.id({4, 1}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({5, 1}), l.id({3, 1}), l.id({4, 2}), l.id({4, 0})}));
    // Past the goal on joint 1 (index 3, 1/2 left against 3/8): its step toward the goal is its - step.
    l.neighbors(l.id({5, 3}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({5, 2}), l.id({5, 4}), l.id({6, 3}), l.id({4, 3})}));
    // At the goal: nothing left on either joint; joint order, + first.
    l.neighbors(l.id({8, 2}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({7, 2}), l.id({8, 3}), l.id({8, 1})}));
}

// Setup: a line that leaves joint 1 where it is. Expect joint 1 last while the arm is on its value,
// and first (back toward it) once the arm is off it, whatever share the other joint has left.
GTEST_TEST(AlongLine, AJointWithNothingToCoverComesFirstOnlyWhenOffItsValue) {
    const JointLattice plain({JointLimits::bounded(0.0, 4.0), JointLimits::bounded(0.0, 4.0)}, {5, 5});
    const JointLattice l = plain.alongLine(plain.id({0, 2}), plain.id({4, 2}));
    std::vector<VertexId> n;
    l.neighbors(l.id({1, 2}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({2, 2}), l.id({0, 2}), l.id({1, 3}), l.id({1, 1})}));
    l.neighbors(l.id({1, 3}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({1, 2}), l.id({1, 4}), l.id({2, 3}), l.id({0, 3})}));
}

// Setup: a continuous joint of 8 values, a line from index 1 to index 6. Expect its step toward the
// goal to be the short way round, across the wrap (the - step: 1 -> 0 -> 7 -> 6).
GTEST_TEST(AlongLine, AContinuousJointGoesTheShortWayRound) {
    const JointLattice plain({JointLimits::unlimited(0.0), JointLimits::bounded(0.0, 1.0)}, {8, 2});
    const JointLattice l = plain.alongLine(plain.id({1, 0}), plain.id({6, 1}));
    std::vector<VertexId> n;
    l.neighbors(l.id({1, 0}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({0, 0}), l.id({2, 0}), l.id({1, 1})}));
    l.neighbors(l.id({0, 1}), n);  // joint 1 done: last
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({7, 1}), l.id({1, 1}), l.id({0, 0})}));
    // Half way round from the goal (index 2): both ways are as short; + first.
    l.neighbors(l.id({2, 1}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({3, 1}), l.id({1, 1}), l.id({2, 0})}));
    EXPECT_THROW(plain.alongLine(0, plain.idBound()), std::invalid_argument);
}

// Setup: a mixed lattice of 4 joints and a line between two far vertices. Expect every vertex's
// neighbours to be the graph order's, reordered; and the walk that always takes the first neighbour
// to reach the goal in as many steps as the L1 bound, staying next to the line: at every vertex on
// it no two joints' shares done differ by more than one step of either (Bresenham's property).
GTEST_TEST(AlongLine, ReordersOnlyAndItsFirstStepsFollowTheLine) {
    const JointLattice plain({JointLimits::unlimited(), JointLimits::bounded(-1.0, 2.0), JointLimits::unlimited(1.0),
                              JointLimits::bounded(0.0, 0.3)},
                             {9, 7, 12, 6});
    const VertexId from = plain.id({0, 6, 2, 0});
    const VertexId to = plain.id({4, 0, 9, 5});  // joint 2: 5 steps the - way round
    const JointLattice l = plain.alongLine(from, to);
    std::vector<VertexId> all, n, m;
    l.vertices(all);
    for (VertexId v : all) {
        l.neighbors(v, n);
        plain.neighbors(v, m);
        std::sort(n.begin(), n.end());
        std::sort(m.begin(), m.end());
        ASSERT_EQ(n, m) << l.describe(v);
        EXPECT_EQ(l.distanceLowerBound(v, to), plain.distanceLowerBound(v, to));
    }
    const std::vector<int> total = {4, 6, 5, 5};
    VertexId v = from;
    std::uint64_t steps = 0;
    for (; v != to && steps < 100; ++steps) {
        l.neighbors(v, n);
        ASSERT_EQ(l.distanceLowerBound(n.front(), to) + 1, l.distanceLowerBound(v, to)) << l.describe(v);
        v = n.front();
        const std::vector<int> a = l.indices(v), b = l.indices(to);
        std::vector<double> done(4);
        for (int j = 0; j < 4; ++j) {
            int left = std::abs(a[j] - b[j]);
            if (j == 0 || j == 2) left = std::min(left, l.steps()[j] - left);
            done[j] = 1.0 - static_cast<double>(left) / total[j];
        }
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
                EXPECT_LE(done[j] - done[k], 1.0 / total[j] + 1e-12) << l.describe(v) << " joints " << j << ", " << k;
    }
    EXPECT_EQ(v, to);
    EXPECT_EQ(steps, plain.distanceLowerBound(from, to));
}

}  // namespace
}  // namespace sensorplan
