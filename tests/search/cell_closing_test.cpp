// Cell-closing coverage (thesis ch. 3.3): oracle runs on random and exhaustively enumerated grids
// with blocked cells (the thesis's assumption), a measurement with cut edges (where the assumption
// is false), the empty grid of fig. 3-3, and a hand-traced run checking each closing and the
// unexplored-door counter step by step.
#include <gtest/gtest.h>

#include "common/GridFixtures.h"
#include "common/ParallelCases.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/CellClosingCoverage.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {
namespace {

constexpr Preference kPreferences[] = {Preference::RightFrontLeftBack, Preference::NorthSouthWestEast,
                                       Preference::Random};

// --- oracle and grid generator -----------------------------------------------------------

/// The shared oracle: cells reachable from @p start over passable edges (plain BFS on the true grid).
std::vector<char> reachable(const GridGraph& g, VertexId start) {
    return testing::reachableSet(g, start);
}

/// A random grid with a free start cell: cells blocked with probability @p blocked, edges cut with
/// probability @p cut.
struct RandomCase {
    GridGraph grid;
    VertexId start;
};

RandomCase randomCase(std::mt19937_64& rng, int minSide, int maxSide, double maxBlocked, double cut) {
    std::uniform_int_distribution<int> side(minSide, maxSide);
    const int w = side(rng), h = side(rng);
    const double density = std::uniform_real_distribution<double>(0.0, maxBlocked)(rng);
    GridGraph g(w, h);
    std::bernoulli_distribution block(density), cutEdge(cut);
    for (VertexId v = 0; v < g.idBound(); ++v)
        if (block(rng)) g.setBlocked(v);
    if (cut > 0.0)
        for (VertexId v = 0; v < g.idBound(); ++v) {
            if (g.x(v) + 1 < w && cutEdge(rng)) g.cutEdge(v, v + 1);
            if (g.y(v) + 1 < h && cutEdge(rng)) g.cutEdge(v, v + w);
        }
    std::vector<VertexId> free;
    for (VertexId v = 0; v < g.idBound(); ++v)
        if (!g.blocked(v)) free.push_back(v);
    if (free.empty()) {
        g.setBlocked(0, false);
        free.push_back(0);
    }
    const VertexId start = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
    return {std::move(g), start};
}

GridGraph gridFromRows(const std::vector<std::string>& rows) {
    GridGraph g(static_cast<int>(rows.front().size()), static_cast<int>(rows.size()));
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x)
            if (rows[y][x] == '#') g.setBlocked(g.id(x, y));
    return g;
}

/// Number of adjacent (visited, unknown) pairs: what the door counter must equal.
std::int64_t visitedUnknownPairs(const GridGraph& g, const CellClosingView& view) {
    auto unknown = [&](VertexId v) { return view.visits(v) == 0 && !view.unreachable(v); };
    std::int64_t pairs = 0;
    std::vector<VertexId> nbrs;
    for (VertexId v = 0; v < g.idBound(); ++v) {
        if (view.visits(v) == 0) continue;
        g.neighbors(v, nbrs);
        for (VertexId w : nbrs) pairs += unknown(w) ? 1 : 0;
    }
    return pairs;
}

bool adjacent(const GridGraph& g, VertexId u, VertexId v) {
    return std::abs(g.x(u) - g.x(v)) + std::abs(g.y(u) - g.y(v)) == 1;
}

