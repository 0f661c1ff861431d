// D* Lite (search/DStarLite.h) on the random grids of oracle_test.cpp, judged by BFS on the true grid
// and, move by move, by BFS on what the agent knew when it moved; compared with OSP.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <iostream>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/GridFixtures.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/DStarLite.h"
#include "sensorplan/search/Knowledge.h"

namespace sensorplan {
namespace {

constexpr std::int64_t kFar = std::numeric_limits<std::int64_t>::max();

struct Case {
    GridGraph grid;
    VertexId start;
    std::vector<VertexId> goals;
    std::vector<char> reach;  // from the start, on the true grid
    testing::ReachableSize size;
};

/// The problems of oracle_test.cpp's makeCases (sizes 5..30, blocked cells and cut edges at three
/// densities each), here with @p goalCount random free goal cells (possibly repeated: a repeat is
/// dropped).
std::vector<Case> makeCases(std::uint64_t seed, int perSetting, int goalCount,
                            std::vector<int> sizes = {5, 10, 20, 30}) {
    std::mt19937_64 rng(seed);
    std::vector<Case> cases;
    for (int n : sizes)
        for (double blocked : {0.0, 0.15, 0.3})
            for (double cut : {0.0, 0.1, 0.25})
                for (int i = 0; i < perSetting; ++i) {
                    GridGraph g = testing::randomGrid({n, n, blocked, cut}, rng);
                    if (!testing::hasFreeCell(g)) continue;
                    const VertexId s = testing::randomFreeCell(g, rng);
                    std::vector<VertexId> goals;
                    for (int k = 0; k < goalCount; ++k) {
                        const VertexId t = testing::randomFreeCell(g, rng);
                        if (std::find(goals.begin(), goals.end(), t) == goals.end()) goals.push_back(t);
                    }
                    auto reach = testing::reachableSet(g, s);
                    auto size = testing::reachableSize(g, reach);
                    cases.push_back({std::move(g), s, std::move(goals), std::move(reach), size});
                }
    return cases;
}

GoalSet goalSet(const Case& c) {
    GoalSet goals;
    for (VertexId t : c.goals) goals.addGoal(t);
    return goals;
}

/// Edges as (lower id, higher id).
using EdgeSet = std::set<std::pair<VertexId, VertexId>>;
std::pair<VertexId, VertexId> edgeOf(VertexId a, VertexId b) {
    return {std::min(a, b), std::max(a, b)};
}

/// Breadth-first distances to the nearest of @p goals over the grid's topology without the edges
/// in @p closed (what the agent assumes), or over the true grid (the oracle) when @p truth is set.
std::vector<std::int64_t> distances(const GridGraph& g, const std::vector<VertexId>& goals, const EdgeSet& closed,
                                    bool truth = false) {
    std::vector<std::int64_t> d(g.idBound(), kFar);
    std::deque<VertexId> queue;
    for (VertexId t : goals) {
        d[t] = 0;
        queue.push_back(t);
    }
    std::vector<VertexId> nbrs;
    while (!queue.empty()) {
        const VertexId v = queue.front();
        queue.pop_front();
        if (truth)
            g.trueNeighbors(v, nbrs);
        else
            g.neighbors(v, nbrs);
        for (VertexId w : nbrs)
            if (d[w] == kFar && !closed.count(edgeOf(v, w))) {
                d[w] = d[v] + 1;
                queue.push_back(w);
            }
    }
    return d;
}

/// Every run: the trajectory is a chain of moves from the start, each attempt agrees with the true
/// grid, and (D* Lite's defining property, as OSP's) every attempt goes from the agent's vertex to
/// a neighbour one step nearer the goals under what the agent knew then: the grid with the edges
/// found closed so far removed. Also returns the closed edges found.
void checkRun(const Case& c, const SearchResult& r, const std::vector<VertexId>& goals, EdgeSet* closedOut = nullptr,
              const EdgeSet& knownClosed = {}) {
    ASSERT_FALSE(r.stopped);
    ASSERT_EQ(r.trajectory.size(), r.moves + 1);
    ASSERT_EQ(r.trajectory.front(), c.start);
    ASSERT_EQ(r.attempts.size(), r.moves + r.failedMoves);
    EdgeSet closed = knownClosed;
    std::vector<std::int64_t> d = distances(c.grid, goals, closed);
    VertexId at = c.start;
    std::size_t k = 1;
    for (const Attempt& a : r.attempts) {
        ASSERT_EQ(a.from, at);
        ASSERT_EQ(a.ok, c.grid.passable(a.from, a.to)) << c.grid.describe(a.from) << " -> " << c.grid.describe(a.to);
        ASSERT_FALSE(closed.count(edgeOf(a.from, a.to))) << "retried a closed edge";
        ASSERT_NE(d[a.from], kFar) << "moved although no goal was reachable under its knowledge";
        ASSERT_EQ(d[a.to] + 1, d[a.from]) << "move " << c.grid.describe(a.from) << " -> " << c.grid.describe(a.to)
                                          << " is not on a shortest path under the knowledge of the time";
        if (a.ok) {
            at = a.to;
            ASSERT_EQ(r.trajectory[k++], at);
        } else {
            closed.insert(edgeOf(a.from, a.to));
            d = distances(c.grid, goals, closed);
        }
    }
    std::set<VertexId> distinct(r.trajectory.begin(), r.trajectory.end());
    ASSERT_EQ(r.covered, distinct.size());
    for (VertexId v : distinct) ASSERT_TRUE(c.reach[v]);
    if (closedOut) *closedOut = closed;
}

/// Stops a run that exceeds any sensible number of polls, so a non-terminating agent fails the
/// test instead of hanging it.
SearchOptions options(std::uint64_t limit, std::uint64_t& polls) {
    SearchOptions o;
    o.logAttempts = true;
    o.shouldStop = [&polls, limit] { return ++polls > limit; };
    return o;
}

std::uint64_t limitFor(const GridGraph& g) {
    return 100 * g.idBound() + 100;
}

void checkFindGoal(const Case& c, const SearchResult& r) {
    ASSERT_NO_FATAL_FAILURE(checkRun(c, r, c.goals));
    const auto truth = distances(c.grid, c.goals, {}, true);  // to the nearest goal, on the true grid
    const bool reachable = truth[c.start] != kFar;
    ASSERT_EQ(r.reached, reachable) << "start " << c.grid.describe(c.start);
    ASSERT_EQ(r.unreachable, !reachable);
    ASSERT_EQ(r.goalsReached, reachable ? 1u : 0u);
    if (r.reached) {
        ASSERT_NE(std::find(c.goals.begin(), c.goals.end(), r.trajectory.back()), c.goals.end());
        ASSERT_GE(r.moves, static_cast<std::uint64_t>(truth[c.start]));
        if (r.failedMoves == 0) {
            ASSERT_EQ(r.moves, static_cast<std::uint64_t>(truth[c.start]));
        }
    }
    const bool startIsGoal = std::find(c.goals.begin(), c.goals.end(), c.start) != c.goals.end();
    if (!startIsGoal) {
        ASSERT_GT(r.marks, 0u);
        ASSERT_GT(r.expansions, 0u);
    }
}

TEST(DStarLite, FindGoalReachedExactlyWhenBfsReachesAndEveryMoveIsShortest) {
    const auto cases = makeCases(0xD57A, 30, 1);
    ASSERT_GT(cases.size(), 1000u);
    std::uint64_t withoutFailure = 0;
    for (const Case& c : cases) {
        GridSensor sensor(c.grid);
        std::uint64_t polls = 0;
        const auto r =
            runDStarLite(c.grid, sensor, Problem::findGoal(c.start, goalSet(c)), options(limitFor(c.grid), polls));
        ASSERT_NO_FATAL_FAILURE(checkFindGoal(c, r));
        withoutFailure += r.reached && r.failedMoves == 0 && r.moves > 0;
    }
    EXPECT_GT(withoutFailure, 50u);  // the moves == BFS distance check was exercised
}

TEST(DStarLite, GoalSetsOfSeveralGoals) {
    for (int goalCount : {2, 3, 5}) {
        const auto cases = makeCases(0x5E7 + goalCount, 10, goalCount);
        for (const Case& c : cases) {
            GridSensor sensor(c.grid);
            std::uint64_t polls = 0;
            const auto r = runSearch(Algorithm::DStarLite, c.grid, sensor, Problem::findGoal(c.start, goalSet(c)),
                                     options(limitFor(c.grid), polls));
            ASSERT_NO_FATAL_FAILURE(checkFindGoal(c, r));
        }
    }
}

// A goal group (all its vertices one goal, ch. 4.5) is reached at any of its vertices.
TEST(DStarLite, GoalGroups) {
    const auto cases = makeCases(0x6A0, 10, 4, {10, 20});
    for (const Case& c : cases) {
        GoalSet goals;
        goals.addGroup(c.goals);
        GridSensor sensor(c.grid);
        std::uint64_t polls = 0;
        const auto r =
            runDStarLite(c.grid, sensor, Problem::findGoal(c.start, goals), options(limitFor(c.grid), polls));
        ASSERT_NO_FATAL_FAILURE(checkFindGoal(c, r));
    }
}

// Cover-goal (every cell a goal of its own): retiring a reached goal raises its rhs from 0, which
// D* Lite repairs like an edge cost increase. Every reachable cell is visited, no other.
TEST(DStarLite, CoverGoalVisitsExactlyTheReachableSet) {
    const auto cases = makeCases(0xC0DE, 6, 1, {5, 10, 20});
    for (const Case& c : cases) {
        GridSensor sensor(c.grid);
        std::uint64_t polls = 0;
        const auto r =
            runDStarLite(c.grid, sensor, Problem::coverGoal(c.grid, c.start), options(limitFor(c.grid), polls));
        ASSERT_FALSE(r.stopped);
        ASSERT_EQ(r.trajectory.front(), c.start);
        VertexId at = c.start;
        for (const Attempt& a : r.attempts) {
            ASSERT_EQ(a.from, at);
            ASSERT_EQ(a.ok, c.grid.passable(a.from, a.to));
            if (a.ok) at = a.to;
        }
        ASSERT_EQ(r.covered, c.size.n);
        ASSERT_EQ(r.goalsReached, c.size.n - 1);
        ASSERT_EQ(r.unreachable, c.size.n < c.grid.idBound());
        ASSERT_FALSE(r.reached);
    }
}

// What an earlier search learnt is used: a second query over the same Knowledge never retries an
// edge the first found closed (it may still fail on others: a path the first never tried can now be
// the shortest optimistic one).
TEST(DStarLite, KnowledgeHandedOverIsUsed) {
    const auto cases = makeCases(0x4B4E, 4, 1, {10, 20, 30});
    std::uint64_t secondRunsWithKnownClosed = 0;
    for (const Case& c : cases) {
        Knowledge knowledge(c.grid);
        GridSensor sensor(c.grid);
        std::uint64_t polls = 0;
        SearchOptions o = options(limitFor(c.grid), polls);
        o.knowledge = &knowledge;
        const auto first = runDStarLite(c.grid, sensor, Problem::findGoal(c.start, goalSet(c)), o);
        EdgeSet closed;
        ASSERT_NO_FATAL_FAILURE(checkRun(c, first, c.goals, &closed));
        ASSERT_EQ(knowledge.closedEdgeCount(), closed.size());
        const auto second = runDStarLite(c.grid, sensor, Problem::findGoal(c.start, goalSet(c)), o);
        ASSERT_NO_FATAL_FAILURE(checkRun(c, second, c.goals, nullptr, closed));  // knownClosed: none retried
        ASSERT_EQ(second.reached, first.reached);
        secondRunsWithKnownClosed += !closed.empty();
    }
    EXPECT_GT(secondRunsWithKnownClosed, 20u);
}

/// A grid that knows no distance bound (Graph's default 0): D* Lite without a heuristic.
class NoHeuristic : public Graph {
  public:
    explicit NoHeuristic(const GridGraph& g) : g_(g) {}
    void neighbors(VertexId v, std::vector<VertexId>& out) const override { g_.neighbors(v, out); }
    std::uint64_t idBound() const override { return g_.idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return g_.vertexCount(); }
    bool isVertex(VertexId v) const override { return g_.isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { g_.vertices(out); }

  private:
    const GridGraph& g_;
};

// The heuristic focuses the search: across an empty 40 x 40 grid along row 20, Manhattan distance
// expands little more than the row, the blind search every cell nearer the goal than the start
// (about half the grid); both walk the 39 moves of the row.
TEST(DStarLite, HeuristicFocusesTheSearch) {
    GridGraph grid(40, 40);
    NoHeuristic blind(grid);
    const VertexId s = grid.id(0, 20), t = grid.id(39, 20);
    GridSensor a(grid), b(grid);
    GoalSet goals;
    goals.addGoal(t);
    const auto focused = runDStarLite(grid, a, Problem::findGoal(s, goals));
    const auto plain = runDStarLite(blind, b, Problem::findGoal(s, goals));
    EXPECT_EQ(focused.moves, 39u);
    EXPECT_EQ(plain.moves, 39u);
    EXPECT_LE(focused.expansions, 2 * 40u);
    EXPECT_GT(plain.expansions, grid.idBound() / 3);
}

// shouldStop is polled inside the search, not only between moves: a blind search over a
// 200 x 200 grid (about 40000 expansions before the first move) stops after about 1024.
TEST(DStarLite, StopsInsideTheSearch) {
    GridGraph grid(200, 200);
    NoHeuristic blind(grid);
    GridSensor sensor(grid);
    GoalSet goals;
    goals.addGoal(grid.id(199, 199));
    SearchOptions o;
    o.shouldStop = [] { return true; };
    const auto r = runDStarLite(blind, sensor, Problem::findGoal(grid.id(0, 0), goals), o);
    EXPECT_TRUE(r.stopped);
    EXPECT_EQ(r.moves, 0u);
    EXPECT_LT(r.expansions, 2000u);
    EXPECT_GT(r.expansions, 0u);
}

TEST(DStarLite, ProgressCountersAndStartAtGoal) {
    GridGraph grid(12, 12);
    for (int y = 0; y < 11; ++y) grid.setBlocked(grid.id(6, y));
    GridSensor sensor(grid);
    GoalSet goals;
    goals.addGoal(grid.id(11, 0));
    SearchProgress progress;
    SearchOptions o;
    o.progress = &progress;
    const auto r = runDStarLite(grid, sensor, Problem::findGoal(grid.id(0, 0), goals), o);
    ASSERT_TRUE(r.reached);
    EXPECT_GT(r.failedMoves, 0u);
    EXPECT_EQ(progress.moves.load(), r.moves);
    EXPECT_EQ(progress.failedMoves.load(), r.failedMoves);
    EXPECT_EQ(progress.marks.load(), r.marks);
    EXPECT_TRUE(r.attempts.empty());  // logAttempts off

    const auto here = runDStarLite(grid, sensor, Problem::findGoal(grid.id(11, 0), goals));
    EXPECT_TRUE(here.reached);
    EXPECT_EQ(here.moves, 0u);
    EXPECT_EQ(here.trajectory.size(), 1u);
    EXPECT_THROW(runDStarLite(grid, sensor, Problem::findGoal(grid.idBound(), goals)), std::invalid_argument);
    EXPECT_STREQ(toString(Algorithm::DStarLite), "dstar-lite");
}

// D* Lite and OSP both follow a shortest path under the same knowledge, re-plan on the same events
// and break ties the same way (first neighbour in graph order) over their distance estimates. OSP's
// marks are exact; D* Lite's g-values are exact at least for the vertices whose key is below the
// agent's when ComputeShortestPath stops, and with a consistent heuristic and the paper's second key
// component (min(g, rhs), lower first) that includes every neighbour one step nearer the goal of
// every vertex on the path it then follows. So the two should make the same moves, and on these
// problems they do (printed: identical runs). Equality is reported, not asserted: it rests on the
// queue's tie-break, which a faithful D* Lite may choose otherwise, and then it would follow
// another of several equally short paths and try other unknown edges, changing single runs either
// way. What must hold for any faithful variant is that the means agree: 5% of OSP's mean moves,
// which over ~900 reached problems of 18 moves on average is about one move in twenty and still
// well below what following non-shortest paths (already excluded move by move above) or missing a
// re-plan would cost; failed moves within 10% (plus 0.05 for small means) on the same grounds.
TEST(DStarLite, AgreesWithOspOnAverage) {
    const auto cases = makeCases(0x05B, 30, 1);
    std::uint64_t same = 0, sameMoves = 0, reachedBoth = 0;
    double ospMoves = 0, dstarMoves = 0, ospFailed = 0, dstarFailed = 0;
    for (const Case& c : cases) {
        GridSensor a(c.grid), b(c.grid);
        std::uint64_t p1 = 0, p2 = 0;
        const auto osp = runOsp(c.grid, a, Problem::findGoal(c.start, goalSet(c)), options(limitFor(c.grid), p1));
        const auto dstar =
            runDStarLite(c.grid, b, Problem::findGoal(c.start, goalSet(c)), options(limitFor(c.grid), p2));
        ASSERT_EQ(osp.reached, dstar.reached);
        ASSERT_EQ(osp.unreachable, dstar.unreachable);
        same += osp.trajectory == dstar.trajectory && osp.attempts.size() == dstar.attempts.size();
        sameMoves += osp.moves == dstar.moves;
        if (!osp.reached) continue;
        ++reachedBoth;
        ospMoves += static_cast<double>(osp.moves);
        dstarMoves += static_cast<double>(dstar.moves);
        ospFailed += static_cast<double>(osp.failedMoves);
        dstarFailed += static_cast<double>(dstar.failedMoves);
    }
    ASSERT_GT(reachedBoth, 500u);
    const double n = static_cast<double>(reachedBoth);
    std::cout << "[ D* Lite vs OSP ] " << cases.size() << " problems: identical runs " << same << ", equal moves "
              << sameMoves << "; over the " << reachedBoth << " reached: mean moves OSP " << ospMoves / n
              << ", D* Lite " << dstarMoves / n << "; mean failed moves OSP " << ospFailed / n << ", D* Lite "
              << dstarFailed / n << '\n';
    RecordProperty("identical_runs", static_cast<int>(same));
    EXPECT_LE(std::abs(dstarMoves - ospMoves) / n, 0.05 * ospMoves / n);
    EXPECT_LE(std::abs(dstarFailed - ospFailed) / n, 0.10 * ospFailed / n + 0.05);
}

}  // namespace
}  // namespace sensorplan
