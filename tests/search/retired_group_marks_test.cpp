// The incremental marker driven directly, without an agent: random goal groups retired anywhere,
// random edges closed, and the lowest marked neighbour read at random vertices (not only where an
// agent stands), every read compared with a from-scratch BFS (CheckedMarker: the vertex, so the
// graph-order tie-break, and the mark). Reads away from the change are where a lazily propagated
// mark is most often read before its frontier arrives.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/GoalSet.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/MarkingKind.h"
#include "sensorplan/search/detail/IncrementalMarker.h"

namespace sensorplan {
namespace {

struct Counts {
    std::uint64_t reads = 0;
    std::uint64_t retired = 0;
};

/// One random history on a W x H grid: groups of 1..maxGroup cells, then events until every group
/// is retired. @return the reads checked; throws std::logic_error on the first wrong read.
Counts runHistory(int w, int h, int maxGroup, MarkingKind kind, std::mt19937_64& rng) {
    GridGraph grid(w, h);
    Knowledge knowledge(grid);
    std::vector<VertexId> cells(static_cast<std::size_t>(grid.idBound()));
    for (VertexId v = 0; v < grid.idBound(); ++v) cells[v] = v;
    std::shuffle(cells.begin(), cells.end(), rng);
    GoalSet goals;
    std::vector<VertexId> firstOf;
    std::uniform_int_distribution<int> size(1, maxGroup);
    for (std::size_t k = 0; k < cells.size();) {
        const std::size_t take = std::min<std::size_t>(size(rng), cells.size() - k);
        std::vector<VertexId> g(cells.begin() + static_cast<std::ptrdiff_t>(k),
                                cells.begin() + static_cast<std::ptrdiff_t>(k + take));
        std::sort(g.begin(), g.end());
        goals.addGroup(g);
        firstOf.push_back(g.front());
        k += take;
    }
    MarkerTuning tuning;
    tuning.adaptiveFallbackFloor = 16;  // adaptive hands over to the wavefront within a history
    tuning.adaptiveFallbackPerVertex = 2;
    CheckedMarker marker(makeMarker(kind, knowledge, goals, MarkPolicy::AllVertices, tuning));
    std::uniform_int_distribution<VertexId> anyCell(0, grid.idBound() - 1);
    std::uniform_int_distribution<int> event(0, 9);
    std::vector<VertexId> nbrs;
    Counts counts;
    std::vector<std::size_t> active(firstOf.size());
    for (std::size_t i = 0; i < active.size(); ++i) active[i] = i;
    std::shuffle(active.begin(), active.end(), rng);
    while (!active.empty()) {
        const int e = event(rng);
        if (e < 2) {  // retire a group, wherever its members are
            const std::vector<VertexId> members = goals.retire(firstOf[active.back()]);
            active.pop_back();
            marker.onGoalsRetired(members);
            ++counts.retired;
        } else if (e < 3) {  // close a random edge
            const VertexId u = anyCell(rng);
            grid.neighbors(u, nbrs);
            const VertexId v = nbrs[std::uniform_int_distribution<std::size_t>(0, nbrs.size() - 1)(rng)];
            if (!knowledge.closed(u, v)) {
                knowledge.setEdge(u, v, EdgeStatus::Closed);
                marker.onEdgeClosed(u, v);
            }
        } else {  // read anywhere
            marker.lowestNeighbor(anyCell(rng));
            ++counts.reads;
        }
    }
    return counts;
}

class RetiredGroupMarks : public ::testing::TestWithParam<MarkingKind> {};

TEST_P(RetiredGroupMarks, EveryReadAnywhereMatchesAFreshBfs) {
    std::mt19937_64 rng(0x5EEDu);
    Counts total;
    for (int n : {3, 5, 8, 12})
        for (int maxGroup : {1, 3, 8})
            for (int i = 0; i < 40; ++i) {
                Counts c;
                try {
                    c = runHistory(n, n, maxGroup, GetParam(), rng);
                } catch (const std::logic_error& e) {
                    FAIL() << toString(GetParam()) << " " << n << "x" << n << " groups of up to " << maxGroup
                           << ", history " << i << ": " << e.what();
                }
                total.reads += c.reads;
                total.retired += c.retired;
            }
    EXPECT_GT(total.reads, 20000u);
    EXPECT_GT(total.retired, 5000u);
}

INSTANTIATE_TEST_SUITE_P(Markers, RetiredGroupMarks,
                         ::testing::Values(MarkingKind::Incremental, MarkingKind::Focused, MarkingKind::Adaptive),
                         [](const auto& param_info) { return std::string(toString(param_info.param)); });

}  // namespace
}  // namespace sensorplan