/// Runs cell closing with attempts logged and checks what holds on any grid (cut edges too): every
/// attempt agrees with the truth, the trajectory is a walk of successful moves, only reachable
/// cells are visited, the counts add up. With @p checkInvariant the door counter is compared with
/// the (visited, unknown) pairs after every attempt, and closed cells are checked to be visited
/// and never occupied.
CellClosingResult checkedRun(const GridGraph& g, VertexId start, CellClosingOptions options, bool checkInvariant) {
    options.logAttempts = true;
    std::uint64_t invariantFailures = 0, closedOccupied = 0, closedUnvisited = 0, observed = 0;
    if (checkInvariant)
        options.observer = [&](const CellClosingView& view) {
            ++observed;
            if (view.unexploredDoors() != visitedUnknownPairs(g, view)) ++invariantFailures;
            if (view.closed(view.current()) || view.unreachable(view.current())) ++closedOccupied;
            for (VertexId v = 0; v < g.idBound(); ++v)
                if (view.closed(v) && view.visits(v) == 0) ++closedUnvisited;
        };
    GridSensor sensor(g);
    const auto t0 = std::chrono::steady_clock::now();
    CellClosingResult r = runCellClosing(g, sensor, start, options);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const std::vector<char> reach = reachable(g, start);
    EXPECT_EQ(r.attempts.size(), r.moves + r.failedMoves);
    EXPECT_EQ(r.trajectory.size(), r.moves + 1);
    EXPECT_FALSE(r.trajectory.empty());
    if (r.trajectory.empty()) return r;
    EXPECT_EQ(r.trajectory.front(), start);
    std::size_t at = 0;  // index in the trajectory of the robot's cell
    bool walkOk = true, truthOk = true;
    for (const Attempt& a : r.attempts) {
        truthOk = truthOk && a.ok == g.passable(a.from, a.to) && adjacent(g, a.from, a.to);
        walkOk = walkOk && a.from == r.trajectory[at];
        if (a.ok) {
            ++at;
            walkOk = walkOk && at < r.trajectory.size() && r.trajectory[at] == a.to;
        }
    }
    EXPECT_TRUE(truthOk) << "an attempt disagrees with the true grid";
    EXPECT_TRUE(walkOk) << "the trajectory is not the walk of the successful attempts";
    std::set<VertexId> visited(r.trajectory.begin(), r.trajectory.end());
    EXPECT_EQ(r.covered, visited.size());
    for (VertexId v : visited) EXPECT_TRUE(reach[v]) << g.describe(v) << " visited but not reachable";
    EXPECT_LE(r.closedCells, r.covered);
    // Computation only (sensing excluded, not clamped): within the run's own wall time.
    EXPECT_GE(r.planSeconds, 0.0);
    EXPECT_LE(r.planSeconds, elapsed);
    // The counter is checked before anything else, so it is zero exactly when the run says so.
    EXPECT_EQ(r.unexploredDoors == 0, r.stop == CellClosingStop::DoorsExhausted);
    EXPECT_GE(r.unexploredDoors, 0);
    if (checkInvariant) {
        EXPECT_EQ(observed, r.attempts.size() + 1);
        EXPECT_EQ(invariantFailures, 0u) << "door counter != number of (visited, unknown) pairs";
        EXPECT_EQ(closedOccupied, 0u) << "the robot stood on a closed or unreachable cell";
        EXPECT_EQ(closedUnvisited, 0u) << "an unvisited cell was closed";
    }
    return r;
}

std::uint64_t countReachable(const GridGraph& g, VertexId start) {
    const std::vector<char> reach = reachable(g, start);
    return static_cast<std::uint64_t>(std::count(reach.begin(), reach.end(), 1));
}

// --- oracle: blocked cells only (the thesis's assumption) --------------------------------------

GTEST_TEST(CellClosing, CoversExactlyTheReachableCellsOnRandomGrids) {
    for (Preference p : kPreferences) {
        std::mt19937_64 rng(20240 + static_cast<int>(p));
        const int kGrids = 1500;
        std::vector<RandomCase> cases;
        for (int i = 0; i < kGrids; ++i) cases.push_back(randomCase(rng, 5, 30, 0.4, 0.0));
        std::atomic<int> complete{0};
        testing::forEachCase(cases.size(), [&](std::size_t k) {
            const int i = static_cast<int>(k);
            const RandomCase& c = cases[k];
            CellClosingOptions options;
            options.preference = p;
            options.seed = static_cast<std::uint64_t>(i);
            const CellClosingResult r = checkedRun(c.grid, c.start, options, /*checkInvariant=*/i % 10 == 0);
            const std::vector<char> reach = reachable(c.grid, c.start);
            const std::set<VertexId> visited(r.trajectory.begin(), r.trajectory.end());
            std::set<VertexId> expected;
            for (VertexId v = 0; v < c.grid.idBound(); ++v)
                if (reach[v]) expected.insert(v);
            EXPECT_EQ(r.stop, CellClosingStop::DoorsExhausted) << toString(p) << " grid " << i;
            EXPECT_EQ(r.unexploredDoors, 0);
            EXPECT_FALSE(r.stopped);
            // Under the cell-obstacle assumption every failed move finds a new unreachable cell.
            EXPECT_EQ(r.unreachableCells, r.failedMoves);
            if (visited == expected) ++complete;
        });
        EXPECT_EQ(complete.load(), kGrids) << toString(p) << ": some reachable cells were left unvisited";
    }
}

