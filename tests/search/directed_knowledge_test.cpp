// Directed knowledge (Knowledge(graph, true)): each direction of an edge has its own status, for
// spaces whose motions may succeed one way and fail the other (a forward-only car). The marks of
// a marker over it follow the directions not known closed, and any marking kind gives the
// wavefront, the one marker whose sweep reads in-neighbours.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/search/GoalSet.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Marker.h"

namespace sensorplan {
namespace {

bool lists(const std::vector<VertexId>& ids, VertexId v) {
    return std::find(ids.begin(), ids.end(), v) != ids.end();
}

std::vector<VertexId> liveIn(const Knowledge& k, VertexId w) {
    std::vector<VertexId> buffer, out;
    k.forEachLiveInNeighbor(w, buffer, [&out](VertexId u) { out.push_back(u); });
    return out;
}

/// Checks one closed direction u -> v on @p k: the other direction stays unknown.
void expectOneWayClosed(Knowledge& k, VertexId u, VertexId v) {
    k.setEdge(u, v, EdgeStatus::Closed);
    EXPECT_EQ(k.edge(u, v), EdgeStatus::Closed);
    EXPECT_EQ(k.edge(v, u), EdgeStatus::Unknown);
    EXPECT_EQ(k.closedEdgeCount(), 1u);
    std::vector<VertexId> live;
    k.liveNeighbors(u, live);
    EXPECT_FALSE(lists(live, v));
    k.liveNeighbors(v, live);
    EXPECT_TRUE(lists(live, u));
    EXPECT_FALSE(lists(liveIn(k, v), u));  // u's mark no longer comes from v
    EXPECT_TRUE(lists(liveIn(k, u), v));
    k.setEdge(v, u, EdgeStatus::Open);
    EXPECT_EQ(k.edge(v, u), EdgeStatus::Open);
    EXPECT_EQ(k.edge(u, v), EdgeStatus::Closed);
    EXPECT_EQ(k.knownEdgeCount(), 2u);  // one per direction
    std::vector<std::pair<VertexId, VertexId>> known;
    k.forEachKnownEdge([&](VertexId a, VertexId b, EdgeStatus) { known.emplace_back(a, b); });
    std::sort(known.begin(), known.end());
    std::vector<std::pair<VertexId, VertexId>> want{{u, v}, {v, u}};
    std::sort(want.begin(), want.end());
    EXPECT_EQ(known, want);
    EXPECT_EQ(k.shortestOpenPath(v, u), (std::vector<VertexId>{v, u}));
    EXPECT_TRUE(k.shortestOpenPath(u, v).empty());
}

GTEST_TEST(DirectedKnowledge, KeepsEachDirectionApart) {
    const JointLattice lattice({JointLimits{0, 1}, JointLimits{0, 1}}, 4);
    Knowledge k(lattice, true);
    ASSERT_TRUE(k.directed());
    expectOneWayClosed(k, lattice.id({1, 1}), lattice.id({2, 1}));
}

GTEST_TEST(DirectedKnowledge, KeepsEachDirectionApartPastTheRecordsDirections) {
    // 9 joints: 18 neighbours, two past the record's kMaxDirections (the overflow map).
    const JointLattice lattice(std::vector<JointLimits>(9, JointLimits{0, 1}), 3);
    std::vector<VertexId> nbrs;
    const VertexId u = lattice.id(std::vector<int>(9, 1));
    lattice.neighbors(u, nbrs);
    ASSERT_GT(nbrs.size(), Knowledge::kMaxDirections);
    Knowledge k(lattice, true);
    expectOneWayClosed(k, u, nbrs.back());
}

GTEST_TEST(DirectedKnowledge, UndirectedClosesBothWays) {
    const JointLattice lattice({JointLimits{0, 1}, JointLimits{0, 1}}, 4);
    Knowledge k(lattice);
    EXPECT_FALSE(k.directed());
    const VertexId u = lattice.id({1, 1}), v = lattice.id({2, 1});
    k.setEdge(u, v, EdgeStatus::Closed);
    EXPECT_EQ(k.edge(v, u), EdgeStatus::Closed);
    EXPECT_FALSE(lists(liveIn(k, v), u));
    EXPECT_FALSE(lists(liveIn(k, u), v));
}

GTEST_TEST(DirectedKnowledge, MarksFollowTheDirectionsNotKnownClosed) {
    // A path 0 - 1 - 2 - 3 with the goal at 3: closing 1 -> 2 unmarks 1 and 0 (their only way
    // to the goal), closing 2 -> 1 instead changes no mark.
    const JointLattice path({JointLimits{0, 3}}, 4);
    for (const MarkingKind kind :
         {MarkingKind::Scratch, MarkingKind::Incremental, MarkingKind::Focused, MarkingKind::Adaptive}) {
        for (const bool forward : {true, false}) {
            Knowledge k(path, true);
            GoalSet goals;
            goals.addGroup({3});
            std::unique_ptr<Marker> marker = makeMarker(kind, k, goals, MarkPolicy::AllVertices);
            ASSERT_NE(dynamic_cast<ScratchMarker*>(marker.get()), nullptr) << toString(kind);
            marker->reset();
            ASSERT_TRUE(marker->lowestNeighbor(0).has_value());
            const VertexId from = forward ? 1 : 2, to = forward ? 2 : 1;
            k.setEdge(from, to, EdgeStatus::Closed);
            marker->onEdgeClosed(from, to);
            auto* scratch = static_cast<ScratchMarker*>(marker.get());
            EXPECT_EQ(scratch->mark(2), 1u);
            EXPECT_EQ(scratch->mark(1), forward ? kUnmarked : 2u) << toString(kind);
            EXPECT_EQ(scratch->mark(0), forward ? kUnmarked : 3u) << toString(kind);
            EXPECT_EQ(marker->lowestNeighbor(0).has_value(), !forward);
        }
    }
}

}  // namespace
}  // namespace sensorplan
