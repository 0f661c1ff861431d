// Agents with focused marking move exactly as with scratch marking: the agents' moves depend only
// on the marks they read and the graph's neighbour order, so exact focused marks must give the
// scratch trajectory move for move, on grids, on grids with shuffled neighbour order, and on joint
// lattices (wrap-around joints, random closed edges, goal groups).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "common/GridFixtures.h"
#include "common/ScatteredView.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/graph/ShuffledGraph.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {
namespace {

using testing::RandomGridSpec;

SearchOptions options(MarkingKind marking, std::uint64_t checkOneIn, std::uint64_t stall = 0) {
    SearchOptions o;
    o.marking = marking;
    o.focusedStallExpansions = stall;
    o.checkMarks = marking != MarkingKind::Scratch;  // and every sampled read against a fresh BFS
    o.adaptiveFallbackFloor = 8;                     // adaptive runs switch on these small graphs too
    o.adaptiveFallbackPerVertex = 2;
    o.checkMarksOneIn = checkOneIn;
    o.logAttempts = true;
    return o;
}

/// Runs @p alg with scratch, focused and adaptive marking and expects the same run.
void expectSameRun(Algorithm alg, const Graph& graph, const std::function<std::unique_ptr<Sensor>()>& sensor,
                   const Problem& problem, std::uint64_t checkOneIn, const std::string& what, std::uint64_t stall = 0) {
    auto s1 = sensor(), s2 = sensor();
    const SearchResult scr = runSearch(alg, graph, *s1, problem, options(MarkingKind::Scratch, 1));
    const SearchResult foc = runSearch(alg, graph, *s2, problem, options(MarkingKind::Focused, checkOneIn, stall));
    ASSERT_EQ(foc.trajectory, scr.trajectory) << toString(alg) << " " << what;
    ASSERT_EQ(foc.failedMoves, scr.failedMoves) << toString(alg) << " " << what;
    ASSERT_EQ(foc.reached, scr.reached) << toString(alg) << " " << what;
    ASSERT_EQ(foc.unreachable, scr.unreachable) << toString(alg) << " " << what;
    ASSERT_EQ(foc.goalsReached, scr.goalsReached) << toString(alg) << " " << what;
    // Adaptive marking (focused, then the wavefront from the query that stops pruning) too.
    auto s3 = sensor();
    const SearchResult ada = runSearch(alg, graph, *s3, problem, options(MarkingKind::Adaptive, checkOneIn, stall));
    ASSERT_EQ(ada.trajectory, scr.trajectory) << toString(alg) << " adaptive " << what;
    ASSERT_EQ(ada.failedMoves, scr.failedMoves) << toString(alg) << " adaptive " << what;
    ASSERT_EQ(ada.unreachable, scr.unreachable) << toString(alg) << " adaptive " << what;
}

std::uint64_t sampleFor(const Graph& g) {
    return g.idBound() <= 100 ? 1 : g.idBound() / 100;
}

constexpr Algorithm kFindGoal[] = {Algorithm::Osp, Algorithm::Pdfs, Algorithm::Dfs};
constexpr Algorithm kCoverGoal[] = {Algorithm::Osp, Algorithm::Pdfs, Algorithm::PdfsForget};

TEST(FocusedAgents, SameTrajectoriesAsScratchOnRandomGrids) {
    std::mt19937_64 rng(2024);
    int runs = 0;
    for (int n : {6, 12, 25})
        for (double blocked : {0.0, 0.2, 0.35})
            for (int i = 0; i < 6; ++i) {
                const GridGraph g = testing::randomGrid({n, n + 3, blocked, 0.1}, rng);
                if (!testing::hasFreeCell(g)) continue;
                const VertexId s = testing::randomFreeCell(g, rng), t = testing::randomFreeCell(g, rng);
                auto sensor = [&g] { return std::make_unique<GridSensor>(g); };
                GoalSet goals;
                goals.addGoal(t);
                const std::string what = std::to_string(n) + "x" + std::to_string(n + 3) + " #" + std::to_string(i);
                for (Algorithm alg : kFindGoal)
                    ASSERT_NO_FATAL_FAILURE(
                        expectSameRun(alg, g, sensor, Problem::findGoal(s, goals), sampleFor(g), what));
                // The same grid as scattered ids: the marker's stacked queue, where lowered keys
                // leave items behind (the grids' common case) that must be skipped.
                const testing::ScatteredView scattered(g);
                for (Algorithm alg : kFindGoal)
                    ASSERT_NO_FATAL_FAILURE(expectSameRun(alg, scattered, sensor, Problem::findGoal(s, goals),
                                                          sampleFor(g), what + " scattered"));
                if (n <= 12) {
                    for (Algorithm alg : kCoverGoal)
                        ASSERT_NO_FATAL_FAILURE(
                            expectSameRun(alg, g, sensor, Problem::coverGoal(g, s), sampleFor(g), what + " cover"));
                }
                runs += 1;
            }
    EXPECT_GT(runs, 40);
}

TEST(FocusedAgents, SameTrajectoriesAsScratchWhenEveryQueryCountsAsStalled) {
    // On a plain grid a query that stalls turns to the pocket heuristic (exact distances from the
    // candidates near the agent) and bounds the candidates by scans of the queue; at 1024^2 that
    // takes 4096 expansions, so here the threshold is 1, 3 and 40: every query, or most, leaves the
    // plain heuristic, grows pockets and comes back, and every read is checked against a BFS.
    std::mt19937_64 rng(4049);
    int runs = 0;
    for (int n : {7, 13, 24})
        for (double blocked : {0.15, 0.3})
            for (int i = 0; i < 5; ++i) {
                const GridGraph g = testing::randomGrid({n, n + 2, blocked, 0.1}, rng);
                if (!testing::hasFreeCell(g)) continue;
                const VertexId s = testing::randomFreeCell(g, rng), t = testing::randomFreeCell(g, rng);
                auto sensor = [&g] { return std::make_unique<GridSensor>(g); };
                GoalSet goals;
                goals.addGoal(t);
                for (std::uint64_t stall : {1, 3, 40}) {
                    const std::string what = std::to_string(n) + "x" + std::to_string(n + 2) + " #" +
                                             std::to_string(i) + " stall " + std::to_string(stall);
                    for (Algorithm alg : kFindGoal)
                        ASSERT_NO_FATAL_FAILURE(
                            expectSameRun(alg, g, sensor, Problem::findGoal(s, goals), 1, what, stall));
                    if (n <= 13) {
                        for (Algorithm alg : kCoverGoal)
                            ASSERT_NO_FATAL_FAILURE(
                                expectSameRun(alg, g, sensor, Problem::coverGoal(g, s), 1, what + " cover", stall));
                    }
                }
                runs += 1;
            }
    EXPECT_GT(runs, 25);
}

TEST(FocusedAgents, SameTrajectoriesAsScratchOnShuffledNeighbourOrder) {
    // (ShuffledGraph seeds a generator per neighbour list, which makes scratch's BFS slow: the
    // cover-goal runs are kept small.)
    std::mt19937_64 rng(77);
    for (int i = 0; i < 16; ++i) {
        const bool cover = i % 4 == 0;
        auto grid = std::make_shared<GridGraph>(
            testing::randomGrid(cover ? RandomGridSpec{8, 7, 0.2, 0.1} : RandomGridSpec{15, 11, 0.2, 0.1}, rng));
        if (!testing::hasFreeCell(*grid)) continue;
        const ShuffledGraph g(grid, 1000 + static_cast<std::uint64_t>(i));
        const VertexId s = testing::randomFreeCell(*grid, rng), t = testing::randomFreeCell(*grid, rng);
        auto sensor = [&grid] { return std::make_unique<GridSensor>(*grid); };
        GoalSet goals;
        goals.addGoal(t);
        const std::string what = "shuffled #" + std::to_string(i);
        for (Algorithm alg : kFindGoal)
            ASSERT_NO_FATAL_FAILURE(expectSameRun(alg, g, sensor, Problem::findGoal(s, goals), 3, what));
        if (cover) {
            for (Algorithm alg : kCoverGoal)
                ASSERT_NO_FATAL_FAILURE(expectSameRun(alg, g, sensor, Problem::coverGoal(g, s), 3, what + " cover"));
        }
    }
}

/// Blocks a fixed pseudo-random subset of a lattice's edges (about @p percent in 100).
class RandomEdgeSensor : public Sensor {
  public:
    RandomEdgeSensor(std::uint64_t seed, unsigned percent) : seed_(seed), percent_(percent) {}
    bool tryMove(VertexId from, VertexId to) override {
        std::uint64_t z = std::min(from, to) * 0x9E3779B97F4A7C15ull ^ (std::max(from, to) + seed_);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return (z ^ (z >> 31)) % 100 >= percent_;
    }