GTEST_TEST(CellClosing, DoorCounterEqualsVisitedUnknownPairsAfterEveryAttempt) {
    for (Preference p : kPreferences) {
        std::mt19937_64 rng(77 + static_cast<int>(p));
        for (int i = 0; i < 150; ++i) {
            const RandomCase c = randomCase(rng, 3, 14, 0.5, 0.0);
            CellClosingOptions options;
            options.preference = p;
            options.seed = static_cast<std::uint64_t>(i);
            const CellClosingResult r = checkedRun(c.grid, c.start, options, /*checkInvariant=*/true);
            EXPECT_EQ(r.covered, countReachable(c.grid, c.start));
        }
    }
}

// Every 4 x 4 blocked-cell pattern, every free start, both deterministic schemes: closing never
// stops complete coverage there. (Offline, the same held for every 5 x 4 pattern and start under
// all three schemes: 31,457,280 runs.)
GTEST_TEST(CellClosing, ExhaustiveFourByFourNeverLeavesAReachableCell) {
    const int w = 4, h = 4;
    std::atomic<std::uint64_t> runs{0}, incomplete{0}, notDone{0};
    testing::forEachCase(std::size_t{1} << (w * h), [&](std::size_t mask) {
        GridGraph g(w, h);
        for (int i = 0; i < w * h; ++i)
            if ((mask >> i) & 1u) g.setBlocked(static_cast<VertexId>(i));
        for (VertexId s = 0; s < g.idBound(); ++s) {
            if (g.blocked(s)) continue;
            const std::uint64_t n = countReachable(g, s);
            for (Preference p : {Preference::RightFrontLeftBack, Preference::NorthSouthWestEast}) {
                GridSensor sensor(g);
                CellClosingOptions options;
                options.preference = p;
                const CellClosingResult r = runCellClosing(g, sensor, s, options);
                ++runs;
                incomplete += r.covered != n ? 1 : 0;
                notDone += r.stop != CellClosingStop::DoorsExhausted ? 1 : 0;
            }
        }
    });
    EXPECT_EQ(runs.load(), 2u * 16u * (1u << 15));  // each cell is free in half the patterns
    EXPECT_EQ(incomplete.load(), 0u);
    EXPECT_EQ(notDone.load(), 0u);
}

GTEST_TEST(CellClosing, ClosingMakesFewerMovesThanPlainLeastVisited) {
    // The thesis's point of closing (ch. 3.3: "to improve efficiency"), on the same random grids.
    std::mt19937_64 rng(5);
    std::uint64_t withClosing = 0, without = 0;
    for (int i = 0; i < 300; ++i) {
        const RandomCase c = randomCase(rng, 5, 30, 0.4, 0.0);
        GridSensor sensor(c.grid);
        CellClosingOptions options;
        const CellClosingResult a = runCellClosing(c.grid, sensor, c.start, options);
        options.closeCells = false;
        const CellClosingResult b = runCellClosing(c.grid, sensor, c.start, options);
        EXPECT_EQ(b.closedCells, 0u);
        EXPECT_EQ(a.covered, b.covered);
        withClosing += a.moves;
        without += b.moves;
    }
    EXPECT_LT(withClosing, without);
}

// --- cut edges: the one-failure assumption is false ---------------------------------------------

// Smallest case: 2 x 2, start (0, 0), the edge (0, 0)-(1, 0) cut. The first try (east, r-f-l-b)
// fails, so (1, 0) is taken as unreachable although it is reachable round the other way; the
// counter still reaches 0, so the run claims complete coverage with 3 of 4 cells.
GTEST_TEST(CellClosingCutEdges, OneFailureHidesAReachableCell) {
    GridGraph g(2, 2);
    g.cutEdge(g.id(0, 0), g.id(1, 0));
    const CellClosingResult r = checkedRun(g, g.id(0, 0), {}, true);
    EXPECT_EQ(countReachable(g, g.id(0, 0)), 4u);
    EXPECT_EQ(r.stop, CellClosingStop::DoorsExhausted);
    EXPECT_EQ(r.unexploredDoors, 0);
    EXPECT_EQ(r.covered, 3u);
    EXPECT_EQ(r.failedMoves, 1u);
    ASSERT_FALSE(r.attempts.empty());
    EXPECT_EQ(r.attempts.front().to, g.id(1, 0));
    EXPECT_FALSE(r.attempts.front().ok);
}

