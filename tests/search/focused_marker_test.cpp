// FocusedMarker (LPA* / D* Lite marking) event by event: after every edge closing, tree entry, goal
// retirement and reset its answers must equal ScratchMarker's (a full BFS) read for read, wherever
// the agent asks from; it must stay focused (mark far fewer vertices than a wavefront) and survive
// an interrupt.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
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

/// Asks both markers for the lowest neighbour of each vertex of @p order, in that order.
void expectSameAnswers(Marker& focused, Marker& scratch, const std::vector<VertexId>& order, const std::string& when) {
    for (VertexId v : order) {
        const auto a = focused.lowestNeighbor(v);
        const auto b = scratch.lowestNeighbor(v);
        ASSERT_EQ(show(a), show(b)) << "lowest neighbour of " << v << " " << when;
    }
}

std::vector<VertexId> allVertices(const Graph& g) {
    std::vector<VertexId> all;
    g.vertices(all);
    return all;
}

std::vector<VertexId> shuffled(std::vector<VertexId> v, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::shuffle(v.begin(), v.end(), rng);
    return v;
}

TEST(FocusedMarker, ParsesAndNamesItsKind) {
    EXPECT_EQ(parseMarkingKind("focused").value, MarkingKind::Focused);
    EXPECT_STREQ(toString(MarkingKind::Focused), "focused");
    const Parsed<MarkingKind> typo = parseMarkingKind("focussed");
    EXPECT_FALSE(typo.value.has_value());
    EXPECT_NE(typo.reason.find("'focussed'"), std::string::npos) << typo.reason;
    EXPECT_NE(typo.reason.find("focused"), std::string::npos) << typo.reason;
    GridGraph grid(3, 3);
    Knowledge k(grid);
    GoalSet goals;
    goals.addGoal(0);
    EXPECT_NE(dynamic_cast<FocusedMarker*>(makeMarker(MarkingKind::Focused, k, goals, MarkPolicy::AllVertices).get()),
              nullptr);
}

TEST(FocusedMarker, AnswersEqualAFullBfsFromEveryVertexInAnyOrder) {
    std::mt19937_64 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
        GridGraph grid(9 + trial % 5, 7 + trial % 3);
        std::bernoulli_distribution cut(0.15);
        for (VertexId v = 0; v < grid.idBound(); ++v) {
            const int x = grid.x(v), y = grid.y(v);
            if (x + 1 < grid.width() && cut(rng)) grid.cutEdge(v, v + 1);
            if (y + 1 < grid.height() && cut(rng)) grid.cutEdge(v, v + static_cast<VertexId>(grid.width()));
        }
        Knowledge k(grid);
        // The cut edges known closed from the outset; several goals, one group of two.
        std::vector<VertexId> nbrs;
        for (VertexId v = 0; v < grid.idBound(); ++v) {
            grid.neighbors(v, nbrs);
            for (VertexId w : nbrs)
                if (!grid.passable(v, w)) k.setEdge(v, w, EdgeStatus::Closed);
        }
        std::uniform_int_distribution<VertexId> pick(0, grid.idBound() - 1);
        GoalSet goals;
        goals.addGoal(pick(rng));
        const VertexId a = pick(rng), b = pick(rng);
        if (!goals.isGoal(a) && !goals.isGoal(b) && a != b) goals.addGroup({a, b});
        FocusedMarker focused(k, goals, MarkPolicy::AllVertices);
        ScratchMarker scratch(k, goals, MarkPolicy::AllVertices);
        ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, shuffled(allVertices(grid), trial), "at first"));
        ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, allVertices(grid), "in id order"));
    }
}

