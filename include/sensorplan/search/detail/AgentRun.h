#pragma once
/// @file The state one run of an agent shares across its steps (internal: src/search/Agents.cpp and
/// src/search/DStarLite.cpp).
#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/SearchResult.h"
#include "sensorplan/search/Sensor.h"
#include "sensorplan/search/detail/IncrementalMarker.h"

namespace sensorplan::detail {

/// Knowledge, marker, position and result of one run. Moves along edges already known open need
/// no sensing (the world is static); they are still moves and are logged as attempts that
/// succeeded. The marker agents (OSP, P-DFS, DFS) give a MarkPolicy and get a marker that hears of
/// every closed edge and retired goal; an agent with its own distance estimates (D* Lite) gives
/// none, handles those events itself and names its mark counter (countMarksWith).
class AgentRun {
  public:
    using Clock = std::chrono::steady_clock;

    AgentRun(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options,
             std::optional<MarkPolicy> policy)
        : sensor_(sensor),
          problem_(std::move(problem)),
          options_(options),
          owned_(options.knowledge ? nullptr : std::make_unique<Knowledge>(graph)),
          knowledge_(options.knowledge ? *options.knowledge : *owned_) {
        if (!graph.isVertex(problem_.start))
            throw std::invalid_argument("search: the start " + std::to_string(problem_.start) + " is not a vertex");
        if (&knowledge_.graph() != &graph)
            throw std::invalid_argument("search: the knowledge handed over belongs to another graph");
        if (options.knowledge) knowledge_.forgetVisits();
        if (policy) {
            MarkerTuning tuning;
            tuning.scratchRemarkOnEveryChange = options.scratchRemarkOnEveryChange;
            tuning.focusedStallExpansions = options.focusedStallExpansions;
            tuning.adaptiveFallbackFloor = options.adaptiveFallbackFloor;
            tuning.adaptiveFallbackPerVertex = options.adaptiveFallbackPerVertex;
            std::unique_ptr<Marker> m = makeMarker(options.marking, knowledge_, problem_.goals, *policy, tuning);
            marker_ = options.checkMarks ? std::make_unique<CheckedMarker>(std::move(m), options.checkMarksOneIn)
                                         : std::move(m);
            if (options.shouldStop) marker_->setInterrupt(options.shouldStop);
        }
        if (knowledge_.directed() && !findGoal()) goalsAtStart_ = std::make_unique<GoalSet>(problem_.goals);
        current_ = problem_.start;
        knowledge_.visit(current_);
        result_.trajectory.push_back(current_);
        started_ = Clock::now();
    }

    Knowledge& knowledge() { return knowledge_; }
    /// @pre the run was made with a MarkPolicy
    Marker& marker() { return *marker_; }
    VertexId current() const { return current_; }
    bool findGoal() const { return problem_.kind == ProblemKind::FindGoal; }
    GoalSet& goals() { return problem_.goals; }
    const SearchOptions& options() const { return options_; }

    /// For a run without a marker: the counter reported as result.marks (and progress marks).
    void countMarksWith(const std::uint64_t* marks) { externalMarks_ = marks; }

    bool shouldStop() {
        if (options_.provingBudget && !findGoal() && result_.moves - result_.cleaningMoves > *options_.provingBudget) {
            giveUpTheRest();
            return true;
        }
        if (options_.shouldStop && options_.shouldStop()) {
            result_.stopped = true;
            return true;
        }
        return false;
    }

    /// Tries to move to the neighbour @p to. @return true when the robot is now there.
    bool tryMove(VertexId to) {
        const VertexId from = current_;
        bool ok = true;
        if (knowledge_.edge(from, to) != EdgeStatus::Open) {
            const auto t0 = Clock::now();
            ok = sensor_.tryMove(from, to);
            sensorTime_ += Clock::now() - t0;
            knowledge_.setEdge(from, to, ok ? EdgeStatus::Open : EdgeStatus::Closed);
        }
        if (options_.logAttempts) result_.attempts.push_back({from, to, ok});
        if (ok) {
            ++result_.moves;
            current_ = to;
            knowledge_.visit(to);
            result_.trajectory.push_back(to);
            if (!givenUpGroups_.empty()) passedGivenUp();
        } else {
            ++result_.failedMoves;
            if (marker_) marker_->onEdgeClosed(from, to);
        }
        if (options_.progress) {
            options_.progress->moves = result_.moves;
            options_.progress->failedMoves = result_.failedMoves;
            options_.progress->marks = marksMade();
        }
        return ok;
    }

