// Ch. 6's stopping rule (issue 12): the literal rule -- propagate marks only while the current vertex
// has no marked neighbour -- lets OSP read a stale mark and oscillate forever; the shipped
// IncrementalMarker reads a mark only once it is exact (detail/IncrementalMarker.h) and terminates.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/eval/Random.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {
namespace {

/// The 3x2 grid of issue 12: start (2,1), goal (0,1), and the two edges of row 1 between them cut,
/// so the only way round is through row 0 (4 moves). OSP, optimistic, also tries (1,1) from
/// (1,0) and the cut edge west of it: 6 moves and 2 failed attempts in all.
struct ThreeByTwo {
    GridGraph grid{3, 2};
    VertexId start = grid.id(2, 1);
    VertexId goal = grid.id(0, 1);
    ThreeByTwo() {
        grid.cutEdge(grid.id(0, 1), grid.id(1, 1));
        grid.cutEdge(grid.id(1, 1), grid.id(2, 1));
    }
    /// OSP's way: (2,0), (1,0), up to (1,1) (open), its west edge fails, back, (0,0), the goal.
    std::vector<VertexId> ospTrajectory() const {
        return {start, grid.id(2, 0), grid.id(1, 0), grid.id(1, 1), grid.id(1, 0), grid.id(0, 0), goal};
    }
};

/// Test-only: OSP with ch. 6's incremental repair exactly as printed -- clear_next, mark_next,
/// propagate_marks with the buffer condition lowest(clear_stack) <= lowest(mark_stack) + 2, the
/// invalid root of a failed move to the sole low neighbour -- and the printed integration loop
/// "while current vertex has no marked neighbours and not marking_complete: propagate_marks",
/// after a complete initial marking (ch. 5.4: "mark the graph using the marking algorithm").
/// With @p clearWholeSubgraphFirst the invalid subgraph is cleared completely before a mark is
/// read (the other fix the issue names).
class LiteralChapter6Osp {
  public:
    LiteralChapter6Osp(const GridGraph& grid, VertexId goal, bool clearWholeSubgraphFirst)
        : grid_(grid), knowledge_(grid), goal_(goal), clearFirst_(clearWholeSubgraphFirst), marks_(grid.idBound(), -1) {
        marks_[goal] = 0;
        markStack_[0].push_back(goal);
        while (!propagateMarks()) {
        }
    }

    /// Runs OSP from @p start for at most @p maxSteps attempts; the vertices occupied, start first.
    std::vector<VertexId> run(VertexId start, int maxSteps) {
        std::vector<VertexId> trajectory{start};
        VertexId current = start;
        bool complete = true;
        for (int step = 0; step < maxSteps && current != goal_; ++step) {
            while (!lowestMarked(current) && !complete) complete = propagateMarks();
            const std::optional<VertexId> next = lowestMarked(current);
            if (!next) break;  // "stop: goal unreachable"
            if (grid_.passable(current, *next)) {
                knowledge_.setEdge(current, *next, EdgeStatus::Open);
                current = *next;
                trajectory.push_back(current);
                continue;
            }
            knowledge_.setEdge(current, *next, EdgeStatus::Closed);
            // OSP's invalid root: the current vertex lost the edge to its sole low neighbour.
            if (marks_[current] > 0 && !hasLowNeighbor(current)) {
                clearStack_[marks_[current]].push_back(current);
                complete = false;
            }
            if (clearFirst_)
                while (!clearStack_.empty()) clearNext();
        }
        return trajectory;
    }

  private:
    std::vector<VertexId> live(VertexId v) const {
        std::vector<VertexId> out;
        knowledge_.liveNeighbors(v, out);
        return out;
    }
    bool hasLowNeighbor(VertexId v) const {
        for (VertexId w : live(v))
            if (marks_[w] >= 0 && marks_[w] == marks_[v] - 1) return true;
        return false;
    }
    /// The lowest marked live neighbour, the first in graph order on ties (stale marks included).
    std::optional<VertexId> lowestMarked(VertexId v) const {
        std::optional<VertexId> best;
        for (VertexId w : live(v))
            if (marks_[w] >= 0 && (!best || marks_[w] < marks_[*best])) best = w;
        return best;
    }
    void clearNext() {
        const auto lowest = clearStack_.begin();
        const int m = lowest->first;
        const std::vector<VertexId> frontier = lowest->second;
        clearStack_.erase(lowest);
        std::vector<VertexId> cleared;
        for (VertexId v : frontier)
            if (marks_[v] == m) {
                marks_[v] = -1;
                cleared.push_back(v);
            }
        for (VertexId v : cleared)
            for (VertexId w : live(v)) {
                if (marks_[w] < 0) continue;
                if (marks_[w] == m + 1 && w != goal_ && !hasLowNeighbor(w))
                    clearStack_[marks_[w]].push_back(w);  // more_to_clear
                else
                    markStack_[marks_[w]].push_back(w);  // marked_boundary
            }
    }
    void markNext() {
        const auto lowest = markStack_.begin();
        const int m = lowest->first;
        const std::vector<VertexId> frontier = lowest->second;
        markStack_.erase(lowest);
        for (VertexId v : frontier) {
            if (marks_[v] != m) continue;  // remove unmarked vertices from mark_frontier
            for (VertexId w : live(v))
                if (marks_[w] < 0) {
                    marks_[w] = m + 1;
                    markStack_[m + 1].push_back(w);
                }
        }
    }
    /// Ch. 6 propagate_marks. @return marking_complete.
    bool propagateMarks() {
        while (markStack_.empty() && !clearStack_.empty()) clearNext();
        if (markStack_.empty()) return true;
        while (!clearStack_.empty() && clearStack_.begin()->first <= markStack_.begin()->first + 2) clearNext();
        if (!markStack_.empty()) markNext();
        return false;
    }

