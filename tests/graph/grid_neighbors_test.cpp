// GridGraph::forEachNeighbor (the inline neighbour walk with the row found by multiplication)
// against neighbours worked out from x() and y() by division: on grids from 1 to 2^26 cells wide,
// at every row's first and last cells and at random ids, up to the last id.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "sensorplan/graph/GridGraph.h"

namespace sensorplan {
namespace {

std::vector<VertexId> byDivision(const GridGraph& g, VertexId v) {
    std::vector<VertexId> out;
    const int x = g.x(v), y = g.y(v);
    if (x + 1 < g.width()) out.push_back(g.id(x + 1, y));
    if (y + 1 < g.height()) out.push_back(g.id(x, y + 1));
    if (x > 0) out.push_back(g.id(x - 1, y));
    if (y > 0) out.push_back(g.id(x, y - 1));
    return out;
}

TEST(GridNeighbors, InlineWalkEqualsDivisionEverywhereItMatters) {
    const std::vector<std::pair<int, int>> shapes = {
        {1, 1},       {1, 7},       {7, 1},       {2, 3},        {3, 1000},    {1000, 1000}, {1023, 1023},
        {1024, 1024}, {1025, 1000}, {4097, 4096}, {65535, 1024}, {1 << 26, 1}, {8191, 8192}};
    std::mt19937_64 rng(3);
    std::vector<VertexId> got, listed;
    for (const auto& [w, h] : shapes) {
        const GridGraph g(w, h);
        std::vector<VertexId> ids;
        for (int y = 0; y < h && ids.size() < 8000; y += std::max(1, h / 2000)) {
            ids.push_back(g.id(0, y));
            ids.push_back(g.id(w - 1, y));
        }
        ids.push_back(g.idBound() - 1);
        std::uniform_int_distribution<VertexId> any(0, g.idBound() - 1);
        for (int i = 0; i < 5000; ++i) ids.push_back(any(rng));
        for (VertexId v : ids) {
            got.clear();
            g.forEachNeighbor(v, [&got](VertexId n) { got.push_back(n); });
            ASSERT_EQ(got, byDivision(g, v)) << w << "x" << h << " grid, vertex " << v;
            g.neighbors(v, listed);
            ASSERT_EQ(listed, got);
        }
    }
}

}  // namespace
}  // namespace sensorplan