    /// The robot starts again at @p v (directed knowledge: a P-DFS with no verified route back to
    /// its trunk's root; a cover-goal run past a dead end, goesOnPastDeadEnd()), keeping what it
    /// learnt; moves, failed moves and attempts go on counting. Find-goal: the trajectory begins
    /// anew at @p v. Cover-goal: it is cut back to the last time the robot stood at @p v
    /// (PDFS-FORGET's root is the goal it last reached, P-DFS's its start), so it still starts at
    /// the start and holds the goals reached on the way there; the goals reached after it are off
    /// the path (droppedGroups()), and the path before the cut is kept if it covered the most.
    void restartAt(VertexId v) {
        if (goalsAtStart_) keepIfLongest();
        current_ = v;
        knowledge_.visit(v);
        IdVector& t = result_.trajectory;
        std::size_t keep = findGoal() ? 0 : t.size();
        while (keep > 0 && t[keep - 1] != v) --keep;
        if (keep == 0) {
            t = {v};
        } else {
            t.truncate(keep);
        }
    }

    /// Called after every successful move. @return true when the search is over (find-goal
    /// reached). In a cover-goal problem a reached goal's group is retired (the marker is told);
    /// its vertices are written to @p retired when given.
    bool arrived(std::vector<VertexId>* retired = nullptr) {
        if (!problem_.goals.isGoal(current_)) return false;
        ++result_.goalsReached;
        if (findGoal()) {
            result_.reached = true;
            return true;
        }
        result_.cleaningMoves = result_.moves;
        if (options_.progress) options_.progress->goalsReached = result_.goalsReached;
        legStarted_ = false;
        std::vector<VertexId> gone = problem_.goals.retire(current_);
        if (marker_) marker_->onGoalsRetired(gone);
        if (retired) *retired = std::move(gone);
        return false;
    }

    /// Cover-goal with SearchOptions::detourBudget, for a marker agent about to move to @p next, the
    /// lowest marked neighbour of the current vertex: a leg starts at the first call after a goal
    /// group is reached or given up, with the free-space distance d0 = next.mark + 1; once the moves
    /// made since plus the distance left exceed d0 + budget, the goal the marks lead to is given up
    /// (its group retired, the marks started afresh, result.givenUp), and the next leg starts.
    /// @return true when a goal was given up: the marks changed, so the agent reads them again.
    bool gaveUpOverDetour(const MarkedNeighbor& next) {
        if (!options_.detourBudget || findGoal()) return false;
        const std::uint64_t left = static_cast<std::uint64_t>(next.mark) + 1;
        if (!legStarted_) {
            legStarted_ = true;
            legMoves_ = result_.moves;
            legDistance_ = left;
            return false;
        }
        if (result_.moves - legMoves_ + left <= legDistance_ + *options_.detourBudget) return false;
        const VertexId v = nearestGoal(next.vertex);
        result_.givenUp.push_back(v);
        givenUpGroups_.insert(problem_.goals.groupOf(v));
        problem_.goals.retire(v);
        // Marks start afresh from the goals left (as when P-DFS forgets its tree): a group given up
        // lies anywhere, often with a basin of most of the graph, which the incremental repair of a
        // retirement (made for the group under the agent) clears and re-marks at a higher cost.
        marker_->reset();
        legStarted_ = false;
        return true;
    }

    /// The agent's loop was interrupted inside a marking (SearchInterrupted): the run stopped.
    void interrupted() { result_.stopped = true; }

    /// The agent has run out of marked neighbours: no goal left is reachable from @p provedFrom
    /// (OSP: where it stands; P-DFS: its tree's root) over the edges not known closed. Every goal
    /// left is unreachable from anywhere when the knowledge is undirected; on directed knowledge
    /// result.provedFrom says from where (a find-goal caller starts again, restartAtDeadEnds()).
    /// A cover-goal run on directed knowledge claims it only when no vertex of its path reaches a
    /// goal left and every goal it reached is on its path (goesOnPastDeadEnd()). D* Lite, which
    /// keeps the undirected rule, names no vertex.
    void exhausted(VertexId provedFrom = kNoVertex) {
        result_.provedFrom = provedFrom;
        result_.unreachable = problem_.goals.anyActive();
        if (!goalsAtStart_ || !result_.unreachable) return;
        result_.unreachable = false;
        if (latestReaching() || !droppedGroups().empty()) return;
        result_.unreachable = true;  // the path's first vertex, the start, reaches none
        result_.provedFrom = problem_.start;
    }

