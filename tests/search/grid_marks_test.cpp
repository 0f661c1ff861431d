// marksByFrame: the marks the viewer shows on hover, frame by frame, replayed from a grid run's
// attempts. Checked against what the agents themselves do: OSP always steps to a neighbour marked
// one less than its cell; P-DFS always steps forward to the lowest marked unvisited neighbour over
// the edges not known closed.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

#include "common/ParallelCases.h"
#include "sensorplan/io/MovingAiMap.h"
#include "sensorplan/runs/GridRun.h"

namespace {

using namespace sensorplan;

/// A random w x h map, about a quarter blocked, with start and goal on free cells.
struct RandomMap {
    MovingAiMap map;
    GridCell start, goal;
};

RandomMap randomMap(unsigned seed, int w, int h) {
    std::mt19937 rng(seed);
    GridGraph grid(w, h);
    std::bernoulli_distribution blocked(0.25);
    for (VertexId v = 0; v < grid.idBound(); ++v)
        if (blocked(rng)) grid.setBlocked(v);
    std::uniform_int_distribution<int> x(0, w - 1), y(0, h - 1);
    GridCell s{x(rng), y(rng)}, g{x(rng), y(rng)};
    while (g == s) g = GridCell{x(rng), y(rng)};
    grid.setBlocked(grid.id(s.x, s.y), false);
    grid.setBlocked(grid.id(g.x, g.y), false);
    return {MovingAiMap::fromGrid(grid), s, g};
}

/// The marks of every cell at each frame, from the frames' changes.
std::vector<std::vector<Mark>> expand(const GridMarkFrames& f, std::size_t cells) {
    std::vector<std::vector<Mark>> out;
    std::vector<Mark> now(cells, kUnmarked);
    for (const auto& changes : f.frames) {
        for (const auto& [v, m] : changes) now[v] = m;
        out.push_back(now);
    }
    return out;
}

GridRunReport run(const RandomMap& m, GridAlgorithm algorithm) {
    GridRunSpec spec;
    spec.algorithm = algorithm;
    spec.start = m.start;
    if (isFindGoal(algorithm)) spec.goals = {m.goal};
    spec.logMoves = true;
    return runGrid(m.map, spec);
}

// Setup: OSP, cover-OSP and D* Lite on 60 random 10x10 maps, marks replayed with a budget that
// fits. Expect one frame per trajectory entry; at every frame the cell the agent moves to next is
// marked exactly one less than its cell (the freespace shortest-path step); a reached goal is
// marked 0 on the last frame.
GTEST_TEST(GridMarks, OspStepsToANeighbourMarkedOneLessOnEveryFrame) {
    sensorplan::testing::forEachCase(60, [](std::size_t i) {
        const RandomMap m = randomMap(100 + static_cast<unsigned>(i), 10, 10);
        for (GridAlgorithm a : {GridAlgorithm::Osp, GridAlgorithm::CoverOsp, GridAlgorithm::DStarLite}) {
            const GridRunReport r = run(m, a);
            const GridMarkFrames f = marksByFrame(m.map, r, 1u << 24);
            ASSERT_TRUE(f.unavailable.empty()) << f.unavailable;
            const auto& traj = r.result.trajectory;
            ASSERT_EQ(f.frames.size(), traj.size()) << toString(a) << " map " << i;
            const auto marks = expand(f, m.map.grid().idBound());
            for (std::size_t k = 0; k + 1 < traj.size(); ++k) {
                const Mark here = marks[k][traj[k]], there = marks[k][traj[k + 1]];
                ASSERT_NE(here, kUnmarked) << toString(a) << " map " << i << " frame " << k + 1;
                ASSERT_EQ(there, here - 1) << toString(a) << " map " << i << " frame " << k + 1;
            }
            if (r.result.reached) {
                EXPECT_EQ(marks.back()[traj.back()], 0) << toString(a) << " map " << i;
            }
        }
    });
}

// Setup: P-DFS and cover-P-DFS (keeping and forgetting the tree) on 60 random 10x10 maps. Expect,
// on every frame whose move goes to a cell not visited before, that cell to be marked and no
// neighbour of the agent behind an edge not yet found closed, and not visited, to be marked lower.
GTEST_TEST(GridMarks, PdfsStepsForwardToTheLowestMarkedUnvisitedNeighbour) {
    sensorplan::testing::forEachCase(60, [](std::size_t i) {
        const RandomMap m = randomMap(700 + static_cast<unsigned>(i), 10, 10);
        const GridGraph& grid = m.map.grid();
        for (GridAlgorithm a : {GridAlgorithm::Pdfs, GridAlgorithm::CoverPdfs, GridAlgorithm::CoverPdfsForget}) {
            const GridRunReport r = run(m, a);
            const GridMarkFrames f = marksByFrame(m.map, r, 1u << 24);
            ASSERT_TRUE(f.unavailable.empty()) << f.unavailable;
            const auto& traj = r.result.trajectory;
            ASSERT_EQ(f.frames.size(), traj.size());
            const auto marks = expand(f, grid.idBound());
            std::set<VertexId> visited{traj.front()};
            std::set<std::pair<VertexId, VertexId>> closed;
            std::size_t next = 0;
            std::vector<VertexId> nbrs;
            for (std::size_t k = 0; k + 1 < traj.size(); ++k) {
                for (; !r.result.attempts[next].ok; ++next) {
                    closed.insert({r.result.attempts[next].from, r.result.attempts[next].to});
                    closed.insert({r.result.attempts[next].to, r.result.attempts[next].from});
                }
                ++next;
                const VertexId from = traj[k], to = traj[k + 1];
                if (!visited.count(to)) {
                    const Mark chosen = marks[k][to];
                    ASSERT_NE(chosen, kUnmarked) << toString(a) << " map " << i << " frame " << k + 1;
                    grid.neighbors(from, nbrs);
                    for (VertexId w : nbrs) {
                        if (visited.count(w) || closed.count({from, w}) || marks[k][w] == kUnmarked) continue;
                        EXPECT_GE(marks[k][w], chosen) << toString(a) << " map " << i << " frame " << k + 1;
                    }
                }
                visited.insert(to);
            }
        }
    });
}

// Setup: DFS and cell-closing runs; an OSP run without its attempts logged; an OSP run with a
// budget smaller than frames x cells. Expect no frames and a reason each time.
GTEST_TEST(GridMarks, NoMarksWithoutAMarkerALogOrTheBudget) {
    const RandomMap m = randomMap(5, 10, 10);
    for (GridAlgorithm a : {GridAlgorithm::Dfs, GridAlgorithm::CellClosing}) {
        const GridMarkFrames f = marksByFrame(m.map, run(m, a), 1u << 24);
        EXPECT_TRUE(f.frames.empty());
        EXPECT_NE(f.unavailable.find("keeps no marks"), std::string::npos) << f.unavailable;
    }
    GridRunReport osp = run(m, GridAlgorithm::Osp);
    ASSERT_GT(osp.result.trajectory.size(), 2u);
    const GridMarkFrames small = marksByFrame(m.map, osp, 100);
    EXPECT_TRUE(small.frames.empty());
    EXPECT_NE(small.unavailable.find("too large"), std::string::npos) << small.unavailable;
    osp.result.attempts.clear();
    const GridMarkFrames unlogged = marksByFrame(m.map, osp, 1u << 24);
    EXPECT_TRUE(unlogged.frames.empty());
    EXPECT_NE(unlogged.unavailable.find("not logged"), std::string::npos) << unlogged.unavailable;
}

}  // namespace