// 3 x 2, start (1, 1), edges (0, 0)-(1, 0) and (1, 0)-(1, 1) cut. Path (1,1) (2,1) (2,0) (1,0);
// entering (1, 0) closes (2, 0) by criterion 2 (N, E off the grid, SW corner (1, 1) visited). Then
// (0, 0) and (1, 1) fail, the visited (1, 1) too becomes unreachable, and (1, 0) has no candidate
// left: (0, 0) and (0, 1) are never visited. Without closing the robot would wander between
// (1, 0), (2, 0), (2, 1) forever with the counter at 1: the Trapped safeguard ends that run.
GTEST_TEST(CellClosingCutEdges, ClosingPlusFalseAssumptionLeavesNoCandidate) {
    GridGraph g(3, 2);
    g.cutEdge(g.id(0, 0), g.id(1, 0));
    g.cutEdge(g.id(1, 0), g.id(1, 1));
    const VertexId start = g.id(1, 1);
    const CellClosingResult r = checkedRun(g, start, {}, true);
    EXPECT_EQ(countReachable(g, start), 6u);
    EXPECT_EQ(r.stop, CellClosingStop::NoCandidate);
    EXPECT_EQ(r.covered, 4u);
    EXPECT_EQ(r.closedCells, 2u);
    EXPECT_EQ(r.unreachableCells, 2u);
    EXPECT_EQ(r.unexploredDoors, 1);
    EXPECT_EQ(r.trajectory.back(), g.id(1, 0));

    CellClosingOptions plain;
    plain.closeCells = false;
    const CellClosingResult t = checkedRun(g, start, plain, true);
    EXPECT_EQ(t.stop, CellClosingStop::Trapped);
    EXPECT_EQ(t.covered, 4u);
    EXPECT_EQ(t.unexploredDoors, 1);
    EXPECT_LT(t.moves, 100u);
}

GTEST_TEST(CellClosingCutEdges, MeasuredOnRandomGrids) {
    // What holds with cut edges: every run ends, agrees with the truth, visits only reachable
    // cells and keeps the counter invariant. What does not: complete coverage. The rates are
    // recorded (and printed) rather than asserted beyond "it happens".
    for (Preference p : kPreferences) {
        std::mt19937_64 rng(99 + static_cast<int>(p));
        const int kGrids = 400;
        int incomplete = 0, falseComplete = 0, noCandidate = 0, trapped = 0;
        double missed = 0.0;
        for (int i = 0; i < kGrids; ++i) {
            const RandomCase c = randomCase(rng, 5, 30, 0.4, 0.02);
            CellClosingOptions options;
            options.preference = p;
            options.seed = static_cast<std::uint64_t>(i);
            const CellClosingResult r = checkedRun(c.grid, c.start, options, i % 20 == 0);
            const std::uint64_t n = countReachable(c.grid, c.start);
            EXPECT_LE(r.covered, n);
            EXPECT_NE(r.stop, CellClosingStop::Interrupted);
            if (r.covered < n) {
                ++incomplete;
                falseComplete += r.stop == CellClosingStop::DoorsExhausted ? 1 : 0;
                missed += static_cast<double>(n - r.covered) / static_cast<double>(n);
            }
            noCandidate += r.stop == CellClosingStop::NoCandidate ? 1 : 0;
            trapped += r.stop == CellClosingStop::Trapped ? 1 : 0;
        }
        const std::string name = std::string("cut2pct_") + toString(p);
        ::testing::Test::RecordProperty(name + "_incomplete", incomplete);
        ::testing::Test::RecordProperty(name + "_false_complete", falseComplete);
        ::testing::Test::RecordProperty(name + "_no_candidate", noCandidate);
        ::testing::Test::RecordProperty(name + "_trapped", trapped);
        std::cout << "[cut edges 2%, " << toString(p) << "] of " << kGrids << " grids: incomplete " << incomplete
                  << " (counter 0 anyway: " << falseComplete << "), no candidate " << noCandidate << ", trapped "
                  << trapped << ", mean share of reachable cells missed " << missed / kGrids << "\n";
        EXPECT_GT(incomplete, 0) << "cut edges were expected to break the one-failure assumption";
    }
}