    /// Directed knowledge, cover-goal: the agent ran out of marked neighbours, which proves no goal
    /// left reachable from @p provedFrom only (a forward-only car facing a wall). A covering path
    /// cannot start again, but it can be cut back: the run goes on (true) from the latest vertex
    /// of its path that reaches a goal left over the edges not known closed (latestReaching()),
    /// the path cut back to that vertex, the robot put there with what it learnt (restartAt()).
    /// The goals it reached after that vertex are off the path: they are goals again when a move
    /// failed since the last restart (the knowledge grew: the run cannot repeat itself), else
    /// they stay retired. When no vertex of the path reaches a goal left, they are unreachable from
    /// the start; goals off the path then get a last leg, from the latest vertex reaching one, that
    /// ends at its first dead end. The path covering most goal groups is kept (finish()). Each
    /// restart follows a failed move or a goal reached (else the run ends: false), so runs end.
    /// False also for undirected knowledge and find-goal: exhausted() is then due. A tree agent
    /// (@p tree, P-DFS) has its tree begun anew where the robot then stands.
    bool goesOnPastDeadEnd(bool tree) {
        if (!goalsAtStart_ || lastLeg_) return false;
        const bool failed = result_.failedMoves > failedAtRestart_;
        if (!failed && result_.goalsReached == reachedAtRestart_) return false;
        if (failed) activateAgain(droppedGroups());
        std::optional<std::size_t> from = latestReaching();
        if (!from) {
            const std::unordered_set<std::size_t> dropped = droppedGroups();
            if (dropped.empty()) return false;
            lastLeg_ = true;
            activateAgain(dropped);
            from = latestReaching();
            if (!from) return false;
        }
        restartAt(result_.trajectory[*from]);
        failedAtRestart_ = result_.failedMoves;
        reachedAtRestart_ = result_.goalsReached;
        if (tree) knowledge_.resetTree(current_);
        marker_->reset();
        return true;
    }

    SearchResult finish() {
        if (goalsAtStart_) {
            if (groupsOnPath().size() < longestGroups_) {  // a path cut at a restart covered more
                result_.trajectory = std::move(longest_);
                result_.unreachable = false;  // a claim is the last path's
            }
            result_.goalsReached = groupsOnPath().size();  // a goal reached twice counts once
        }
        result_.marks = marksMade();
        result_.covered = knowledge_.visitedCount();
        const std::chrono::duration<double> total = Clock::now() - started_;
        result_.planSeconds = std::max(0.0, total.count() - sensorTime_.count());
        if (options_.progress) options_.progress->marks = result_.marks;
        return std::move(result_);
    }

  private:
    /// Directed cover-goal: the goal groups with a vertex on the path.
    std::unordered_set<std::size_t> groupsOnPath() const {
        std::unordered_set<std::size_t> on;
        for (VertexId v : result_.trajectory) {
            const std::size_t g = goalsAtStart_->groupOf(v);
            if (g != GoalSet::npos && goalsAtStart_->isGoal(v)) on.insert(g);
        }
        return on;
    }

    /// Directed cover-goal, before a restart cuts the path: keeps it when it covers more goal
    /// groups than every path kept before.
    void keepIfLongest() {
        const std::size_t on = groupsOnPath().size();
        if (on <= longestGroups_) return;
        longestGroups_ = on;
        longest_ = result_.trajectory;
    }

    /// Directed cover-goal: the latest index of the path whose vertex reaches an active goal over
    /// the edges not known closed (a breadth-first search back from the goals over the directions
    /// into each vertex); nothing when none does.
    std::optional<std::size_t> latestReaching() const {
        std::unordered_set<VertexId> reaches;
        std::vector<VertexId> queue, buffer;
        problem_.goals.forEachActiveGoal([&](VertexId g) {
            if (reaches.insert(g).second) queue.push_back(g);
        });
        for (std::size_t i = 0; i < queue.size(); ++i)
            knowledge_.forEachLiveInNeighbor(queue[i], buffer, [&](VertexId u) {
                if (reaches.insert(u).second) queue.push_back(u);
            });
        for (std::size_t i = result_.trajectory.size(); i-- > 0;)
            if (reaches.count(result_.trajectory[i]) > 0) return i;
        return std::nullopt;
    }

