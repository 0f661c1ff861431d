// FocusedMarker's partial expansion under many seeds: closed edges near the agent (the vertices
// whose marks rise, are expanded underconsistent and fall back to the same mark later, while an
// earlier deferral of theirs is still queued), checked against ScratchMarker (a full BFS).
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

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

/// Walks @p steps from @p start comparing @p partial with @p scratch, closing edges at random
/// within two steps of the agent. @return whether every answer agreed.
bool walkAgrees(Knowledge& k, const GoalSet& goals, MarkPolicy policy, VertexId start, FocusedMarker& partial,
                ScratchMarker& scratch, std::mt19937_64& rng, int steps, int closePercent, std::string& why) {
    std::vector<VertexId> nbrs, far;
    VertexId at = start;
    for (int step = 0; step < steps; ++step) {
        const auto expected = scratch.lowestNeighbor(at);
        const auto got = partial.lowestNeighbor(at);
        if (show(got) != show(expected)) {
            why = "step " + std::to_string(step) + " at " + std::to_string(at) + ": " + show(got) + ", BFS " +
                  show(expected);
            return false;
        }
        k.liveNeighbors(at, nbrs);
        for (VertexId w : nbrs) {
            k.liveNeighbors(w, far);
            for (VertexId x : far)
                if (static_cast<int>(rng() % 100) < closePercent && k.edge(w, x) != EdgeStatus::Closed) {
                    k.setEdge(w, x, EdgeStatus::Closed);
                    partial.onEdgeClosed(w, x);
                    scratch.onEdgeClosed(w, x);
                }
        }
        k.liveNeighbors(at, nbrs);
        VertexId next = expected ? expected->vertex : kNoVertex;
        if ((next == kNoVertex || rng() % 3 == 0) && !nbrs.empty()) next = nbrs[rng() % nbrs.size()];
        if (next == kNoVertex || goals.isGoal(next)) return true;
        if (policy == MarkPolicy::UnvisitedOnly) {
            if (k.inTree(next)) return true;
            k.treeEnter(next, at);
            partial.onTreeEntered(next);
            scratch.onTreeEntered(next);
        }
        at = next;
    }
    return true;
}

/// One seed on @p graph, under both policies: a random goal and start drawn from @p rng, then
/// walkAgrees() with @p steps and @p closePercent. With @p force partial expansion is switched on
/// (else the graph's default). @p probeEvery > 0: afterwards every probeEvery-th vertex is asked too.
void checkSeed(const Graph& graph, std::uint64_t seed, bool force, int steps, int closePercent, VertexId probeEvery) {
    std::mt19937_64 rng(seed);
    for (MarkPolicy policy : {MarkPolicy::AllVertices, MarkPolicy::UnvisitedOnly}) {
        Knowledge k(graph);
        GoalSet goals;
        goals.addGoal(static_cast<VertexId>(rng() % graph.idBound()));
        const VertexId start = static_cast<VertexId>(rng() % graph.idBound());
        k.resetTree(start);
        FocusedMarker partial(k, goals, policy);
        if (force) partial.setPartialExpansion(true);
        partial.setCompactFloor(4);
        ScratchMarker scratch(k, goals, policy);
        std::string why;
        ASSERT_TRUE(walkAgrees(k, goals, policy, start, partial, scratch, rng, steps, closePercent, why))
            << "seed " << seed << " policy " << static_cast<int>(policy) << ": " << why;
        for (VertexId v = 0; probeEvery > 0 && v < graph.idBound(); v += probeEvery)
            ASSERT_EQ(show(partial.lowestNeighbor(v)), show(scratch.lowestNeighbor(v)))
                << "seed " << seed << " " << graph.describe(v);
    }
}

TEST(PartialExpansionStress, ScatteredGridManySeeds) {
    GridGraph grid(24, 24);
    const testing::ScatteredView view(grid);
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
        checkSeed(view, seed, true, 120, 25, 7);
        if (HasFatalFailure()) return;
    }
}

TEST(PartialExpansionStress, TenJointLatticeManySeeds) {
    std::vector<JointLimits> limits(10, JointLimits::unlimited());
    limits[3] = JointLimits::bounded(-1.0, 1.0);
    const JointLattice lattice(limits, std::vector<int>(10, 3));
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
        checkSeed(lattice, seed, false, 30, 10, 0);
        if (HasFatalFailure()) return;
    }
}

}  // namespace
}  // namespace sensorplan