TEST(FocusedMarker, EdgesClosedOnThePathAreRepaired) {
    // OSP-like: the agent keeps finding the edge to its lowest neighbour closed; after each closing
    // the answers here and everywhere equal the BFS's, until the goal is cut off.
    GridGraph grid(12, 12);
    Knowledge k(grid);
    GoalSet goals;
    goals.addGoal(grid.id(8, 9));
    FocusedMarker focused(k, goals, MarkPolicy::AllVertices);
    ScratchMarker scratch(k, goals, MarkPolicy::AllVertices);
    const auto everyone = shuffled(allVertices(grid), 1);
    std::mt19937_64 rng(9);
    std::uniform_int_distribution<VertexId> pick(0, grid.idBound() - 1);
    int closings = 0, stuck = 0;
    for (VertexId at = grid.id(1, 2); closings < 80 && stuck < 1000;) {
        const auto next = focused.lowestNeighbor(at);
        ASSERT_EQ(show(next), show(scratch.lowestNeighbor(at))) << "at " << grid.describe(at);
        if (!next) {  // cut off: ask from elsewhere
            at = pick(rng);
            ++stuck;
            continue;
        }
        if (rng() % 3 == 0 && !goals.isGoal(next->vertex)) {
            at = next->vertex;  // the move succeeds now and then: the agent walks on
            continue;
        }
        k.setEdge(at, next->vertex, EdgeStatus::Closed);
        focused.onEdgeClosed(at, next->vertex);
        scratch.onEdgeClosed(at, next->vertex);
        ++closings;
        if (closings % 7 == 0) {
            ASSERT_NO_FATAL_FAILURE(
                expectSameAnswers(focused, scratch, everyone, "after " + std::to_string(closings) + " closings"));
        }
    }
    EXPECT_EQ(closings, 80);
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, everyone, "at the end"));
}

TEST(FocusedMarker, TreeVerticesLoseTheirMarks) {
    // P-DFS-like: a walk into lowest neighbours, each vertex entering the tree (unmarkable, as if
    // all its edges closed); answers compared everywhere after each entry.
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
        GridGraph grid(9, 8);
        Knowledge k(grid);
        GoalSet goals;
        goals.addGoal(grid.id(7, 6));
        goals.addGoal(grid.id(2, 7));
        const VertexId start = grid.id(static_cast<int>(seed), 0);
        k.resetTree(start);
        FocusedMarker focused(k, goals, MarkPolicy::UnvisitedOnly);
        ScratchMarker scratch(k, goals, MarkPolicy::UnvisitedOnly);
        focused.reset();
        scratch.reset();
        std::mt19937_64 rng(seed);
        const auto everyone = shuffled(allVertices(grid), seed);
        VertexId at = start;
        int entries = 0;
        for (;;) {
            // Wander off the lowest neighbour now and then, so the tree walls off pockets.
            std::vector<VertexId> nbrs;
            k.liveNeighbors(at, nbrs);
            const auto best = focused.lowestNeighbor(at);
            ASSERT_EQ(show(best), show(scratch.lowestNeighbor(at)));
            VertexId next = best ? best->vertex : kNoVertex;
            if (rng() % 2 == 0)
                for (VertexId w : nbrs)
                    if (!k.inTree(w) && !goals.isGoal(w)) next = w;
            if (next == kNoVertex || goals.isGoal(next)) break;
            k.treeEnter(next, at);
            focused.onTreeEntered(next);
            scratch.onTreeEntered(next);
            at = next;
            ++entries;
            ASSERT_NO_FATAL_FAILURE(
                expectSameAnswers(focused, scratch, everyone, "after " + std::to_string(entries) + " tree entries"));
        }
        EXPECT_GT(entries, 3);
    }
}

