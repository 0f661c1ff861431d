// Fig. 7-1's from-scratch baseline re-marks when the algorithm's marks can change, not after every
// change of knowledge (issue 12): P-DFS needs no re-marking after a failed move (ch. 5.5 (b)).
#include <gtest/gtest.h>

#include <random>

#include "common/GridFixtures.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {
namespace {

GTEST_TEST(ScratchBaseline, PdfsMarksAreNotRedoneAfterAFailedMove) {
    // Setup: a 5x5 grid, goal (4,4), P-DFS's marking (unvisited vertices only) with the robot's
    // tree at (0,0); the lowest neighbour is read, then the edge to it is found closed. Expect: the
    // need-based baseline answers the next read without a new sweep (same mark count) and with
    // the neighbour a from-scratch BFS gives; the old baseline sweeps again; OSP's marking
    // (every vertex), whose marks do depend on the edge, sweeps again too.
    GridGraph grid(5, 5);
    GoalSet goals;
    goals.addGoal(grid.id(4, 4));
    const VertexId start = grid.id(0, 0);
    for (const bool everyChange : {false, true})
        for (const MarkPolicy policy : {MarkPolicy::UnvisitedOnly, MarkPolicy::AllVertices}) {
            Knowledge k(grid);
            k.visit(start);
            k.resetTree(start);
            ScratchMarker m(k, goals, policy, everyChange);
            const auto first = m.lowestNeighbor(start);
            ASSERT_TRUE(first);
            const std::uint64_t marksBefore = m.marksMade();
            k.setEdge(start, first->vertex, EdgeStatus::Closed);
            m.onEdgeClosed(start, first->vertex);
            const auto second = m.lowestNeighbor(start);
            const VertexMap<Mark> ref = referenceMarks(k, goals, policy);
            std::vector<VertexId> buffer;
            const auto want = m.lowestMarked(start, ref, buffer);
            ASSERT_TRUE(second && want);
            EXPECT_EQ(second->vertex, want->vertex);
            EXPECT_EQ(second->mark, want->mark);
            const bool swept = m.marksMade() > marksBefore;
            EXPECT_EQ(swept, everyChange || policy == MarkPolicy::AllVertices)
                << "everyChange " << everyChange << ", policy " << static_cast<int>(policy);
        }
}

GTEST_TEST(ScratchBaseline, PdfsBaselineMarksNoMoreThanTheOldOneAndMovesTheSame) {
    // Setup: P-DFS on 40 random 12x12 grids with cut edges and blocked cells, from-scratch marking
    // with and without re-marking after failed moves. Expect: the same trajectory; the need-based
    // baseline never marks more, and strictly less on the runs that had a failed move followed by
    // a read (all but trivial ones), so the sweeps it drops are real.
    std::mt19937_64 rng(12);
    int fewer = 0, withFailures = 0;
    for (int i = 0; i < 40; ++i) {
        const GridGraph grid = testing::randomGrid({12, 12, 0.1, 0.2}, rng);
        if (!testing::hasFreeCell(grid)) continue;
        const VertexId s = testing::randomFreeCell(grid, rng), t = testing::randomFreeCell(grid, rng);
        GoalSet goals;
        goals.addGoal(t);
        SearchOptions need, every;
        need.marking = every.marking = MarkingKind::Scratch;
        every.scratchRemarkOnEveryChange = true;
        GridSensor sensor(grid);
        const SearchResult a = runPdfs(grid, sensor, Problem::findGoal(s, goals), need);
        const SearchResult b = runPdfs(grid, sensor, Problem::findGoal(s, goals), every);
        EXPECT_EQ(a.trajectory, b.trajectory) << "grid " << i;
        EXPECT_LE(a.marks, b.marks) << "grid " << i;
        fewer += a.marks < b.marks ? 1 : 0;
        withFailures += a.failedMoves > 0 ? 1 : 0;
    }
    EXPECT_GT(withFailures, 10);
    EXPECT_GE(fewer, withFailures / 2);
}

}  // namespace
}  // namespace sensorplan