    /// Directed cover-goal: the groups reached (retired, not given up) that are off the path: a
    /// restart cut them away (restartAt()).
    std::unordered_set<std::size_t> droppedGroups() const {
        const std::unordered_set<std::size_t> on = groupsOnPath();
        std::unordered_set<std::size_t> givenUp;
        for (VertexId v : result_.givenUp) givenUp.insert(goalsAtStart_->groupOf(v));
        std::unordered_set<std::size_t> dropped;
        goalsAtStart_->forEachActiveGoal([&](VertexId v) {
            const std::size_t g = goalsAtStart_->groupOf(v);
            if (!problem_.goals.isGoal(v) && on.count(g) == 0 && givenUp.count(g) == 0) dropped.insert(g);
        });
        return dropped;
    }

    /// The goals are those at the start less every group retired since, but @p groups: a GoalSet
    /// retires, never restores, so it is made again (the marker reads it by reference: reset it).
    void activateAgain(const std::unordered_set<std::size_t>& groups) {
        if (groups.empty()) return;
        GoalSet goals = *goalsAtStart_;
        goalsAtStart_->forEachActiveGoal([&](VertexId v) {
            if (!problem_.goals.isGoal(v) && groups.count(goalsAtStart_->groupOf(v)) == 0) goals.retire(v);
        });
        problem_.goals = std::move(goals);
    }

    /// SearchOptions::provingBudget ran out: every group left is given up (one vertex of each in
    /// result.givenUp), so none is left to be claimed unreachable.
    void giveUpTheRest() {
        for (VertexId v : problem_.goals.activeGoals())
            if (problem_.goals.isGoal(v)) {
                result_.givenUp.push_back(v);
                problem_.goals.retire(v);
            }
    }

    /// The first active goal of a breadth-first search from @p from over the edges not known closed,
    /// through the vertices the marks run through: a goal the marks lead to. It asks the marker
    /// nothing, so a lazy marker is read only where the agent stands, as without a bound.
    VertexId nearestGoal(VertexId from) {
        std::vector<VertexId> queue{from}, around;
        std::unordered_set<VertexId> seen{from};
        for (std::size_t i = 0; i < queue.size(); ++i) {
            const VertexId v = queue[i];
            if (problem_.goals.isGoal(v)) return v;
            knowledge_.liveNeighbors(v, around);
            for (VertexId w : around)
                if (marker_->markable(w) && seen.insert(w).second) queue.push_back(w);
        }
        throw std::logic_error("search: a marked vertex with no goal behind it");
    }

    /// A move onto a cell given up (no goal any more) covers it all the same: it counts as cleaning.
    void passedGivenUp() {
        const std::size_t g = problem_.goals.groupOf(current_);
        if (g != GoalSet::npos && givenUpGroups_.erase(g) > 0) result_.cleaningMoves = result_.moves;
    }

    std::uint64_t marksMade() const {
        if (marker_) return marker_->marksMade();
        return externalMarks_ ? *externalMarks_ : 0;
    }

    Sensor& sensor_;
    Problem problem_;
    const SearchOptions& options_;
    std::unique_ptr<Knowledge> owned_;  // when the caller hands over no knowledge
    Knowledge& knowledge_;
    std::unique_ptr<Marker> marker_;  // null for an agent with its own estimates (D* Lite)
    const std::uint64_t* externalMarks_ = nullptr;
    VertexId current_;
    SearchResult result_;
    Clock::time_point started_;
    std::chrono::duration<double> sensorTime_{0};
    // The leg of gaveUpOverDetour(): whether one is under way, the moves when it began, its distance.
    bool legStarted_ = false;
    std::uint64_t legMoves_ = 0;
    std::uint64_t legDistance_ = 0;
    std::unordered_set<std::size_t> givenUpGroups_;  // groups given up and not yet passed through
    // Directed cover-goal (goesOnPastDeadEnd()): the goals at the start (null otherwise), whether
    // the last leg is under way, the failed moves and goals reached at the last restart, and the
    // path kept by keepIfLongest() with the goal groups it covers.
    std::unique_ptr<GoalSet> goalsAtStart_;
    bool lastLeg_ = false;
    std::uint64_t failedAtRestart_ = 0;
    std::uint64_t reachedAtRestart_ = 0;
    IdVector longest_;
    std::size_t longestGroups_ = 0;
};

}  // namespace sensorplan::detail
