// Oracle tests: every agent on thousands of random grids, judged by plain BFS on the true graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "common/GridFixtures.h"
#include "common/ParallelCases.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {
namespace {

using testing::RandomGridSpec;

struct Case {
    GridGraph grid;
    VertexId start;
    VertexId goal;
    std::vector<char> reach;
    testing::ReachableSize size;
};

/// Problems over several sizes and densities, blocked cells and cut edges both.
std::vector<Case> makeCases(std::uint64_t seed, int perSetting) {
    std::mt19937_64 rng(seed);
    std::vector<Case> cases;
    for (int n : {5, 10, 20, 30})
        for (double blocked : {0.0, 0.15, 0.3})
            for (double cut : {0.0, 0.1, 0.25})
                for (int i = 0; i < perSetting; ++i) {
                    GridGraph g = testing::randomGrid({n, n, blocked, cut}, rng);
                    if (!testing::hasFreeCell(g)) continue;
                    const VertexId s = testing::randomFreeCell(g, rng), t = testing::randomFreeCell(g, rng);
                    auto reach = testing::reachableSet(g, s);
                    auto size = testing::reachableSize(g, reach);
                    cases.push_back({std::move(g), s, t, std::move(reach), size});
                }
    return cases;
}

/// Checks what every run must satisfy: the trajectory is a chain of adjacent cells starting at the
/// start; every successful move is passable in the true grid and every failed one is not.
void checkAttempts(const Case& c, const SearchResult& r) {
    ASSERT_FALSE(r.stopped);
    ASSERT_EQ(r.trajectory.size(), r.moves + 1);
    ASSERT_EQ(r.trajectory.front(), c.start);
    ASSERT_EQ(r.attempts.size(), r.moves + r.failedMoves);
    VertexId at = c.start;
    std::size_t k = 1;
    for (const Attempt& a : r.attempts) {
        ASSERT_EQ(a.from, at);
        ASSERT_EQ(a.ok, c.grid.passable(a.from, a.to))
            << "move " << c.grid.describe(a.from) << " -> " << c.grid.describe(a.to);
        if (a.ok) {
            at = a.to;
            ASSERT_EQ(r.trajectory[k++], at);
        }
    }
    std::set<VertexId> distinct(r.trajectory.begin(), r.trajectory.end());
    ASSERT_EQ(r.covered, distinct.size());
    for (VertexId v : distinct) ASSERT_TRUE(c.reach[v]);
}

/// Incremental marks are checked read by read against a from-scratch BFS of the same knowledge
/// (CheckedMarker): one BFS per read, so a run costs O(V^2) and the larger grids would take most of
/// the suite. Grids of up to kFullCheckVertices (the 5x5 and 10x10 ones) have every read checked;
/// a larger grid a fixed pseudo-random subset of about one read in V / kFullCheckVertices (one in 4
/// on 20x20, one in 9 on 30x30), i.e. about as many checked reads per run as a 10x10 grid gets
/// (CheckedMarker's own tests show a sample catches a wrong read that recurs). The problems are the
/// same, and every run still has all its attempts, its trajectory and its outcome checked against
/// the true grid.
constexpr std::uint64_t kFullCheckVertices = 100;

std::uint64_t checkOneIn(const GridGraph& g) {
    return g.idBound() <= kFullCheckVertices ? 1 : g.idBound() / kFullCheckVertices;
}

/// Focused marks are checked more sparsely in the oracles (one read in kFocusedSparser times as
/// many), which keeps the third marking's cost to a few seconds: the runs are also compared move
/// for move with the scratch run of the same case (equal trajectories need exact answers), and
/// FocusedAgents / FocusedMarker check every read on their own problems.
constexpr std::uint64_t kFocusedSparser = 8;
constexpr std::size_t kFocusedCoverEvery = 4;

std::uint64_t checkOneIn(const GridGraph& g, MarkingKind marking) {
    return marking == MarkingKind::Focused || marking == MarkingKind::Adaptive ? checkOneIn(g) * kFocusedSparser
                                                                               : checkOneIn(g);
}

/// Adaptive marking in the oracles hands over to the wavefront once its focused work passes this
/// floor and this much per touched vertex, so that small grids see the switch (at varying points).
constexpr std::uint64_t kAdaptiveFloor = 16;
constexpr std::uint64_t kAdaptivePerVertex = 2;

/// Every marking the oracles run; scratch is the reference the others are compared with.
constexpr MarkingKind kMarkings[] = {MarkingKind::Incremental, MarkingKind::Scratch, MarkingKind::Focused,
                                     MarkingKind::Adaptive};

/// Equal runs: a lazy marker's moves must be scratch's.
void expectSameMoves(const SearchResult& a, const SearchResult& scratch) {
    ASSERT_EQ(a.trajectory, scratch.trajectory);
    ASSERT_EQ(a.failedMoves, scratch.failedMoves);
}

/// Stops a run that exceeds any sensible number of moves, so a non-terminating agent fails the
/// test instead of hanging it.
SearchOptions options(MarkingKind marking, std::uint64_t limit, std::uint64_t& steps, std::uint64_t checkEvery = 1) {
    SearchOptions o;
    o.marking = marking;
    o.checkMarks = marking != MarkingKind::Scratch;  // lazy marks' reads are compared to a fresh BFS
    o.checkMarksOneIn = checkEvery;
    o.adaptiveFallbackFloor = kAdaptiveFloor;
    o.adaptiveFallbackPerVertex = kAdaptivePerVertex;
    o.logAttempts = true;
    o.shouldStop = [&steps, limit] { return ++steps > limit; };
    return o;
}

class FindGoalOracle : public ::testing::TestWithParam<Algorithm> {};

TEST_P(FindGoalOracle, ReachedExactlyWhenBfsReachesAndBoundsHold) {
    const Algorithm alg = GetParam();
    const auto cases = makeCases(0xC0FFEE + static_cast<int>(alg), 30);
    ASSERT_GT(cases.size(), 1000u);
    testing::forEachCase(cases.size(), [&](std::size_t i) {
        const Case& c = cases[i];
        SearchResult scratch;
        for (MarkingKind marking : kMarkings) {
            GridSensor sensor(c.grid);
            GoalSet goals;
            goals.addGoal(c.goal);
            std::uint64_t steps = 0;
            const auto r =
                runSearch(alg, c.grid, sensor, Problem::findGoal(c.start, goals),
                          options(marking, 100 * c.grid.idBound() + 100, steps, checkOneIn(c.grid, marking)));
            if (marking == MarkingKind::Scratch) scratch = r;
            if (marking == MarkingKind::Focused || marking == MarkingKind::Adaptive) {
                ASSERT_NO_FATAL_FAILURE(expectSameMoves(r, scratch));
            }
            ASSERT_NO_FATAL_FAILURE(checkAttempts(c, r));
            const bool reachable = c.reach[c.goal];
            ASSERT_EQ(r.reached, reachable) << toString(alg) << " on case with start " << c.grid.describe(c.start);
            ASSERT_EQ(r.unreachable, !reachable);
            if (r.reached) {
                ASSERT_EQ(r.trajectory.back(), c.goal);
            }
            if (alg == Algorithm::Pdfs || alg == Algorithm::Dfs) {
                // ch. 5.5 (e), (f)
                ASSERT_LE(r.moves, 2 * (c.size.n - 1));
                ASSERT_LE(r.moves + r.failedMoves, c.size.m + c.size.n - 1);
            }
            if (c.start != c.goal) {
                ASSERT_GT(r.marks, 0u);
            }
        }
    });
}

INSTANTIATE_TEST_SUITE_P(Agents, FindGoalOracle, ::testing::Values(Algorithm::Osp, Algorithm::Pdfs, Algorithm::Dfs),
                         [](const auto& param_info) { return std::string(toString(param_info.param)); });

class CoverGoalOracle : public ::testing::TestWithParam<Algorithm> {};

TEST_P(CoverGoalOracle, VisitsExactlyTheReachableSet) {
    const Algorithm alg = GetParam();
    const auto cases = makeCases(0xBEEF + static_cast<int>(alg), 28);
    ASSERT_GT(cases.size(), 1000u);
    testing::forEachCase(cases.size(), [&](std::size_t i) {
        const Case& c = cases[i];
        SearchResult scratch;
        for (MarkingKind marking : kMarkings) {
            // Focused runs cost what incremental ones do (cover-goal resets and marks every goal
            // often); one case in kFocusedCoverEvery keeps the third marking to a few seconds, and
            // another one in kFocusedCoverEvery the fourth (adaptive).
            if (marking == MarkingKind::Focused && i % kFocusedCoverEvery != 0) continue;
            if (marking == MarkingKind::Adaptive && i % kFocusedCoverEvery != 1) continue;
            GridSensor sensor(c.grid);
            std::uint64_t steps = 0;
            const auto r =
                runSearch(alg, c.grid, sensor, Problem::coverGoal(c.grid, c.start),
                          options(marking, 100 * c.grid.idBound() + 100, steps, checkOneIn(c.grid, marking)));
            if (marking == MarkingKind::Scratch) scratch = r;
            if (marking == MarkingKind::Focused || marking == MarkingKind::Adaptive) {
                ASSERT_NO_FATAL_FAILURE(expectSameMoves(r, scratch));
            }
            ASSERT_NO_FATAL_FAILURE(checkAttempts(c, r));
            ASSERT_EQ(r.covered, c.size.n) << toString(alg) << " covered " << r.covered << " of " << c.size.n;
            ASSERT_EQ(r.goalsReached, c.size.n - 1);
            ASSERT_EQ(r.unreachable, c.size.n < c.grid.idBound());
            if (alg == Algorithm::Pdfs) {
                ASSERT_LE(r.moves, 2 * (c.size.n - 1));
                ASSERT_LE(r.moves + r.failedMoves, c.size.m + c.size.n - 1);
            }
        }
    });
}

INSTANTIATE_TEST_SUITE_P(Agents, CoverGoalOracle,
                         ::testing::Values(Algorithm::Osp, Algorithm::Pdfs, Algorithm::PdfsForget),
                         [](const auto& param_info) {
                             return std::string(toString(param_info.param)) == "pdfs-forget"
                                        ? std::string("pdfs_forget")
                                        : std::string(toString(param_info.param));
                         });

// OSP's moves depend only on the marks it reads and its tie-break, so exact incremental and focused
// marks must give the scratch trajectory move for move.
TEST(OspMarking, ScratchIncrementalFocusedAndAdaptiveGiveTheSameTrajectory) {
    const auto cases = makeCases(77, 20);
    testing::forEachCase(cases.size(), [&](std::size_t i) {
        const Case& c = cases[i];
        GoalSet goals;
        goals.addGoal(c.goal);
        std::uint64_t s1 = 0, s2 = 0, s3 = 0, s4 = 0;
        GridSensor a(c.grid), b(c.grid), d(c.grid), e(c.grid);
        const auto inc = runOsp(c.grid, a, Problem::findGoal(c.start, goals),
                                options(MarkingKind::Incremental, 1u << 30, s1, checkOneIn(c.grid)));
        const auto scr =
            runOsp(c.grid, b, Problem::findGoal(c.start, goals), options(MarkingKind::Scratch, 1u << 30, s2));
        const auto foc = runOsp(c.grid, d, Problem::findGoal(c.start, goals),
                                options(MarkingKind::Focused, 1u << 30, s3, checkOneIn(c.grid, MarkingKind::Focused)));
        ASSERT_EQ(inc.trajectory, scr.trajectory);
        ASSERT_EQ(inc.failedMoves, scr.failedMoves);
        const auto ada =
            runOsp(c.grid, e, Problem::findGoal(c.start, goals),
                   options(MarkingKind::Adaptive, 1u << 30, s4, checkOneIn(c.grid, MarkingKind::Adaptive)));
        ASSERT_EQ(foc.trajectory, scr.trajectory);
        ASSERT_EQ(foc.failedMoves, scr.failedMoves);
        ASSERT_EQ(ada.trajectory, scr.trajectory);
        ASSERT_EQ(ada.failedMoves, scr.failedMoves);
    });
}

}  // namespace
}  // namespace sensorplan
