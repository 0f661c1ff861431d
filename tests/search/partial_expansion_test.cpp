// FocusedMarker's partial expansion (detail/FocusedMarker.h, "Partial expansion"): on lattices of
// more than 8 joints an expanded vertex offers its mark only to the neighbours whose key is at
// the queue's top, and one deferred item of its own stands for the others. The answers must stay
// ScratchMarker's (a full BFS) while the agent walks (deferred items re-keyed as the target
// moves), while edges close on deferred neighbours, while walked vertices enter the P-DFS tree
// (a deferring vertex's mark changes), and where the neighbours asked about are deferred ones.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "common/RandomClosedEdges.h"
#include "common/ScatteredView.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/detail/FocusedMarker.h"

namespace sensorplan {
namespace {

std::string show(const std::optional<MarkedNeighbor>& n) {
    return n ? "vertex " + std::to_string(n->vertex) + " mark " + std::to_string(n->mark) : std::string("none");
}

/// Closes @p k's edge u-w (if open) and tells every marker of @p markers.
void closeEdge(Knowledge& k, VertexId u, VertexId w, const std::vector<Marker*>& markers) {
    if (k.edge(u, w) == EdgeStatus::Closed) return;
    k.setEdge(u, w, EdgeStatus::Closed);
    for (Marker* m : markers) m->onEdgeClosed(u, w);
}

/// The agent's walk on @p k's graph from @p start: at each step the three markers are asked for
/// the lowest neighbour (the answers compared), then edges two steps away close at random (the
/// deferred neighbours of the vertices expanded near the agent), and the agent moves to the
/// answer (entering the tree under UnvisitedOnly) or, now and then, to a live neighbour at random.
/// @return the steps walked
int walk(Knowledge& k, const GoalSet& goals, MarkPolicy policy, VertexId start, FocusedMarker& partial,
         FocusedMarker& full, ScratchMarker& scratch, std::mt19937_64& rng, int steps) {
    const std::vector<Marker*> all{&partial, &full, &scratch};
    std::vector<VertexId> nbrs, far;
    VertexId at = start;
    int walked = 0;
    for (; walked < steps; ++walked) {
        const auto expected = scratch.lowestNeighbor(at);
        const auto a = partial.lowestNeighbor(at);
        const auto b = full.lowestNeighbor(at);
        EXPECT_EQ(show(a), show(expected)) << "partial, step " << walked;
        EXPECT_EQ(show(b), show(expected)) << "full, step " << walked;
        if (show(a) != show(expected)) return walked;
        k.liveNeighbors(at, nbrs);
        for (VertexId w : nbrs) {
            k.liveNeighbors(w, far);
            for (VertexId x : far)
                if (rng() % 100 < 4) closeEdge(k, w, x, all);
        }
        k.liveNeighbors(at, nbrs);
        VertexId next = expected ? expected->vertex : kNoVertex;
        if ((next == kNoVertex || rng() % 4 == 0) && !nbrs.empty()) next = nbrs[rng() % nbrs.size()];
        if (next == kNoVertex || goals.isGoal(next)) break;
        if (policy == MarkPolicy::UnvisitedOnly) {
            if (k.inTree(next)) break;
            k.treeEnter(next, at);
            for (Marker* m : all) m->onTreeEntered(next);
        }
        at = next;
    }
    return walked;
}

TEST(PartialExpansion, NineJointLatticeStaysExactAndStoresFewerVertices) {
    // 9 joints (18 neighbours, past Knowledge's record: partial expansion on by default) of 4
    // steps: 262 K ids, scattered. The same walk with partial expansion off must give the same
    // answers and touch more vertices (the deferred ones are never stored).
    std::vector<JointLimits> limits(9, JointLimits::unlimited());
    limits[2] = JointLimits::bounded(-1.0, 1.0);
    const JointLattice lattice(limits, std::vector<int>(9, 4));
    ASSERT_TRUE(lattice.scatteredIds());
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<VertexId> pick(0, lattice.idBound() - 1);
    for (MarkPolicy policy : {MarkPolicy::AllVertices, MarkPolicy::UnvisitedOnly}) {
        Knowledge k(lattice);
        GoalSet goals;
        goals.addGoal(pick(rng));
        goals.addGroup({pick(rng), pick(rng)});
        const VertexId start = pick(rng);
        k.resetTree(start);
        FocusedMarker partial(k, goals, policy), full(k, goals, policy);
        full.setPartialExpansion(false);
        ScratchMarker scratch(k, goals, policy);
        const int walked = walk(k, goals, policy, start, partial, full, scratch, rng, 25);
        EXPECT_GT(walked, 3);
        EXPECT_LT(partial.touchedSinceReset(), full.touchedSinceReset());
        EXPECT_GT(partial.expansions(), 0u);
    }
}

TEST(PartialExpansion, ScatteredGridWithClosedEdgesAndCompaction) {
    // A grid behind scattered ids (the stacked queue, off grids' own code path) with partial
    // expansion switched on: closed edges at random, then the agent's walk; with a low compaction
    // floor the deferred items are kept through compactions and rebuilds.
    GridGraph grid(70, 70);
    const testing::ScatteredView view(grid);
    std::mt19937_64 rng(8);
    for (MarkPolicy policy : {MarkPolicy::AllVertices, MarkPolicy::UnvisitedOnly}) {
        Knowledge k(view);
        testing::closeEdgesAtRandom(k, grid, 15, rng);
        GoalSet goals;
        goals.addGoal(grid.id(65, 60));
        goals.addGroup({grid.id(3, 66), grid.id(40, 2)});
        const VertexId start = grid.id(10, 10);
        k.resetTree(start);
        FocusedMarker partial(k, goals, policy), full(k, goals, policy);
        partial.setPartialExpansion(true);
        partial.setCompactFloor(16);
        ScratchMarker scratch(k, goals, policy);
        const int walked = walk(k, goals, policy, start, partial, full, scratch, rng, 60);
        EXPECT_GT(walked, 3);
        EXPECT_LT(partial.touchedSinceReset(), full.touchedSinceReset());
        EXPECT_LE(partial.queueItems(), 3 * partial.queued() + 16 + 1);
        // Every vertex asked about afterwards (most of them far from the walk: candidates that are
        // deferred neighbours, or neighbours of deferring vertices).
        for (VertexId v = 0; v < grid.idBound(); v += 37)
            ASSERT_EQ(show(partial.lowestNeighbor(v)), show(scratch.lowestNeighbor(v))) << grid.describe(v);
    }
}

}  // namespace
}  // namespace sensorplan