// --- empty grid (fig. 3-3) ------------------------------------------------------------------------

GTEST_TEST(CellClosingEmpty, EveryStartCoversEveryCell) {
    for (Preference p : {Preference::RightFrontLeftBack, Preference::NorthSouthWestEast}) {
        std::uint64_t movesWith = 0, movesWithout = 0;
        for (int w = 1; w <= 10; ++w)
            for (int h = 1; h <= 10; ++h) {
                GridGraph g(w, h);
                GridSensor sensor(g);
                for (VertexId s = 0; s < g.idBound(); ++s) {
                    CellClosingOptions options;
                    options.preference = p;
                    const CellClosingResult r = runCellClosing(g, sensor, s, options);
                    EXPECT_EQ(r.stop, CellClosingStop::DoorsExhausted);
                    EXPECT_EQ(r.covered, g.idBound());
                    EXPECT_EQ(r.failedMoves, 0u);  // off-grid cells are dropped, never tried
                    // Revisits stay modest: at most one extra move per cell.
                    EXPECT_LE(r.moves, 2 * g.idBound()) << w << "x" << h << " from " << g.describe(s);
                    movesWith += r.moves;
                    options.closeCells = false;
                    movesWithout += runCellClosing(g, sensor, s, options).moves;
                }
            }
        EXPECT_LT(movesWith, movesWithout) << toString(p);
    }
}

GTEST_TEST(CellClosingEmpty, CornerStartSpiralsWithoutRevisits) {
    // r-f-l-b from a corner walks the boundary inwards: every cell once, and every cell but the
    // last one closed (as fig. 3-4's caption says of the obstacle run).
    for (int n : {3, 5, 8, 12}) {
        GridGraph g(n, n);
        GridSensor sensor(g);
        for (VertexId corner : {g.id(0, 0), g.id(n - 1, 0), g.id(0, n - 1), g.id(n - 1, n - 1)}) {
            const CellClosingResult r = runCellClosing(g, sensor, corner);
            EXPECT_EQ(r.moves, g.idBound() - 1) << n << " from " << g.describe(corner);
            EXPECT_EQ(r.covered, g.idBound());
            EXPECT_EQ(r.closedCells, g.idBound() - 1);
        }
    }
}

GTEST_TEST(CellClosingEmpty, InteriorStartNeedsRevisitsButFinishes) {
    // From an interior cell the spiral must come back through visited cells; closing is what lets
    // it find the way out quickly (the cells a and b of fig. 3-3).
    GridGraph g(8, 8);
    GridSensor sensor(g);
    const CellClosingResult r = runCellClosing(g, sensor, g.id(3, 4));
    EXPECT_EQ(r.covered, 64u);
    EXPECT_GT(r.moves, 63u);
    EXPECT_LE(r.moves, 2u * 64u);
    CellClosingOptions plain;
    plain.closeCells = false;
    EXPECT_LE(r.moves, runCellClosing(g, sensor, g.id(3, 4), plain).moves);
}

// --- hand-traced run ------------------------------------------------------------------------------

struct Snapshot {
    VertexId current;
    std::int64_t doors;
    std::vector<VertexId> closed;
};

std::vector<Snapshot> trace(const GridGraph& g, VertexId start, CellClosingOptions options,
                            CellClosingResult* result = nullptr) {
    std::vector<Snapshot> snaps;
    options.logAttempts = true;
    options.observer = [&](const CellClosingView& view) {
        Snapshot s{view.current(), view.unexploredDoors(), {}};
        for (VertexId v = 0; v < g.idBound(); ++v)
            if (view.closed(v)) s.closed.push_back(v);
        snaps.push_back(s);
    };
    GridSensor sensor(g);
    CellClosingResult r = runCellClosing(g, sensor, start, options);
    if (result) *result = r;
    return snaps;
}

