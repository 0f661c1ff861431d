// Layer 3, Plan (thesis ch. 3.3): the closing criteria on hand-made 3 x 3 patterns, the
// unexplored-door counter's rules 1 and 2, and the heading toward a cell with its give-up and retrace.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sensorplan/reactive/Plan.h"

namespace sensorplan {
namespace {

const TaskGrid kGrid3(3, 3, Eigen::Vector2d(0.0, 0.0), 1.0);

std::size_t cell(int x, int y) {
    return kGrid3.index(x, y);
}

/// What the observer saw after one step of the run (a copy: the view lives only in the callback).
struct Snapshot {
    std::vector<std::uint32_t> visits;
    std::vector<bool> unreachable, closed;
    std::size_t current = 0;
    std::int64_t doors = 0;
};

/// Runs Plan on the 3 x 3 grid from @p start with @p blocked cells (a move into one fails).
std::vector<Snapshot> runOn(std::size_t start, const std::set<std::size_t>& blocked, bool* doors = nullptr,
                            Preference preference = Preference::RightFrontLeftBack) {
    std::vector<Snapshot> seen;
    PlanOptions o;
    o.preference = preference;
    o.observer = [&seen](const CellClosingView& v) {
        Snapshot s;
        for (std::size_t c = 0; c < kGrid3.cellCount(); ++c) {
            s.visits.push_back(v.visits(c));
            s.unreachable.push_back(v.unreachable(c));
            s.closed.push_back(v.closed(c));
        }
        s.current = v.current();
        s.doors = v.unexploredDoors();
        seen.push_back(s);
    };
    Plan plan(kGrid3, o);
    const CellClosingResult r =
        plan.run(start, [&blocked](std::size_t, std::size_t to) { return blocked.count(to) == 0; });
    if (doors) *doors = r.stop == CellClosingStop::DoorsExhausted;
    return seen;
}

// Setup (criterion 1):   ? X ?     * = (1,1), X = (1,0), (0,1), (2,1) blocked; start below * at (1,2).
//                        X * X
//                        ? ? ?
// Expect: once * has been visited and left, * is closed (a dead end), never before it was visited;
// the run ends by the door counter.
GTEST_TEST(PlanClosing, CriterionOneClosesAVisitedDeadEnd) {
    bool doors = false;
    const std::vector<Snapshot> seen = runOn(cell(1, 2), {cell(1, 0), cell(0, 1), cell(2, 1)}, &doors);
    EXPECT_TRUE(doors);
    bool left = false;
    for (const Snapshot& s : seen) {
        if (s.visits[cell(1, 1)] == 0) {
            EXPECT_FALSE(s.closed[cell(1, 1)]);
        }
        if (s.visits[cell(1, 1)] > 0 && s.current != cell(1, 1)) left = true;
        if (left && s.current != cell(1, 1)) {
            EXPECT_TRUE(s.closed[cell(1, 1)]);
        }
    }
    EXPECT_TRUE(left);
    EXPECT_EQ(seen.back().visits[cell(1, 1)], 1u);
}

/// Barriers around the centre (1,1) of the 3 x 3 grid in a snapshot: neighbours N, E, S, W
/// unreachable or closed.
std::vector<bool> centreBarriers(const Snapshot& s) {
    std::vector<bool> b;
    for (std::size_t n : {cell(1, 0), cell(2, 1), cell(1, 2), cell(0, 1)}) b.push_back(s.unreachable[n] || s.closed[n]);
    return b;
}

/// Criterion 2 for the centre, read off a snapshot: two adjacent barrier neighbours and the corner
/// opposite them visited and open (N,E -> SW corner; E,S -> NW; S,W -> NE; W,N -> SE).
bool centreCriterionTwo(const Snapshot& s) {
    const std::vector<bool> b = centreBarriers(s);
    const std::size_t opposite[4] = {cell(0, 2), cell(0, 0), cell(2, 0), cell(2, 2)};
    for (int d = 0; d < 4; ++d) {
        const std::size_t corner = opposite[d];
        if (b[d] && b[(d + 1) % 4] && s.visits[corner] > 0 && !s.closed[corner] && !s.unreachable[corner]) return true;
    }
    return false;
}

// Setup (criterion 2):   ? X ?     * = (1,1) (the start), X = (1,0), (2,1) blocked, V = (0,2): the
//                        ? * X     pattern of ch. 3.3.2 mirrored (and its rotations, which a run meets
//                        V ? ?     as the neighbours of * get closed); rows printed y = 0 first.
// The n-s-w-e scheme tries both X first (Plan's compass is the plane's turned half a turn: its
// north is -y, its west +x) and reaches V while * has no third barrier (r-f-l-b closes *'s other
// neighbours first, and then criterion 1 closes it).
// Expect: * is closed on a step where the known state satisfies criterion 2 and not criterion 1
// (fewer than three barriers), never while the robot stands on it.
GTEST_TEST(PlanClosing, CriterionTwoClosesWhenTheOppositeCornerIsVisited) {
    const std::vector<Snapshot> seen =
        runOn(cell(1, 1), {cell(1, 0), cell(2, 1)}, nullptr, Preference::NorthSouthWestEast);
    bool byTwo = false;
    for (std::size_t k = 1; k < seen.size(); ++k) {
        const Snapshot &before = seen[k - 1], &s = seen[k];
        if (!s.closed[cell(1, 1)] || before.closed[cell(1, 1)]) continue;
        EXPECT_NE(s.current, cell(1, 1));
        // Judged on what was known when the step began (the cells it closed after * excluded: a
        // closing makes its neighbours' barriers, so * may look like criterion 1 afterwards).
        Snapshot known = s;
        known.closed = before.closed;
        const std::vector<bool> b = centreBarriers(known);
        const int barriers = static_cast<int>(std::count(b.begin(), b.end(), true));
        EXPECT_TRUE(barriers >= 3 || centreCriterionTwo(known)) << "closed without a criterion, step " << k;
        byTwo = barriers < 3 && centreCriterionTwo(known);
    }
    EXPECT_TRUE(byTwo);
}

// Setup: criterion 2's pattern but the corner V = (2,2) blocked as well (never visited).
// Expect: whenever * is closed, criterion 1 holds for it (three of its neighbours unreachable or
// closed): criterion 2 never fires without its visited corner. The five free cells joined to the
// start are covered ((0,0) is walled off by the two X).
GTEST_TEST(PlanClosing, CriterionTwoNeedsTheCornerVisited) {
    const std::vector<Snapshot> seen = runOn(cell(1, 1), {cell(1, 0), cell(0, 1), cell(2, 2)});
    for (const Snapshot& s : seen) {
        if (!s.closed[cell(1, 1)]) continue;
        int barriers = 0;
        for (std::size_t n : {cell(1, 0), cell(0, 1), cell(2, 1), cell(1, 2)})
            barriers += s.unreachable[n] || s.closed[n] ? 1 : 0;
        EXPECT_GE(barriers, 3);
    }
    int covered = 0;
    for (std::size_t c = 0; c < kGrid3.cellCount(); ++c) covered += seen.back().visits[c] > 0 ? 1 : 0;
    EXPECT_EQ(covered, 5);
}

// Setup: every run on the 3 x 3 grid with one or two blocked cells, from each free start; the
// counter as the observer reports it before and after each step.
// Expect rule 1: entering a cell for the first time adds its doors to unknown cells and subtracts its
// doors to visited cells. Rule 2: a failed move into an unknown cell subtracts its doors to visited
// cells. Nothing else changes the counter; it starts at the start's neighbour count.
GTEST_TEST(PlanDoors, TheCounterFollowsRulesOneAndTwo) {
    int checkedRule1 = 0, checkedRule2 = 0;
    for (std::size_t a = 0; a < 9; ++a)
        for (std::size_t b = a; b < 9; ++b)
            for (std::size_t start = 0; start < 9; ++start) {
                const std::set<std::size_t> blocked{a, b};
                if (blocked.count(start)) continue;
                const std::vector<Snapshot> seen = runOn(start, blocked);
                std::vector<std::size_t> next;
                kGrid3.neighbors(start, next);
                ASSERT_EQ(seen.front().doors, static_cast<std::int64_t>(next.size()));
                for (std::size_t k = 1; k < seen.size(); ++k) {
                    const Snapshot &before = seen[k - 1], &after = seen[k];
                    std::int64_t expected = before.doors;
                    // The cell this step entered or found unreachable.
                    for (std::size_t c = 0; c < 9; ++c) {
                        const bool entered = before.visits[c] == 0 && after.visits[c] > 0;
                        const bool failed = !before.unreachable[c] && after.unreachable[c];
                        if (!entered && !failed) continue;
                        kGrid3.neighbors(c, next);
                        for (std::size_t n : next) {
                            const bool visited = before.visits[n] > 0;
                            const bool unknown = !visited && !before.unreachable[n];
                            if (visited) --expected;
                            if (entered && unknown) ++expected;
                        }
                        ++(entered ? checkedRule1 : checkedRule2);
                    }
                    ASSERT_EQ(after.doors, expected)
                        << "blocked " << a << "," << b << " start " << start << " step " << k;
                }
                EXPECT_EQ(seen.back().doors, 0);
            }
    EXPECT_GT(checkedRule1, 100);
    EXPECT_GT(checkedRule2, 50);
}

// Setup: Plan heading from (0.5, 0.5) to cell (1, 0)'s centre (1.5, 0.5) with 0.3 m steps.
// Expect: unit headings along +x, a shorter last one that lands on the centre, then Arrived.
GTEST_TEST(PlanMotion, HeadsForTheCellCentreAndStopsOnIt) {
    Plan plan(kGrid3);
    Eigen::Vector2d tool(0.5, 0.5);
    const Force none;
    plan.goTo(cell(1, 0), tool);
    int steps = 0;
    while (plan.state() == PlanState::Moving && steps < 10) {
        const std::optional<Eigen::Vector2d> h = plan.step(tool, none, 0.3);
        if (!h) break;
        EXPECT_LE(h->norm(), 1.0 + 1e-12);
        EXPECT_NEAR(h->y(), 0.0, 1e-12);
        tool += 0.3 * *h;
        ++steps;
    }
    plan.step(tool, none, 0.3);
    EXPECT_EQ(plan.state(), PlanState::Arrived);
    EXPECT_EQ(steps, 4);  // 0.3 + 0.3 + 0.3 + 0.1
    EXPECT_NEAR(tool.x(), 1.5, 1e-12);
}

// Setup: Plan heading for a cell while the tool is pushed sideways each step (it never gets closer).
// Expect: after budgetCells cell sizes of travel it gives up and retraces its positions back to the
// start of the attempt: Returned, at the starting point.
GTEST_TEST(PlanMotion, GivesUpAfterItsBudgetAndRetracesTheWayBack) {
    PlanOptions o;
    o.budgetCells = 2.0;
    Plan plan(kGrid3, o);
    const Eigen::Vector2d start(0.5, 0.5);
    Eigen::Vector2d tool = start;
    const Force none;
    plan.goTo(cell(2, 0), tool);
    int steps = 0;
    while ((plan.state() == PlanState::Moving || plan.state() == PlanState::Returning) && steps < 200) {
        const bool returning = plan.state() == PlanState::Returning;
        const std::optional<Eigen::Vector2d> h = plan.step(tool, none, 0.1);
        if (!h) break;
        // Moving: deflected to +y (an obstacle in the way); returning: the heading as given.
        tool += returning || plan.state() == PlanState::Returning ? 0.1 * *h : Eigen::Vector2d(0.0, 0.1);
        ++steps;
    }
    EXPECT_EQ(plan.state(), PlanState::Returned);
    EXPECT_NEAR((tool - start).norm(), 0.0, 1e-9);
    EXPECT_GT(plan.attemptLength(), 2.0 * 2.0 - 1e-9);
}

// Setup: the empty 3 x 3 grid (y grows with physical y, seen from above with x to the right), the
// r-f-l-b scheme, start at the centre (1,1); the first two moves as physical directions.
// Expect: the run starts heading -y, so its first tie goes right, to -x (cell (0,1)); from there,
// heading -x, front is off the grid and right is +y (cell (0,2)): the turn from the first move to the
// second is clockwise seen from above (a physical right turn), as r-f-l-b says (thesis fig. 3-4).
GTEST_TEST(PlanTurns, RightFrontLeftBackTurnsRightOnThePlane) {
    std::vector<std::pair<std::size_t, std::size_t>> moves;
    Plan plan(kGrid3);
    plan.run(cell(1, 1), [&moves](std::size_t from, std::size_t to) {
        moves.emplace_back(from, to);
        return true;
    });
    ASSERT_GE(moves.size(), 2u);
    EXPECT_EQ(moves[0], std::make_pair(cell(1, 1), cell(0, 1)));
    EXPECT_EQ(moves[1], std::make_pair(cell(0, 1), cell(0, 2)));
    const Eigen::Vector2d first = kGrid3.center(moves[0].second) - kGrid3.center(moves[0].first);
    const Eigen::Vector2d second = kGrid3.center(moves[1].second) - kGrid3.center(moves[1].first);
    EXPECT_LT(first.x(), 0.0);
    EXPECT_LT(first.x() * second.y() - first.y() * second.x(), 0.0) << "the second move must turn right (clockwise)";
}

// Setup: a run from (0,0) with the centre cell blocked; the result's trajectory and the observer's cells.
// Expect: both are task-grid cells (the planner's mirrored grid never shows): the trajectory starts at
// the start cell, never enters the blocked cell, and the observer's current cell is its last entry.
GTEST_TEST(PlanTurns, TrajectoryAndObserverAreTaskGridCells) {
    std::vector<std::size_t> current;
    PlanOptions o;
    o.observer = [&current](const CellClosingView& v) { current.push_back(v.current()); };
    Plan plan(kGrid3, o);
    const CellClosingResult r = plan.run(cell(0, 0), [](std::size_t, std::size_t to) { return to != cell(1, 1); });
    ASSERT_FALSE(r.trajectory.empty());
    EXPECT_EQ(r.trajectory.front(), cell(0, 0));
    for (VertexId v : r.trajectory) EXPECT_NE(v, cell(1, 1));
    ASSERT_FALSE(current.empty());
    EXPECT_EQ(current.front(), cell(0, 0));
    EXPECT_EQ(current.back(), r.trajectory.back());
    EXPECT_EQ(r.covered, 8u);
}

// Setup: a start outside the grid. Expect: a clear std::invalid_argument, no crash.
GTEST_TEST(PlanTurns, AStartOutsideTheGridIsRefused) {
    Plan plan(kGrid3);
    EXPECT_THROW(plan.run(9, [](std::size_t, std::size_t) { return true; }), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan
