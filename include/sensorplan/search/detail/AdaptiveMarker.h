#pragma once
/// @file Focused marking while its heuristic prunes, the wavefront once it stops: the default.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "sensorplan/search/Marker.h"
#include "sensorplan/search/detail/FocusedMarker.h"
#include "sensorplan/search/detail/IncrementalMarker.h"

namespace sensorplan {

/// MarkingKind::Adaptive. Starts as a FocusedMarker and watches its work; once the work shows
/// that the heuristic no longer prunes (below), it hands over to an IncrementalMarker started over
/// the knowledge as it then is, for the rest of the run. Both give exact answers (the same as
/// ScratchMarker's, read for read), so the switch changes marks and time, never a move.
///
/// Why and when. The focused marker keeps in its queue only what lies below the answer's key;
/// while the heuristic is informative that is a thin corridor toward the agent (1,400-2,700x fewer
/// marks than the wavefront on real arms). When the agent's marks are far above the heuristic --
/// a goal walled in, whose proof of unreachability must settle the goals' whole side -- the queue
/// holds a frontier around that side, and D* Lite's key modifier makes every one of its keys stale
/// at each move of the agent: each query then re-queues thousands of tops to expand a handful
/// (ur5-pillar-unreachable: 279 M queue pops for 248 k expansions, 1,100 per expansion; its time
/// 5x the wavefront's). The wavefront marks that side once and repairs locally. The work counted
/// is the focused marker's queue pops and the vertices its local searches visit; the signature
/// is that work passing kFallbackPerVertex per vertex the marker has touched since its last reset,
/// once it has passed kFallbackFloor in all (below that the run is short whichever marker runs).
/// Measured (docs/PERFORMANCE.md, "One marking default"): the pruning runs on the bundled arms
/// end at 18-170 units per touched vertex and below the floor; ur5-pillar-unreachable passes 128
/// per vertex after 5,000 of its queries and keeps growing (400 at 24,000).
/// The rule is tested after every query and at the focused marker's polls inside one (so a query
/// that would run on and on is cut short and answered by the wavefront). It reads counts only, so
/// a run's marks are as reproducible as its moves.
class AdaptiveMarker : public Marker {
  public:
    AdaptiveMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy,
                   std::uint64_t focusedStallExpansions = 0);

    void reset() override;
    void onEdgeClosed(VertexId u, VertexId v) override;
    void onTreeEntered(VertexId v) override;
    void onGoalsRetired(const std::vector<VertexId>& vertices) override;
    std::optional<MarkedNeighbor> lowestNeighbor(VertexId v) override;
    /// The focused marker's marks up to the switch, then the wavefront's added.
    std::uint64_t marksMade() const override;
    void setInterrupt(std::function<bool()> interrupt) override;

    /// True once the marker has handed over to the wavefront.
    bool fellBack() const { return incremental_ != nullptr; }

    /// The focused marker's work (queue pops and local-search visits) below which it never hands over ...
    static constexpr std::uint64_t kFallbackFloor = std::uint64_t{1} << 24;
    /// ... and the work per touched vertex past which it does.
    static constexpr std::uint64_t kFallbackPerVertex = 128;
    /// Sets both (tests: to see the switch on small graphs). 0 keeps the default (for the floor:
    /// kCoverFallbackFloor on coverage, below).
    void setFallback(std::uint64_t floor, std::uint64_t perVertex);