// Grid 3 x 2, (2, 0) blocked, start (0, 0), r-f-l-b, initial heading north:
//     S . #
//     . . .
// 0 start (0,0): doors = 2 (E, S in the grid)
// 1 E  -> (1,0): +1 (2,0) +1 (1,1) -1 (0,0) = 3
// 2 S  -> (1,1): -1 (1,0) +1 (2,1) +1 (0,1) = 4; (b) corner (0,0): N, W off, SE (1,1) visited -> closed (crit. 2)
// 3 W  -> (0,1): -1 (0,0) -1 (1,1) = 2
// 4 E  -> (1,1) (the only candidate); (a) (0,1): N closed, W, S off -> closed (crit. 1)
// 5 E  -> (2,1): +1 (2,0) -1 (1,1) = 2; (b) corner (1,0): N off, W closed, SE = current (2,1)
//         -> closed (crit. 2); (c) (1,1): N, W closed, S off -> closed (crit. 1, possible only after (b))
// 6 N  -> (2,0) fails: rule 2, -1 (1,0) -1 (2,1) = 0: done.
GTEST_TEST(CellClosingHandTrace, DoorCounterAndEachClosing) {
    const GridGraph g = gridFromRows({"..#", "..."});
    auto id = [&](int x, int y) { return g.id(x, y); };
    CellClosingResult r;
    const std::vector<Snapshot> s = trace(g, id(0, 0), {}, &r);

    ASSERT_EQ(s.size(), 7u);
    const std::vector<VertexId> where = {id(0, 0), id(1, 0), id(1, 1), id(0, 1), id(1, 1), id(2, 1), id(2, 1)};
    const std::vector<std::int64_t> doors = {2, 3, 4, 2, 2, 2, 0};
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(s[i].current, where[i]) << "step " << i;
        EXPECT_EQ(s[i].doors, doors[i]) << "step " << i;
    }
    EXPECT_TRUE(s[1].closed.empty());
    EXPECT_EQ(s[2].closed, (std::vector<VertexId>{id(0, 0)}));
    EXPECT_EQ(s[3].closed, (std::vector<VertexId>{id(0, 0)}));
    EXPECT_EQ(s[4].closed, (std::vector<VertexId>{id(0, 0), id(0, 1)}));
    EXPECT_EQ(s[5].closed, (std::vector<VertexId>{id(0, 0), id(1, 0), id(0, 1), id(1, 1)}));

    EXPECT_EQ(r.stop, CellClosingStop::DoorsExhausted);
    EXPECT_EQ(r.moves, 5u);
    EXPECT_EQ(r.failedMoves, 1u);
    EXPECT_EQ(r.covered, 5u);
    EXPECT_EQ(r.closedCells, 4u);
    EXPECT_EQ(r.unreachableCells, 1u);
    EXPECT_EQ(r.unexploredDoors, 0);
    EXPECT_EQ(r.trajectory, (std::vector<VertexId>{id(0, 0), id(1, 0), id(1, 1), id(0, 1), id(1, 1), id(2, 1)}));
    ASSERT_EQ(r.attempts.size(), 6u);
    EXPECT_EQ(r.attempts.back().from, id(2, 1));
    EXPECT_EQ(r.attempts.back().to, id(2, 0));
    EXPECT_FALSE(r.attempts.back().ok);
}