    const GridGraph& grid_;
    Knowledge knowledge_;
    VertexId goal_;
    bool clearFirst_;
    std::vector<int> marks_;
    std::map<int, std::vector<VertexId>> clearStack_, markStack_;
};

GTEST_TEST(MarkerStoppingRule, ShippedMarkerReachesTheGoalRoundTheCutEdges) {
    // Setup: the 3x2 grid, OSP with the shipped incremental marker, every mark read checked
    // against a from-scratch BFS. Expect: the goal is reached -- the failed attempt west, then
    // (2,0), (1,0), the detour to (1,1) and its failed attempt west, back, (0,0), (0,1): 6 moves.
    const ThreeByTwo w;
    GridSensor sensor(w.grid);
    GoalSet goals;
    goals.addGoal(w.goal);
    SearchOptions options;
    options.checkMarks = true;
    const SearchResult r = runOsp(w.grid, sensor, Problem::findGoal(w.start, goals), options);
    EXPECT_TRUE(r.reached);
    EXPECT_FALSE(r.unreachable);
    EXPECT_EQ(r.moves, 6u);
    EXPECT_EQ(r.failedMoves, 2u);
    EXPECT_EQ(r.trajectory, w.ospTrajectory());
}

GTEST_TEST(MarkerStoppingRule, LiteralRuleOscillatesForeverOnTheSameGrid) {
    // Setup: the same grid and start, OSP with ch. 6 as printed (test-only LiteralChapter6Osp),
    // 1000 attempts allowed. After the failed move west, (2,1) is an invalid root still carrying
    // its stale mark 2; the robot has a marked neighbour, (2,0) with 3, so nothing is propagated.
    // At (2,0) the stale 2 of (2,1) ties with (1,0)'s 2 and comes first in graph order (x + 1,
    // y + 1, x - 1, y - 1). Expect: the goal is never reached and the robot shuttles between
    // (2,1) and (2,0).
    const ThreeByTwo w;
    LiteralChapter6Osp literal(w.grid, w.goal, false);
    const std::vector<VertexId> t = literal.run(w.start, 1000);
    EXPECT_NE(t.back(), w.goal);
    ASSERT_GT(t.size(), 900u) << "the literal rule stopped instead of oscillating";
    for (std::size_t i = 0; i < t.size(); ++i) ASSERT_EQ(t[i], i % 2 == 0 ? w.start : w.grid.id(2, 0)) << "move " << i;
}

GTEST_TEST(MarkerStoppingRule, ClearingTheWholeInvalidSubgraphFirstAlsoTerminates) {
    // Setup: the literal variant, but each failed move's invalid subgraph is cleared completely
    // before the next mark is read. Expect: no stale mark is read; the goal is reached along the
    // shipped marker's trajectory.
    const ThreeByTwo w;
    LiteralChapter6Osp fixed(w.grid, w.goal, true);
    const std::vector<VertexId> t = fixed.run(w.start, 1000);
    EXPECT_EQ(t, w.ospTrajectory());
}

GTEST_TEST(MarkerStoppingRule, LiteralRuleLivelocksOnTheChapter7GeneratorAndTheShippedMarkerNever) {
    // Setup: 200 find-goal problems of the ch. 7 generator (reproduce's worlds: f ~ U[0, 0.4] cut
    // edges, reachable goal; seed 1) on 10x10 and on 20x20; OSP with the literal rule (test-only
    // copy, at most 20 attempts per vertex) and with the shipped marker. Expect: the shipped
    // marker reaches every goal; the literal rule misses some, and every miss is a livelock (it
    // was still moving at the attempt limit, never "goal unreachable"). The counts go to the test
    // log (docs/RESULTS.md quotes them).
    for (const int side : {10, 20}) {
        int missed = 0;
        for (std::uint64_t i = 0; i < 200; ++i) {
            eval::Rng rng = eval::Rng::forTrial(1, "livelock", i);
            eval::GridWorldSpec spec;
            spec.width = spec.height = side;
            const eval::GridFindProblem p = eval::randomFindProblem(spec, rng);
            GoalSet goals;
            goals.addGoal(p.goal);
            GridSensor sensor(p.world.grid);
            ASSERT_TRUE(runOsp(p.world.grid, sensor, Problem::findGoal(p.start, goals)).reached) << side << " #" << i;
            const int limit = 20 * side * side;
            const std::vector<VertexId> t = LiteralChapter6Osp(p.world.grid, p.goal, false).run(p.start, limit);
            if (t.back() == p.goal) continue;
            ++missed;
            EXPECT_GT(t.size(), static_cast<std::size_t>(limit / 2))
                << side << " #" << i << ": stopped, not livelocked";
        }
        EXPECT_GT(missed, 0) << side;
        RecordProperty("literal_rule_livelocks_" + std::to_string(side) + "x" + std::to_string(side), missed);
        std::cout << "[          ] literal rule livelocks on " << side << "x" << side << ": " << missed << " of 200\n";
    }
}

}  // namespace
}  // namespace sensorplan