    /// Graphs of at most this many vertices get the wavefront from the start (makeMarker returns
    /// an IncrementalMarker for MarkingKind::Adaptive there, unless a test sets the fallback rule,
    /// and likewise for coverage problems, below):
    /// a repair of the wavefront costs at most that many marks, the focused marker's saving is
    /// bounded by it, and its constant factor is not (2-3x the wavefront's plan time on the bundled
    /// arm scenes of 316-5,600 vertices, at 0.1-70 ms).
    static constexpr std::uint64_t kWavefrontUpTo = std::uint64_t{1} << 13;
    /// Coverage problems (isCoverage) get the wavefront from the start too, but for P-DFS off a
    /// grid: goals everywhere leave OSP's heuristic (the distance to the agent) little to prune,
    /// and the focused marker pays for each retired goal's repair with its overhead (cover OSP,
    /// focused against incremental: horn-4 0.376 s against 0.249 s, horn-5 3.97 s against 1.07 s);
    /// on grids it loses under either policy (cover-pdfs on random-64-64-20: 0.13 s against
    /// 0.0015 s; issue 25). That holds for few cells too: ur5-wipe-table's 23 pose-goal cells (8 of
    /// them unreachable) started focused when this was a threshold on OSP as well, and handed over
    /// at the floor after 25,000 of 62,000 queries, paying focused's work on top of the wavefront's
    /// (CPU 1.17x the wavefront's; focused alone 1.38x). P-DFS's marks leave the visited tree out,
    /// and on lattices focused marking wins there (horn-3, horn-4; the measurements in
    /// docs/PERFORMANCE.md, "One marking default"), the switch rule, at kCoverFallbackFloor,
    /// covering the rest. (It once spent over 60 s on horn-5 compacting a queue with nothing to drop.)
    static constexpr std::size_t kWavefrontGroupsOver = 64;
    /// More than one goal group off a grid is a coverage problem (a scene's goal is one group of
    /// vertices; `cover` makes one per cell). On a grid a find-goal has a group per --goal cell, so
    /// there coverage (every free cell a goal) is more than kWavefrontGroupsOver groups.
    static bool isCoverage(const Graph& graph, const GoalSet& goals) {
        return goals.activeGroupCount() > (graph.gridGeometry() != nullptr ? kWavefrontGroupsOver : 1);
    }
    /// True when @p graph is that small (a finite vertexCount() of at most kWavefrontUpTo), or
    /// @p goals is coverage and the policy is OSP's or the graph a grid.
    static bool wavefrontFromTheStart(const Graph& graph, const GoalSet& goals, MarkPolicy policy) {
        const auto n = graph.vertexCount();
        if (n.has_value() && *n <= kWavefrontUpTo) return true;
        if (!isCoverage(graph, goals)) return false;
        return policy == MarkPolicy::AllVertices || graph.gridGeometry() != nullptr;
    }
    /// Graphs of more than this many vertices (focusedOnly()) get the focused marker for
    /// the whole run, never the wavefront (makeMarker returns a FocusedMarker for
    /// MarkingKind::Adaptive there, unless a test sets the fallback rule, or the problem gets the
    /// wavefront from the start, above). The wavefront marks every vertex whose mark is below the
    /// agent's, and with the goals far that is most of the lattice: where the lattice has more
    /// vertices than any memory could mark, the hand-over made the wavefront's first query run
    /// until the planner's limit. OMPL's KinematicChain horn at 15 links (a lattice of 2.2e15 ids)
    /// handed over after about 6,150 queries, and one query then ran for the rest of 60 CPU-s,
    /// taking 1,454 MiB; the focused marker alone solved it in 45 s, 213 MiB
    /// (docs/PERFORMANCE.md, "The horn at 13-15 links"). The wavefront already loses 600x at 10
    /// links (5.1e9 ids; 49.8 s against 0.080 s). The bundled arm scenes, where the switch was
    /// measured, have at most 2^28 vertices (panda-fine-shelf; ur5-pillar-unreachable, the one
    /// that hands over, 1.1e6).
    static constexpr std::uint64_t kFocusedOnlyOver = std::uint64_t{1} << 30;
    /// True when @p graph has more than kFocusedOnlyOver vertices: its vertexCount(), or where it
    /// has none (a graph too large to enumerate, as a lattice of more than
    /// JointLattice::kEnumerableLimit vertices) its idBound().
    static bool focusedOnly(const Graph& graph) {
        return graph.vertexCount().value_or(graph.idBound()) > kFocusedOnlyOver;
    }
    /// The floor of a coverage run (isCoverage at the marker's construction; P-DFS off a grid, the
    /// one coverage the default starts focused): a coverage run is never short (it visits every
    /// reachable cell and proves the rest unreachable), so kFallbackFloor's reason does not hold
    /// there and it only held the switch back; the per-vertex rule decides. Counted on P-DFS
    /// cover: ur5-wipe-table passes 128 per touched vertex at query 15,414 (work 8.8 M) and was held
    /// to query 26,713 (16.8 M); horn-5 at 12,745 (12.9 M), held to 18,341; kuka-published-table-shelf
    /// at ~6,000 (5.9 M), held to 12,302; kinova-published-table-bin at ~4,500 (8.1 M), held to
    /// 8,559; horn-3 and horn-4, where focused wins, end at 34 and 73 per vertex.
    static constexpr std::uint64_t kCoverFallbackFloor = std::uint64_t{1} << 20;
    /// The floor this marker hands over at (kCoverFallbackFloor or kFallbackFloor, or setFallback's).
    std::uint64_t fallbackFloor() const { return floor_; }

  private:
    /// Hands over to a fresh IncrementalMarker (marks from the active goals over today's knowledge).
    void fallBack();
    /// The rule: the focused work past the floor and past perVertex_ per touched vertex.
    bool pastRule() const;
    /// Routes the focused marker's poll through interrupt_ and the rule.
    void installPoll();
    Marker& active() { return incremental_ ? static_cast<Marker&>(*incremental_) : *focused_; }

    std::unique_ptr<FocusedMarker> focused_;
    std::unique_ptr<IncrementalMarker> incremental_;
    std::uint64_t focusedMarks_ = 0;  // marks the focused marker made before the switch
    std::uint64_t floor_ = kFallbackFloor;
    std::uint64_t perVertex_ = kFallbackPerVertex;
    std::function<bool()> interrupt_;
};

}  // namespace sensorplan
