#pragma once
/// @file What a sensor-based search did, and the knobs every agent shares.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "sensorplan/core/Types.h"
#include "sensorplan/search/IdVector.h"
#include "sensorplan/search/MarkingKind.h"

namespace sensorplan {

class Knowledge;

/// One trial motion, in the order made.
struct Attempt {
    VertexId from = kNoVertex;
    VertexId to = kNoVertex;
    bool ok = false;
};

/// Counters readable from another thread while a search runs (OMPL progress properties).
struct SearchProgress {
    std::atomic<std::uint64_t> moves{0};
    std::atomic<std::uint64_t> failedMoves{0};
    std::atomic<std::uint64_t> marks{0};
    /// Goals reached (cover-goal: goal groups covered, the start's included).
    std::atomic<std::uint64_t> goalsReached{0};
};

struct SearchOptions {
    /// How the marker agents keep their marks (every kind makes the same moves).
    MarkingKind marking = kDefaultMarking;
    /// With MarkingKind::Scratch: re-mark after every change of knowledge, also those the marks
    /// cannot depend on (P-DFS's failed moves, ch. 5.5 (b)). Off: the baseline marks only when the
    /// algorithm needs it (fig. 7-1); on: the old baseline, for fig. 7-1's sensitivity row.
    bool scratchRemarkOnEveryChange = false;
    /// Verify mark reads against a from-scratch BFS (tests); throws std::logic_error on a mismatch.
    bool checkMarks = false;
    /// With checkMarks: 1 checks every read, k > 1 a fixed pseudo-random subset of about one read
    /// in k (CheckedMarker), for graphs too large to pay one BFS per read.
    std::uint64_t checkMarksOneIn = 1;
    /// With MarkingKind::Focused or Adaptive on a grid: the expansions after which a query counts as
    /// stalled and turns to its pocket heuristic (0: the marker's default). For tests, which set it
    /// low so that small grids take that path too, and measurements.
    std::uint64_t focusedStallExpansions = 0;
    /// With MarkingKind::Adaptive: the focused marker's work (queue pops and local-search visits)
    /// below which the run never hands over to the wavefront, and the work per touched vertex past
    /// which it does (0: AdaptiveMarker::kFallbackFloor, kFallbackPerVertex). For tests, which set
    /// them low so that small graphs switch too.
    std::uint64_t adaptiveFallbackFloor = 0;
    std::uint64_t adaptiveFallbackPerVertex = 0;
    /// Keep the list of attempts (grid --log-moves).
    bool logAttempts = false;
    /// Polled between moves; returning true stops the search (result.stopped).
    std::function<bool()> shouldStop;
    /// Optional live counters.
    SearchProgress* progress = nullptr;
    /// Cover-goal, marker agents (OSP, P-DFS, P-DFS forgetting): nothing (the default) is the
    /// complete algorithm of ch. 4.5, which ends only when every goal group left is proved
    /// unreachable. A number B bounds the proving: the agent gives up the goal its marks lead to
    /// once, since it last reached or gave up a goal, the moves it made plus the distance its marks
    /// give exceed the distance they gave at the outset by more than B (a detour of more than B moves
    /// around closed edges). A group given up is retired as a reached one is (result.givenUp), so
    /// `unreachable` is claimed only for the groups left active when the marks run out.
    std::optional<std::uint64_t> detourBudget;
    /// Cover-goal, every agent: nothing (the default) is the complete algorithm. A number B gives up
    /// every goal group left (result.givenUp) once the run has made more than B moves since it last
    /// entered a new group (result.cleaningMoves), checked between the agent's steps (a P-DFS
    /// back-search ends first): the run is then the complete run cut short, and claims nothing
    /// unreachable.
    std::optional<std::uint64_t> provingBudget;
    /// Knowledge carried over from earlier searches of the same graph (same object as the graph
    /// passed to the agent): known open and closed edges are kept, visits and the visited tree are
    /// forgotten when the search starts, and what the search learns is written back. Null: the
    /// search starts knowing nothing.
    Knowledge* knowledge = nullptr;
};

/// What every sensor-based run reports, a search agent's (SearchResult) or cell-closing
/// coverage's (CellClosingResult): its moves and where they went.
struct RunRecord {
    bool stopped = false;           ///< interrupted (SearchOptions::shouldStop, CellClosingOptions::shouldStop)
    std::uint64_t moves = 0;        ///< successful traversals (back-steps included)
    std::uint64_t failedMoves = 0;  ///< attempts that failed (each closed an edge)
    std::uint64_t covered = 0;      ///< distinct vertices visited, start included
    double planSeconds = 0.0;       ///< computation only: time spent in the sensor is excluded
    IdVector trajectory;            ///< every vertex occupied, in order, start first (4 bytes a move)
    std::vector<Attempt> attempts;  ///< with SearchOptions::logAttempts
    std::uint64_t attemptCount() const { return moves + failedMoves; }
};

/// What a search agent (OSP, P-DFS, DFS, D* Lite) did.
struct SearchResult : RunRecord {
    bool reached = false;      ///< find-goal: a goal was reached
    bool unreachable = false;  ///< the algorithm proved that no (further) goal can be reached
    /// When the run ran out of marked neighbours: the vertex its exhaustion proves no goal left
    /// reachable from (OSP: where it stood; P-DFS: its tree's root). It matters on directed
    /// knowledge, where a find-goal run that did not prove it from its start is run again
    /// (restartAtDeadEnds() in planners/DirectedSearch.h); kNoVertex otherwise.
    VertexId provedFrom = kNoVertex;
    /// Marks made by the marker; for D* Lite the g and rhs values it wrote (search/DStarLite.h).
    std::uint64_t marks = 0;
    std::uint64_t goalsReached = 0;
    /// Cover-goal: the moves made when the last goal group was first entered (reached, or passed
    /// through after it was given up; 0 when none was): the run's cleaning. The moves after it
    /// (moves - cleaningMoves) went to proving the groups left unreachable, to giving them up
    /// (SearchOptions::detourBudget), or were cut short by a stop. 0 for find-goal.
    std::uint64_t cleaningMoves = 0;
    /// Cover-goal with SearchOptions::detourBudget: one vertex of each goal group given up, in the
    /// order given up (the run may still pass through one later; it is then covered, not a goal).
    std::vector<VertexId> givenUp;
    /// D* Lite only: vertices expanded (taken off its priority queue and made consistent or
    /// reset to infinity; key updates excluded). 0 for the marker agents.
    std::uint64_t expansions = 0;
};

}  // namespace sensorplan