TEST(FocusedMarker, RetiredGoalsLoseMarkZeroGroupByGroup) {
    GridGraph grid(10, 10);
    Knowledge k(grid);
    GoalSet goals;
    goals.addGroup({grid.id(9, 9), grid.id(0, 9)});
    goals.addGroup({grid.id(5, 5)});
    goals.addGroup({grid.id(9, 0), grid.id(8, 0), grid.id(7, 0)});
    k.setEdge(grid.id(5, 5), grid.id(5, 4), EdgeStatus::Closed);
    FocusedMarker focused(k, goals, MarkPolicy::AllVertices);
    ScratchMarker scratch(k, goals, MarkPolicy::AllVertices);
    const auto everyone = shuffled(allVertices(grid), 3);
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, everyone, "with three groups"));
    for (VertexId reached : {grid.id(5, 5), grid.id(8, 0), grid.id(0, 9)}) {
        const auto retired = goals.retire(reached);
        ASSERT_FALSE(retired.empty());
        focused.onGoalsRetired(retired);
        scratch.onGoalsRetired(retired);
        ASSERT_NO_FATAL_FAILURE(
            expectSameAnswers(focused, scratch, everyone, "after retiring " + grid.describe(reached)));
    }
    EXPECT_FALSE(goals.anyActive());
    for (VertexId v : everyone) EXPECT_FALSE(focused.lowestNeighbor(v)) << v;
}

TEST(FocusedMarker, ResetForgetsTheTreeAndStartsOver) {
    GridGraph grid(8, 8);
    Knowledge k(grid);
    GoalSet goals;
    goals.addGoal(grid.id(7, 7));
    k.resetTree(grid.id(0, 0));
    FocusedMarker focused(k, goals, MarkPolicy::UnvisitedOnly);
    ScratchMarker scratch(k, goals, MarkPolicy::UnvisitedOnly);
    // A wall of tree vertices across the grid (the tree runs along row 0, then down column 4): no
    // mark can pass it.
    std::vector<VertexId> path;
    for (int x = 1; x <= 4; ++x) path.push_back(grid.id(x, 0));
    for (int y = 1; y < 8; ++y) path.push_back(grid.id(4, y));
    VertexId from = grid.id(0, 0);
    for (VertexId v : path) {
        k.treeEnter(v, from);
        focused.onTreeEntered(v);
        scratch.onTreeEntered(v);
        from = v;
    }
    const auto everyone = shuffled(allVertices(grid), 4);
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, everyone, "behind the tree wall"));
    EXPECT_FALSE(focused.lowestNeighbor(grid.id(1, 1)));
    const std::uint64_t before = focused.marksMade();
    k.resetTree(grid.id(1, 1));
    focused.reset();
    scratch.reset();
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, everyone, "after the reset"));
    ASSERT_TRUE(focused.lowestNeighbor(grid.id(0, 0)));
    EXPECT_EQ(focused.lowestNeighbor(grid.id(0, 0))->mark, 13);
    EXPECT_GT(focused.marksMade(), before);
}

TEST(FocusedMarker, ResetsAfterMarkingMostOfTheGridAndAfterMarkingLittle) {
    // reset() clears a dense table by its list of touched vertices, or whole once that list would
    // exceed an eighth of the ids: both ways, and one after the other, it must start over clean.
    GridGraph grid(16, 16);
    Knowledge k(grid);
    GoalSet goals;
    goals.addGoal(grid.id(15, 15));
    FocusedMarker focused(k, goals, MarkPolicy::AllVertices);
    ScratchMarker scratch(k, goals, MarkPolicy::AllVertices);
    const auto everyone = shuffled(allVertices(grid), 5);
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, everyone, "marking the whole grid"));
    for (int y = 0; y < 15; ++y) {  // a wall with one gap at the bottom, cut edge by edge
        k.setEdge(grid.id(7, y), grid.id(8, y), EdgeStatus::Closed);
        focused.onEdgeClosed(grid.id(7, y), grid.id(8, y));
        scratch.onEdgeClosed(grid.id(7, y), grid.id(8, y));
    }
    focused.reset();  // after the whole grid: cleared whole
    scratch.reset();
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, {grid.id(14, 15)}, "near the goal"));
    focused.reset();  // after a few vertices: cleared by the list
    scratch.reset();
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, everyone, "behind the wall"));
    ASSERT_TRUE(focused.lowestNeighbor(grid.id(0, 0)));
    EXPECT_EQ(focused.lowestNeighbor(grid.id(0, 0))->mark, 29);  // the gap lies on a shortest path: 30 from (0, 0)
}