  private:
    std::uint64_t seed_;
    unsigned percent_;
};

TEST(FocusedAgents, SameTrajectoriesAsScratchOnJointLatticesWithClosedEdges) {
    const JointLattice lattices[] = {
        JointLattice({JointLimits::unlimited(), JointLimits::unlimited(), JointLimits::unlimited()}, {8, 6, 5}),
        JointLattice({JointLimits::bounded(-1.0, 1.0), JointLimits::unlimited(), JointLimits::bounded(0.0, 2.0),
                      JointLimits::unlimited()},
                     {5, 6, 4, 2}),
        JointLattice(std::vector<JointLimits>(5, JointLimits::bounded(-1.0, 1.0)), 4),
    };
    std::vector<std::unique_ptr<Graph>> views;  // each lattice also as scattered ids (the marker's stacked queue)
    for (const JointLattice& lattice : lattices) views.push_back(std::make_unique<testing::ScatteredView>(lattice));
    std::vector<const Graph*> graphs;
    for (const JointLattice& lattice : lattices) graphs.push_back(&lattice);
    for (const auto& view : views) graphs.push_back(view.get());
    std::mt19937_64 rng(3);
    for (const Graph* graph : graphs)
        for (unsigned percent : {0u, 15u, 30u, 45u})
            for (int i = 0; i < (graph->scatteredIds() ? 1 : 3); ++i) {
                const std::uint64_t seed = rng();
                auto sensor = [seed, percent] { return std::make_unique<RandomEdgeSensor>(seed, percent); };
                const Graph& lattice = *graph;
                std::uniform_int_distribution<VertexId> pick(0, lattice.idBound() - 1);
                const VertexId s = pick(rng);
                GoalSet goals;  // one task-space goal: a group of several joint-space vertices
                std::vector<VertexId> group;
                for (int k = 0; k < 3; ++k) {
                    const VertexId v = pick(rng);
                    if (v != s && std::find(group.begin(), group.end(), v) == group.end()) group.push_back(v);
                }
                if (group.empty()) continue;
                goals.addGroup(group);
                const std::string what = std::to_string(lattice.idBound()) + " ids" +
                                         (lattice.scatteredIds() ? " (scattered)" : "") + ", " +
                                         std::to_string(percent) + "% closed";
                for (Algorithm alg : kFindGoal)
                    ASSERT_NO_FATAL_FAILURE(
                        expectSameRun(alg, lattice, sensor, Problem::findGoal(s, goals), sampleFor(lattice), what));
                // Cover-goal over task cells: groups of vertices (ids with the same residue).
                std::vector<std::vector<VertexId>> cells(17);
                for (VertexId v = 0; v < lattice.idBound(); ++v) cells[(v * 7 + 3) % 17].push_back(v);
                for (Algorithm alg : kCoverGoal)
                    ASSERT_NO_FATAL_FAILURE(expectSameRun(alg, lattice, sensor,
                                                          Problem::coverGoal(s, GoalSet::fromGroups(cells)),
                                                          sampleFor(lattice), what + " cover"));
            }
}

}  // namespace
}  // namespace sensorplan
