// Cover-goal with a bound on proving (SearchOptions::detourBudget): on random grids, judged by the
// oracle (BFS on the true grid), every cell is covered, given up or proved unreachable, and only
// cells the oracle cannot reach are ever claimed unreachable; with no bound the run is the complete one.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <set>
#include <unordered_set>

#include "common/GridFixtures.h"
#include "common/ParallelCases.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {
namespace {

struct Case {
    GridGraph grid;
    VertexId start;
    std::vector<char> reach;
};

std::vector<Case> makeCases(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<Case> cases;
    for (int n : {4, 8, 14})
        for (double blocked : {0.0, 0.2, 0.35})
            for (double cut : {0.0, 0.15, 0.3})
                for (int i = 0; i < 12; ++i) {
                    GridGraph g = testing::randomGrid({n, n, blocked, cut}, rng);
                    if (!testing::hasFreeCell(g)) continue;
                    const VertexId s = testing::randomFreeCell(g, rng);
                    std::vector<char> reach = testing::reachableSet(g, s);
                    cases.push_back({std::move(g), s, std::move(reach)});
                }
    return cases;
}

SearchOptions options(std::optional<std::uint64_t> budget, MarkingKind marking) {
    SearchOptions o;
    o.marking = marking;
    o.logAttempts = true;
    o.detourBudget = budget;
    o.checkMarks = marking != MarkingKind::Scratch;  // every read against a fresh BFS
    return o;
}

SearchResult cover(Algorithm alg, const Case& c, const SearchOptions& o) {
    GridSensor sensor(c.grid);
    return runSearch(alg, c.grid, sensor, Problem::coverGoal(c.grid, c.start), o);
}

/// The move after which the last cell was first entered.
std::uint64_t lastFirstVisit(const std::vector<VertexId>& trajectory) {
    std::set<VertexId> seen;
    std::uint64_t last = 0;
    for (std::size_t k = 0; k < trajectory.size(); ++k)
        if (seen.insert(trajectory[k]).second) last = k;
    return last;
}

class BoundedProofOracle : public ::testing::TestWithParam<Algorithm> {};

TEST_P(BoundedProofOracle, EveryCellCoveredGivenUpOrTrulyUnreachable) {
    const Algorithm alg = GetParam();
    const std::vector<Case> cases = makeCases(0xC0FE + static_cast<int>(alg));
    ASSERT_GT(cases.size(), 250u);
    std::atomic<std::uint64_t> givenUp{0}, reachableGivenUp{0};
    testing::forEachCase(cases.size(), [&](std::size_t i) {
        const Case& c = cases[i];
        for (std::uint64_t budget : {0, 1, 2, 6, 30})
            for (MarkingKind marking : {MarkingKind::Incremental, MarkingKind::Focused}) {
                const SearchResult r = cover(alg, c, options(budget, marking));
                ASSERT_FALSE(r.stopped);
                ASSERT_EQ(r.trajectory.front(), c.start);
                ASSERT_EQ(r.trajectory.size(), r.moves + 1);
                for (const Attempt& a : r.attempts) ASSERT_EQ(a.ok, c.grid.passable(a.from, a.to));
                const std::set<VertexId> visited(r.trajectory.begin(), r.trajectory.end());
                ASSERT_EQ(r.covered, visited.size());
                std::unordered_set<VertexId> unproved;
                for (VertexId v : r.givenUp) {
                    ASSERT_NE(v, c.start);
                    ASSERT_TRUE(unproved.insert(v).second) << "a cell given up twice";
                    if (visited.count(v)) unproved.erase(v);  // passed through later: covered
                    givenUp.fetch_add(1);
                    if (c.reach[v]) reachableGivenUp.fetch_add(1);
                }
                // What is neither covered nor given up is what the run claims unreachable.
                std::uint64_t claimed = 0;
                for (VertexId v = 0; v < c.grid.idBound(); ++v) {
                    if (visited.count(v)) {
                        ASSERT_TRUE(c.reach[v]);
                    } else if (!unproved.count(v)) {
                        ASSERT_FALSE(c.reach[v]) << "cell " << c.grid.describe(v) << " claimed unreachable (budget "
                                                 << budget << ", " << toString(alg) << ")";
                        ++claimed;
                    }
                }
                ASSERT_EQ(visited.size() + unproved.size() + claimed, c.grid.idBound());
                ASSERT_EQ(r.unreachable, claimed > 0);
                ASSERT_EQ(r.cleaningMoves, lastFirstVisit(r.trajectory));
            }
    });
    // The bound bites: some cells are given up, reachable ones among them at the smallest budgets.
    EXPECT_GT(givenUp.load(), 0u);
    EXPECT_GT(reachableGivenUp.load(), 0u);
}

TEST_P(BoundedProofOracle, NoBoundAndAnUnreachedBoundAreTheCompleteRun) {
    const Algorithm alg = GetParam();
    const std::vector<Case> cases = makeCases(0xD00D + static_cast<int>(alg));
    testing::forEachCase(cases.size(), [&](std::size_t i) {
        const Case& c = cases[i];
        const SearchResult complete = cover(alg, c, options(std::nullopt, MarkingKind::Incremental));
        const SearchResult huge = cover(alg, c, options(1000000000000ull, MarkingKind::Incremental));
        ASSERT_TRUE(huge.givenUp.empty());
        ASSERT_EQ(huge.trajectory, complete.trajectory);
        ASSERT_EQ(huge.failedMoves, complete.failedMoves);
        ASSERT_EQ(huge.unreachable, complete.unreachable);
        ASSERT_TRUE(complete.givenUp.empty());
        ASSERT_EQ(complete.cleaningMoves, lastFirstVisit(complete.trajectory));
        // The complete run covers the oracle's reachable set exactly.
        std::uint64_t reachable = 0;
        for (char r : c.reach) reachable += r ? 1 : 0;
        ASSERT_EQ(complete.covered, reachable);
    });
}

// SearchOptions::provingBudget: the complete run cut short more than B moves after its last new cell,
// every group left given up, nothing claimed unreachable.
TEST_P(BoundedProofOracle, AProvingBudgetCutsTheCompleteRunShort) {
    const Algorithm alg = GetParam();
    const std::vector<Case> cases = makeCases(0xFACE + static_cast<int>(alg));
    std::atomic<std::uint64_t> cut{0};
    testing::forEachCase(cases.size(), [&](std::size_t i) {
        const Case& c = cases[i];
        const SearchResult complete = cover(alg, c, options(std::nullopt, MarkingKind::Incremental));
        for (std::uint64_t budget : {0, 1, 3, 10, 40}) {
            SearchOptions o = options(std::nullopt, MarkingKind::Incremental);
            o.provingBudget = budget;
            const SearchResult r = cover(alg, c, o);
            ASSERT_FALSE(r.stopped);
            ASSERT_LE(r.trajectory.size(), complete.trajectory.size());
            ASSERT_TRUE(std::equal(r.trajectory.begin(), r.trajectory.end(), complete.trajectory.begin()));
            ASSERT_EQ(r.cleaningMoves, lastFirstVisit(r.trajectory));
            if (r.givenUp.empty()) {  // not cut: the complete run
                ASSERT_EQ(r.trajectory, complete.trajectory);
                ASSERT_EQ(r.unreachable, complete.unreachable);
                ASSERT_LE(complete.moves - complete.cleaningMoves, budget + (alg == Algorithm::Osp ? 0 : r.moves));
                continue;
            }
            cut.fetch_add(1);
            ASSERT_FALSE(r.unreachable);
            ASSERT_GT(r.moves - r.cleaningMoves, budget);
            if (alg == Algorithm::Osp) ASSERT_EQ(r.moves - r.cleaningMoves, budget + 1);
            // Every cell is visited or given up, each exactly once.
            const std::set<VertexId> visited(r.trajectory.begin(), r.trajectory.end());
            const std::set<VertexId> given(r.givenUp.begin(), r.givenUp.end());
            ASSERT_EQ(given.size(), r.givenUp.size());
            for (VertexId v = 0; v < c.grid.idBound(); ++v) ASSERT_NE(visited.count(v), given.count(v)) << v;
        }
    });
    EXPECT_GT(cut.load(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Agents, BoundedProofOracle,
                         ::testing::Values(Algorithm::Osp, Algorithm::Pdfs, Algorithm::PdfsForget),
                         [](const auto& info) {
                             return info.param == Algorithm::PdfsForget ? std::string("pdfs_forget")
                                                                        : std::string(toString(info.param));
                         });

// Find-goal ignores the bound: nothing is given up and the run is the one without it.
TEST(BoundedProof, FindGoalIgnoresTheBound) {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 50; ++i) {
        const GridGraph g = testing::randomGrid({12, 12, 0.25, 0.15}, rng);
        if (!testing::hasFreeCell(g)) continue;
        const VertexId s = testing::randomFreeCell(g, rng), t = testing::randomFreeCell(g, rng);
        for (Algorithm alg : {Algorithm::Osp, Algorithm::Pdfs}) {
            GoalSet a, b;
            a.addGoal(t);
            b.addGoal(t);
            GridSensor s1(g), s2(g);
            SearchOptions bounded;
            bounded.detourBudget = 0;
            const SearchResult with = runSearch(alg, g, s1, Problem::findGoal(s, std::move(a)), bounded);
            const SearchResult without = runSearch(alg, g, s2, Problem::findGoal(s, std::move(b)));
            EXPECT_TRUE(with.givenUp.empty());
            EXPECT_EQ(with.trajectory, without.trajectory);
            EXPECT_EQ(with.reached, without.reached);
        }
    }
}

}  // namespace
}  // namespace sensorplan