TEST(FocusedMarker, AWalledInGoalIsProvedUnreachable) {
    GridGraph grid(30, 30);
    Knowledge k(grid);
    GoalSet goals;
    const VertexId goal = grid.id(20, 20);
    goals.addGoal(goal);
    // A closed ring of edges around the 3x3 block centred on the goal.
    for (int i = 19; i <= 21; ++i) {
        k.setEdge(grid.id(i, 18), grid.id(i, 19), EdgeStatus::Closed);
        k.setEdge(grid.id(i, 21), grid.id(i, 22), EdgeStatus::Closed);
        k.setEdge(grid.id(18, i), grid.id(19, i), EdgeStatus::Closed);
        k.setEdge(grid.id(21, i), grid.id(22, i), EdgeStatus::Closed);
    }
    FocusedMarker focused(k, goals, MarkPolicy::AllVertices);
    ScratchMarker scratch(k, goals, MarkPolicy::AllVertices);
    EXPECT_FALSE(focused.lowestNeighbor(grid.id(0, 0)));
    EXPECT_FALSE(focused.lowestNeighbor(grid.id(22, 20)));
    ASSERT_TRUE(focused.lowestNeighbor(grid.id(19, 19)));
    EXPECT_EQ(focused.lowestNeighbor(grid.id(19, 19))->mark, 1);
    ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, shuffled(allVertices(grid), 5), "walled in"));
}

TEST(FocusedMarker, MarksOnlyTowardTheAgent) {
    // A free 200x200 grid, goal and agent at opposite corners: a wavefront marks all 40000
    // vertices before the first move; the focused search runs along one shortest path and the
    // answers stay those of the BFS along the whole walk to the goal.
    GridGraph grid(200, 200);
    Knowledge k(grid);
    GoalSet goals;
    goals.addGoal(grid.id(199, 199));
    FocusedMarker focused(k, goals, MarkPolicy::AllVertices);
    ScratchMarker scratch(k, goals, MarkPolicy::AllVertices);
    VertexId at = grid.id(0, 0);
    int moves = 0;
    while (!goals.isGoal(at)) {
        const auto next = focused.lowestNeighbor(at);
        ASSERT_TRUE(next);
        if (moves % 50 == 0) {
            ASSERT_EQ(show(next), show(scratch.lowestNeighbor(at)));
        }
        at = next->vertex;
        ++moves;
    }
    EXPECT_EQ(moves, 398);
    EXPECT_LT(focused.marksMade(), 2000u) << "of " << grid.idBound() << " vertices";
}

TEST(FocusedMarker, TheStackedQueueDropsItemsNoLongerCurrentAndStaysExact) {
    // On scattered ids the marker queues plain items, and a lowered key leaves the old item
    // behind. On a 400x400 grid with a fifth of its edges known closed, the search from one
    // corner toward the other lowers keys about once per vertex it marks, and stops long before
    // reaching most of the items it left: those must be skipped (the answers stay the BFS's) and
    // compacted away (the queue stays near its live size). With the floor at 256 items: without
    // compaction the queue holds 1.4 times the bound checked here.
    GridGraph grid(400, 400);
    const testing::ScatteredView view(grid);
    Knowledge k(view);
    std::mt19937_64 rng(5);
    testing::closeEdgesAtRandom(k, grid, 20, rng);
    GoalSet goals;
    goals.addGoal(grid.id(399, 399));
    for (MarkPolicy policy : {MarkPolicy::AllVertices, MarkPolicy::UnvisitedOnly}) {
        FocusedMarker focused(k, goals, policy);
        focused.setCompactFloor(256);
        ScratchMarker scratch(k, goals, policy);
        for (VertexId v : {grid.id(0, 0), grid.id(0, 399), grid.id(100, 300), grid.id(398, 2), grid.id(0, 1)}) {
            ASSERT_EQ(show(focused.lowestNeighbor(v)), show(scratch.lowestNeighbor(v))) << grid.describe(v);
            EXPECT_LE(focused.queueItems(), 3 * focused.queued() + 256 + 1) << grid.describe(v);
        }
        EXPECT_GT(focused.marksMade(), 30000u);  // the search went far
    }
}

TEST(FocusedMarker, TheStackedQueueCompactsOnlyWhenItemsAreLeftBehind) {
    // Coverage queues a goal everywhere: a reset pushes one item per goal, each for a vertex not
    // queued before, so no item is left behind and nothing may be compacted. (The count of items
    // left behind once underflowed there -- the new vertex counted as queued before its item was
    // pushed -- and every such push compacted the whole queue: quadratic in the goals, 60 s of
    // P-DFS coverage on horn-5.) pops() counts every item a compaction reads.
    GridGraph grid(120, 120);
    const testing::ScatteredView view(grid);
    Knowledge k(view);
    for (MarkPolicy policy : {MarkPolicy::AllVertices, MarkPolicy::UnvisitedOnly}) {
        GoalSet goals;  // a group per even column
        for (std::uint64_t x = 0; x < 120; x += 2) {
            std::vector<VertexId> column;
            for (std::uint64_t y = 0; y < 120; ++y) column.push_back(grid.id(x, y));
            goals.addGroup(column);
        }
        FocusedMarker focused(k, goals, policy);
        focused.setCompactFloor(16);
        focused.reset();
        EXPECT_EQ(focused.queueItems(), 7200u);
        EXPECT_EQ(focused.pops(), 0u) << "a queue of current items only was compacted";
        // The answers stay the BFS's as a group retires (its vertices re-queued: items left behind).
        ScratchMarker scratch(k, goals, policy);
        const std::vector<VertexId> retired = goals.retire(grid.id(60, 0));
        ASSERT_EQ(retired.size(), 120u);
        focused.onGoalsRetired(retired);
        scratch.onGoalsRetired(retired);
        for (VertexId v : {grid.id(61, 5), grid.id(60, 60), grid.id(59, 119)})
            ASSERT_EQ(show(focused.lowestNeighbor(v)), show(scratch.lowestNeighbor(v))) << grid.describe(v);
        EXPECT_LE(focused.queueItems(), 3 * focused.queued() + 16 + 1);
    }
}

TEST(FocusedMarker, AnInterruptLeavesAUsableMarker) {
    GridGraph grid(300, 300);
    Knowledge k(grid);
    GoalSet goals;
    goals.addGoal(grid.id(299, 150));
    for (int y = 1; y < 300; ++y) k.setEdge(grid.id(150, y), grid.id(151, y), EdgeStatus::Closed);  // a wall
    FocusedMarker focused(k, goals, MarkPolicy::AllVertices);
    ScratchMarker scratch(k, goals, MarkPolicy::AllVertices);
    int polls = 0;
    focused.setInterrupt([&polls] { return ++polls >= 3; });
    EXPECT_THROW(focused.lowestNeighbor(grid.id(0, 150)), SearchInterrupted);
    EXPECT_EQ(polls, 3);
    focused.setInterrupt(nullptr);
    const VertexId from = grid.id(0, 150);
    EXPECT_EQ(show(focused.lowestNeighbor(from)), show(scratch.lowestNeighbor(from)));
    k.setEdge(grid.id(150, 0), grid.id(151, 0), EdgeStatus::Closed);  // the wall's only gap
    focused.onEdgeClosed(grid.id(150, 0), grid.id(151, 0));
    scratch.onEdgeClosed(grid.id(150, 0), grid.id(151, 0));
    EXPECT_FALSE(focused.lowestNeighbor(from));
    EXPECT_EQ(show(focused.lowestNeighbor(grid.id(200, 10))), show(scratch.lowestNeighbor(grid.id(200, 10))));
}

