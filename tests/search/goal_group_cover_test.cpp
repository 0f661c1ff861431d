// Cover-goal with goal groups of several vertices scattered over the grid (an arm's task cell is
// every lattice vertex that maps onto it): reaching one member retires the whole group, so goals
// lose their mark of zero far from the agent. Every mark read of the lazy markers is compared with
// a from-scratch BFS (CheckedMarker: the vertex and the mark), and every marking makes scratch's
// moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "common/GridFixtures.h"
#include "common/ParallelCases.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {
namespace {

struct Case {
    GridGraph grid;
    VertexId start;
    std::vector<std::vector<VertexId>> groups;  // every free cell in exactly one group
};

/// Free cells shuffled and cut into groups of 1..maxGroup members: members of one group lie
/// anywhere on the grid.
std::vector<Case> makeCases(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<Case> cases;
    for (int n : {4, 7, 10})
        for (double blocked : {0.0, 0.2})
            for (double cut : {0.0, 0.15, 0.3})
                for (int maxGroup : {2, 4})
                    for (int i = 0; i < 10; ++i) {
                        GridGraph g = testing::randomGrid({n, n, blocked, cut}, rng);
                        if (!testing::hasFreeCell(g)) continue;
                        const VertexId s = testing::randomFreeCell(g, rng);
                        std::vector<VertexId> free;
                        for (VertexId v = 0; v < g.idBound(); ++v)
                            if (!g.blocked(v)) free.push_back(v);
                        std::shuffle(free.begin(), free.end(), rng);
                        std::vector<std::vector<VertexId>> groups;
                        std::uniform_int_distribution<int> size(1, maxGroup);
                        for (std::size_t k = 0; k < free.size();) {
                            const std::size_t take = std::min<std::size_t>(size(rng), free.size() - k);
                            groups.emplace_back(free.begin() + static_cast<std::ptrdiff_t>(k),
                                                free.begin() + static_cast<std::ptrdiff_t>(k + take));
                            std::sort(groups.back().begin(), groups.back().end());
                            k += take;
                        }
                        cases.push_back({std::move(g), s, std::move(groups)});
                    }
    return cases;
}

SearchResult cover(Algorithm alg, const Case& c, MarkingKind marking, std::uint64_t& steps) {
    SearchOptions o;
    o.marking = marking;
    o.checkMarks = marking != MarkingKind::Scratch;  // every read against a fresh BFS
    o.logAttempts = true;
    o.adaptiveFallbackFloor = 16;  // small grids see adaptive's switch to the wavefront
    o.adaptiveFallbackPerVertex = 2;
    o.shouldStop = [&steps] { return ++steps > 200000; };
    GridSensor sensor(c.grid);
    return runSearch(alg, c.grid, sensor, Problem::coverGoal(c.start, GoalSet::fromGroups(c.groups)), o);
}

class GoalGroupCover : public ::testing::TestWithParam<Algorithm> {};

TEST_P(GoalGroupCover, EveryReadExactAndEveryMarkingMakesScratchsMoves) {
    const Algorithm alg = GetParam();
    const std::vector<Case> cases = makeCases(0x6A0u + static_cast<unsigned>(alg));
    ASSERT_GT(cases.size(), 300u);
    testing::forEachCase(cases.size(), [&](std::size_t i) {
        const Case& c = cases[i];
        std::uint64_t steps = 0;
        const SearchResult scratch = cover(alg, c, MarkingKind::Scratch, steps);
        ASSERT_FALSE(scratch.stopped);
        // Every group with a member the agent can reach is retired: some member was visited.
        const std::vector<char> reach = testing::reachableSet(c.grid, c.start);
        const std::set<VertexId> visited(scratch.trajectory.begin(), scratch.trajectory.end());
        for (const auto& g : c.groups) {
            const bool reachable = std::any_of(g.begin(), g.end(), [&](VertexId v) { return reach[v] != 0; });
            const bool reached = std::any_of(g.begin(), g.end(), [&](VertexId v) { return visited.count(v) > 0; });
            ASSERT_EQ(reached, reachable) << "case " << i << ": a group reached exactly when the oracle reaches it";
        }
        for (MarkingKind marking : {MarkingKind::Incremental, MarkingKind::Focused, MarkingKind::Adaptive}) {
            steps = 0;
            SearchResult r;
            try {
                r = cover(alg, c, marking, steps);
            } catch (const std::logic_error& e) {
                FAIL() << "case " << i << " " << toString(alg) << " marking " << static_cast<int>(marking) << ": "
                       << e.what();
            }
            ASSERT_FALSE(r.stopped);
            ASSERT_EQ(r.trajectory, scratch.trajectory) << "case " << i << " marking " << static_cast<int>(marking);
            ASSERT_EQ(r.failedMoves, scratch.failedMoves);
        }
    });
}

INSTANTIATE_TEST_SUITE_P(Agents, GoalGroupCover,
                         ::testing::Values(Algorithm::Osp, Algorithm::Pdfs, Algorithm::PdfsForget),
                         [](const auto& param_info) {
                             return std::string(toString(param_info.param)) == "pdfs-forget"
                                        ? std::string("pdfs_forget")
                                        : std::string(toString(param_info.param));
                         });

}  // namespace
}  // namespace sensorplan