// A dead-end corridor, hand-traced (r-f-l-b, start (1, 0), heading north):
//     . S .
//     # . #
//     # . #
//     # . #
// Each dead end closes by criterion 1 as soon as the robot has discovered its walls and stepped
// out: (2, 0) and (0, 0) (grid edges + one obstacle), then the corridor cells behind the robot,
// and finally the corridor's bottom (1, 3), whose two side walls are discovered obstacles.
GTEST_TEST(CellClosingHandTrace, DeadEndsCloseByCriterionOne) {
    const GridGraph g = gridFromRows({"...", "#.#", "#.#", "#.#"});
    auto id = [&](int x, int y) { return g.id(x, y); };
    CellClosingResult r;
    const std::vector<Snapshot> s = trace(g, id(1, 0), {}, &r);

    struct Step {
        VertexId to;
        bool ok;
        std::int64_t doors;
        std::vector<VertexId> closed;
    };
    const std::vector<Step> expected = {
        {id(2, 0), true, 3, {}},
        {id(2, 1), false, 2, {}},         // rule 2
        {id(1, 0), true, 2, {id(2, 0)}},  // N, E off, S unreachable
        {id(0, 0), true, 2, {id(2, 0)}},
        {id(0, 1), false, 1, {id(2, 0)}},
        {id(1, 0), true, 1, {id(0, 0), id(2, 0)}},                      // N, W off, S unreachable
        {id(1, 1), true, 1, {id(0, 0), id(1, 0), id(2, 0)}},            // N off, E, W closed
        {id(1, 2), true, 3, {id(0, 0), id(1, 0), id(2, 0), id(1, 1)}},  // N closed, E, W unreachable
        {id(0, 2), false, 2, {id(0, 0), id(1, 0), id(2, 0), id(1, 1)}},
        {id(1, 3), true, 3, {id(0, 0), id(1, 0), id(2, 0), id(1, 1)}},
        {id(0, 3), false, 2, {id(0, 0), id(1, 0), id(2, 0), id(1, 1)}},
        {id(2, 3), false, 1, {id(0, 0), id(1, 0), id(2, 0), id(1, 1)}},
        {id(1, 2), true, 1, {id(0, 0), id(1, 0), id(2, 0), id(1, 1), id(1, 3)}},  // E, W unreachable, S off
        {id(2, 2), false, 0, {id(0, 0), id(1, 0), id(2, 0), id(1, 1), id(1, 3)}},
    };
    ASSERT_EQ(r.attempts.size(), expected.size());
    ASSERT_EQ(s.size(), expected.size() + 1);
    EXPECT_EQ(s[0].doors, 3);  // the start's in-grid neighbours
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(r.attempts[i].to, expected[i].to) << "attempt " << i;
        EXPECT_EQ(r.attempts[i].ok, expected[i].ok) << "attempt " << i;
        EXPECT_EQ(s[i + 1].doors, expected[i].doors) << "after attempt " << i;
        std::vector<VertexId> closed = expected[i].closed;
        std::sort(closed.begin(), closed.end());
        EXPECT_EQ(s[i + 1].closed, closed) << "after attempt " << i;
    }
    EXPECT_EQ(r.stop, CellClosingStop::DoorsExhausted);
    EXPECT_EQ(r.covered, 6u);
    EXPECT_EQ(r.moves, 8u);
    EXPECT_EQ(r.failedMoves, 6u);
    EXPECT_EQ(r.closedCells, 5u);
    EXPECT_EQ(std::count(r.trajectory.begin(), r.trajectory.end(), id(1, 3)), 1);
}

// --- options, small cases and bad input -----------------------------------------------------------

GTEST_TEST(CellClosing, SingleCellGridEndsAtOnce) {
    GridGraph g(1, 1);
    GridSensor sensor(g);
    const CellClosingResult r = runCellClosing(g, sensor, 0);
    EXPECT_EQ(r.stop, CellClosingStop::DoorsExhausted);
    EXPECT_EQ(r.moves + r.failedMoves, 0u);
    EXPECT_EQ(r.covered, 1u);
    EXPECT_EQ(r.trajectory, std::vector<VertexId>{0});
}

GTEST_TEST(CellClosing, WalledInStartEndsAfterItsFailures) {
    const GridGraph g = gridFromRows({"###", "#.#", "###"});
    GridSensor sensor(g);
    const CellClosingResult r = runCellClosing(g, sensor, g.id(1, 1));
    EXPECT_EQ(r.stop, CellClosingStop::DoorsExhausted);
    EXPECT_EQ(r.failedMoves, 4u);
    EXPECT_EQ(r.unreachableCells, 4u);
    EXPECT_EQ(r.moves, 0u);
    EXPECT_EQ(r.covered, 1u);
}

GTEST_TEST(CellClosing, ShouldStopInterrupts) {
    GridGraph g(12, 12);
    GridSensor sensor(g);
    int polls = 0;
    CellClosingOptions options;
    options.shouldStop = [&] { return ++polls > 10; };
    SearchProgress progress;
    options.progress = &progress;
    const CellClosingResult r = runCellClosing(g, sensor, g.id(5, 5), options);
    EXPECT_TRUE(r.stopped);
    EXPECT_EQ(r.stop, CellClosingStop::Interrupted);
    EXPECT_EQ(r.moves + r.failedMoves, 10u);
    EXPECT_GT(r.unexploredDoors, 0);
    EXPECT_EQ(progress.moves.load(), r.moves);
    EXPECT_EQ(progress.failedMoves.load(), r.failedMoves);
}