TEST(FocusedMarker, JointLatticesWithWrapAndClosedEdges) {
    // Continuous joints wrap (the heuristic goes the short way round), one of them with 2 steps
    // (one neighbour both ways); closed edges at random; goals in two groups.
    const JointLattice lattice(
        {JointLimits::unlimited(), JointLimits::bounded(-1.0, 1.0), JointLimits::unlimited(), JointLimits::unlimited()},
        {7, 5, 6, 2});
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 6; ++trial) {
        Knowledge k(lattice);
        testing::closeEdgesAtRandom(k, lattice, 20u + 5u * static_cast<unsigned>(trial), rng);
        std::uniform_int_distribution<VertexId> pick(0, lattice.idBound() - 1);
        GoalSet goals;
        const VertexId a = pick(rng), b = pick(rng), c = pick(rng);
        goals.addGoal(a);
        if (b != a && c != a && c != b) goals.addGroup({b, c});
        const MarkPolicy policy = trial % 2 ? MarkPolicy::UnvisitedOnly : MarkPolicy::AllVertices;
        k.resetTree(pick(rng));
        FocusedMarker focused(k, goals, policy);
        ScratchMarker scratch(k, goals, policy);
        ASSERT_NO_FATAL_FAILURE(expectSameAnswers(focused, scratch, shuffled(allVertices(lattice), trial), "lattice"));
        const auto retired = goals.retire(a);
        focused.onGoalsRetired(retired);
        scratch.onGoalsRetired(retired);
        ASSERT_NO_FATAL_FAILURE(
            expectSameAnswers(focused, scratch, shuffled(allVertices(lattice), trial + 1), "retired"));
    }
}

/// A random walk of @p steps over @p lattice's live edges from @p from (the agent's way of asking:
/// one step at a time, so the marker's keys see plain moves), then @p jumps vertices at random.
std::vector<VertexId> walkThenJump(const Knowledge& k, VertexId from, int steps, int jumps, std::mt19937_64& rng) {
    std::vector<VertexId> order{from}, nbrs;
    for (int i = 0; i < steps; ++i) {
        k.liveNeighbors(order.back(), nbrs);
        order.push_back(nbrs.empty() ? order.back() : nbrs[rng() % nbrs.size()]);
    }
    std::uniform_int_distribution<VertexId> pick(0, k.graph().idBound() - 1);
    for (int i = 0; i < jumps; ++i) order.push_back(pick(rng));
    return order;
}

TEST(FocusedMarker, ScatteredLatticesPackedOrNotAgreeWithAFullBfs) {
    // Lattices of more than 2^16 ids (scattered ids: the stacked queue). The first one's digits
    // fit a word (its queue items hold packed digits); the second's radices sum past the packed
    // table's limit, so its stale items are re-keyed through the key epochs instead.
    const std::vector<std::vector<int>> steps{{9, 8, 31, 33}, {3, 2, 11000}};
    std::mt19937_64 rng(5);
    for (std::size_t which = 0; which < steps.size(); ++which) {
        std::vector<JointLimits> limits(steps[which].size(), JointLimits::unlimited());
        limits[1] = JointLimits::bounded(-1.0, 1.0);
        const JointLattice lattice(limits, steps[which]);
        ASSERT_TRUE(lattice.scatteredIds());
        for (int trial = 0; trial < 2; ++trial) {
            Knowledge k(lattice);
            testing::closeEdgesAtRandom(k, lattice, 15u, rng);
            std::uniform_int_distribution<VertexId> pick(0, lattice.idBound() - 1);
            GoalSet goals;
            goals.addGoal(pick(rng));
            goals.addGroup({pick(rng), pick(rng)});
            const MarkPolicy policy = trial % 2 ? MarkPolicy::UnvisitedOnly : MarkPolicy::AllVertices;
            k.resetTree(pick(rng));
            FocusedMarker focused(k, goals, policy);
            ScratchMarker scratch(k, goals, policy);
            const std::string when = "lattice " + std::to_string(which) + " trial " + std::to_string(trial);
            ASSERT_NO_FATAL_FAILURE(
                expectSameAnswers(focused, scratch, walkThenJump(k, pick(rng), 120, 20, rng), when));
            EXPECT_GT(focused.expansions(), 0u);
        }
    }
}

}  // namespace
}  // namespace sensorplan
