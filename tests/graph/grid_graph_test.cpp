// GridGraph: the full grid as topology, the true map (blocked cells, cut edges) and the oracle BFS.
#include <gtest/gtest.h>

#include <vector>

#include "sensorplan/graph/GridGraph.h"

namespace sensorplan {
namespace {

TEST(GridGraph, NeighboursEastSouthWestNorth) {
    const GridGraph g(3, 3);
    std::vector<VertexId> out;
    g.neighbors(g.id(1, 1), out);
    EXPECT_EQ(out, (std::vector<VertexId>{g.id(2, 1), g.id(1, 2), g.id(0, 1), g.id(1, 0)}));
    g.neighbors(g.id(0, 0), out);
    EXPECT_EQ(out, (std::vector<VertexId>{g.id(1, 0), g.id(0, 1)}));
}

// 4 x 3, a wall at x = 1 except (1, 2), and the edge (1, 2)-(2, 2) cut: the right half is cut off.
TEST(GridGraph, ReachableFromFollowsPassableEdgesOnly) {
    GridGraph g(4, 3);
    g.setBlocked(g.id(1, 0));
    g.setBlocked(g.id(1, 1));
    const std::vector<char> left = g.reachableFrom(g.id(0, 0));
    EXPECT_TRUE(left[g.id(3, 0)]);  // through (1, 2)
    g.cutEdge(g.id(1, 2), g.id(2, 2));
    const std::vector<char> cut = g.reachableFrom(g.id(0, 0));
    EXPECT_EQ(cut, (std::vector<char>{1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0}));
    EXPECT_EQ(g.reachableFrom(g.id(1, 0)), (std::vector<char>{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
}

TEST(GridGraph, DistanceLowerBoundIsManhattan) {
    GridGraph g(7, 5);
    EXPECT_EQ(g.distanceLowerBound(g.id(0, 0), g.id(6, 4)), 10u);
    EXPECT_EQ(g.distanceLowerBound(g.id(6, 4), g.id(0, 0)), 10u);
    EXPECT_EQ(g.distanceLowerBound(g.id(3, 1), g.id(1, 3)), 4u);
    EXPECT_EQ(g.distanceLowerBound(g.id(2, 2), g.id(2, 2)), 0u);
}

}  // namespace
}  // namespace sensorplan