GTEST_TEST(CellClosing, AttemptsAreLoggedOnlyOnRequest) {
    const GridGraph g = gridFromRows({".#..", "....", "..#."});
    GridSensor sensor(g);
    CellClosingOptions options;
    EXPECT_TRUE(runCellClosing(g, sensor, 0, options).attempts.empty());
    options.logAttempts = true;
    const CellClosingResult r = runCellClosing(g, sensor, 0, options);
    EXPECT_EQ(r.attempts.size(), r.attemptCount());
    EXPECT_GT(r.failedMoves, 0u);
}

GTEST_TEST(CellClosing, RandomPreferenceIsSeeded) {
    GridGraph g(9, 7);
    GridSensor sensor(g);
    CellClosingOptions options;
    options.preference = Preference::Random;
    options.seed = 3;
    const CellClosingResult a = runCellClosing(g, sensor, g.id(4, 3), options);
    const CellClosingResult b = runCellClosing(g, sensor, g.id(4, 3), options);
    EXPECT_EQ(a.trajectory, b.trajectory);
    int differ = 0;
    for (std::uint64_t seed = 4; seed < 14; ++seed) {
        options.seed = seed;
        differ += runCellClosing(g, sensor, g.id(4, 3), options).trajectory != a.trajectory ? 1 : 0;
    }
    EXPECT_GT(differ, 0);
}

GTEST_TEST(CellClosing, PreferenceSchemesBreakTiesDifferently) {
    // Empty 3 x 3 from the centre, nothing visited: r-f-l-b (heading north) goes east first,
    // n-s-w-e goes north.
    GridGraph g(3, 3);
    GridSensor sensor(g);
    CellClosingOptions options;
    EXPECT_EQ(runCellClosing(g, sensor, g.id(1, 1), options).trajectory.at(1), g.id(2, 1));
    options.preference = Preference::NorthSouthWestEast;
    EXPECT_EQ(runCellClosing(g, sensor, g.id(1, 1), options).trajectory.at(1), g.id(1, 0));
}

GTEST_TEST(CellClosingInput, StartOutsideTheGridThrows) {
    GridGraph g(4, 3);
    GridSensor sensor(g);
    try {
        runCellClosing(g, sensor, 12);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("12"), std::string::npos) << e.what();
    }
    EXPECT_THROW(runCellClosing(g, sensor, kNoVertex), std::invalid_argument);
}

GTEST_TEST(CellClosingInput, ParsePreference) {
    EXPECT_EQ(parsePreference("r-f-l-b").value, Preference::RightFrontLeftBack);
    EXPECT_EQ(parsePreference("rflb").value, Preference::RightFrontLeftBack);
    EXPECT_EQ(parsePreference("n-s-w-e").value, Preference::NorthSouthWestEast);
    EXPECT_EQ(parsePreference("nswe").value, Preference::NorthSouthWestEast);
    EXPECT_EQ(parsePreference("random").value, Preference::Random);
    for (Preference p : kPreferences) {
        EXPECT_EQ(parsePreference(toString(p)).value, p);
        EXPECT_TRUE(parsePreference(toString(p)).reason.empty());
    }
}

// Setup: names that are not a scheme (another order, empty, upper case, a trailing blank, dashes in
// the wrong places). Expect no value and, without a throw, a reason quoting the name and listing
// the schemes (the CLI puts `--preference "NAME": ` before it).
GTEST_TEST(CellClosingInput, ParsePreferenceRejectsUnknownNames) {
    for (const std::string bad : {"f-r-l-b", "", "RANDOM", "n-s-e-w ", "rf-lb", "-", "r-f-l-b-"}) {
        const Parsed<Preference> p = parsePreference(bad);
        EXPECT_FALSE(p.value.has_value()) << "accepted '" << bad << "'";
        EXPECT_EQ(p.reason,
                  "unknown cell-closing preference scheme '" + bad + "' (expected r-f-l-b, n-s-w-e or random)");
    }
}

GTEST_TEST(CellClosingInput, StopReasonNames) {
    EXPECT_STREQ(toString(CellClosingStop::DoorsExhausted), "doors-exhausted");
    EXPECT_STREQ(toString(CellClosingStop::NoCandidate), "no-candidate");
    EXPECT_STREQ(toString(CellClosingStop::Trapped), "trapped");
    EXPECT_STREQ(toString(CellClosingStop::Interrupted), "interrupted");
}

}  // namespace
}  // namespace sensorplan
