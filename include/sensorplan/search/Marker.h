#pragma once
/// @file Distance marks from the goals under the freespace assumption (ch. 5.4, 5.5, 6).
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sensorplan/search/GoalSet.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/MarkingKind.h"

namespace sensorplan {

/// Thrown out of a marker when its interrupt callback asks it to stop (a planner's termination
/// condition firing in the middle of a long marking); the agents catch it and report `stopped`.
struct SearchInterrupted : std::exception {
    const char* what() const noexcept override { return "search interrupted"; }
};

/// Which vertices marks propagate through.
enum class MarkPolicy {
    AllVertices,    ///< OSP (ch. 5.4): every vertex, visited or not.
    UnvisitedOnly,  ///< P-DFS (ch. 5.5 (a)): only vertices outside the visited tree; tree vertices stay unmarked.
};

struct MarkedNeighbor {
    VertexId vertex = kNoVertex;
    Mark mark = kUnmarked;
};

/// Marks of a graph as known: the length of the shortest path to an active goal over edges that
/// are not closed, through the vertices the policy allows. The agent reports each change of
/// knowledge through an on*() event and asks only for the lowest marked neighbour of a vertex,
/// so a lazy marker may leave everything else unmarked or stale.
class Marker {
  public:
    Marker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy)
        : knowledge_(knowledge), goals_(goals), policy_(policy) {}
    virtual ~Marker() = default;

    /// (Re)starts from the active goals, forgetting all marks (also used when P-DFS forgets its tree).
    virtual void reset() = 0;
    /// The edge u-v was found closed.
    virtual void onEdgeClosed(VertexId u, VertexId v) = 0;
    /// @p v joined the visited tree (matters to MarkPolicy::UnvisitedOnly only).
    virtual void onTreeEntered(VertexId v) = 0;
    /// These vertices stopped being goals (their group was reached).
    virtual void onGoalsRetired(const std::vector<VertexId>& vertices) = 0;

    /// The lowest marked neighbour of @p v over live edges, the first in graph order on ties, or
    /// nothing when no neighbour can be marked. The returned mark is exact.
    virtual std::optional<MarkedNeighbor> lowestNeighbor(VertexId v) = 0;

    /// Marks made so far (every assignment of a mark value counts, goals' zeros included).
    virtual std::uint64_t marksMade() const { return marks_; }
    MarkPolicy policy() const { return policy_; }
    const Knowledge& knowledge() const { return knowledge_; }
    const GoalSet& goals() const { return goals_; }

    /// Polled during long markings; when it returns true the marker throws SearchInterrupted.
    /// (Virtual: a marker made of others passes it on.)
    virtual void setInterrupt(std::function<bool()> interrupt) { interrupt_ = std::move(interrupt); }

    /// True when @p v may carry a mark under the policy.
    bool markable(VertexId v) const { return policy_ == MarkPolicy::AllVertices || !knowledge_.inTree(v); }

    /// The lowest marked neighbour of @p v over live edges under @p marks (kUnmarked: none), the
    /// first in graph order on ties; only markable() neighbours count. The one scan behind every
    /// marker's lowestNeighbor(). @p buffer is scratch space.
    template <class Marks>
    std::optional<MarkedNeighbor> lowestMarked(VertexId v, const Marks& marks, std::vector<VertexId>& buffer) const {
        knowledge_.liveNeighbors(v, buffer);
        std::optional<MarkedNeighbor> best;
        for (VertexId w : buffer) {
            const Mark m = marks.get(w);
            if (m == kUnmarked || !markable(w)) continue;
            if (!best || m < best->mark) best = MarkedNeighbor{w, m};
        }
        return best;
    }

  protected:
    const Knowledge& knowledge_;
    const GoalSet& goals_;
    MarkPolicy policy_;
    std::uint64_t marks_ = 0;

    /// Cheap enough for inner loops: asks the callback once every 1024 calls.
    void poll() {
        if (interrupt_ && (++polls_ & 1023u) == 0 && interrupt_()) throw SearchInterrupted();
    }

  private:
    std::function<bool()> interrupt_;
    std::uint32_t polls_ = 0;
};

/// Scratch space of a breadth-first sweep (kept by a marker so its sweeps allocate nothing).
struct SweepBuffers {
    std::vector<VertexId> frontier;
    std::vector<VertexId> next;
    std::vector<VertexId> neighbors;
};

/// Breadth-first marks from the goals (the marking algorithms of ch. 5.4 and 5.5), recomputed
/// in full whenever the agent asks after a change of knowledge its marks can depend on. The
/// baseline of fig. 7-1: it marks when the algorithm itself would. Under MarkPolicy::UnvisitedOnly
/// an edge with a visited end carries no mark (marks run through unvisited vertices only), so
/// P-DFS's failed moves, always from the current, visited vertex, need no re-marking (ch. 5.5 (b));
/// with @p remarkOnEveryChange they cause one anyway (the baseline before issue 12, kept for
/// fig. 7-1's sensitivity row).
class ScratchMarker : public Marker {
  public:
    ScratchMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy,
                  bool remarkOnEveryChange = false);
    void reset() override { dirty_ = true; }
    void onEdgeClosed(VertexId u, VertexId v) override {
        if (remarkOnEveryChange_ || policy_ == MarkPolicy::AllVertices ||
            !(knowledge_.inTree(u) || knowledge_.inTree(v)))
            dirty_ = true;
    }
    void onTreeEntered(VertexId) override {
        if (policy_ == MarkPolicy::UnvisitedOnly) dirty_ = true;
    }
    void onGoalsRetired(const std::vector<VertexId>& vertices) override {
        if (!vertices.empty()) dirty_ = true;
    }
    std::optional<MarkedNeighbor> lowestNeighbor(VertexId v) override;
    /// The current mark of @p v after a full recomputation if needed (for tests and the checker).
    Mark mark(VertexId v);

  private:
    void recompute();
    bool remarkOnEveryChange_;
    bool dirty_ = true;
    VertexMap<Mark> marks_map_;
    std::vector<VertexId> touched_;  // marked by the last sweep, unless clearAll_
    bool clearAll_ = false;          // the last sweep marked too many to list: clear the whole map
    SweepBuffers buffers_;
};

/// Marks one full BFS from the goals over the current knowledge without counting anything: the
/// reference every incremental mark is checked against.
VertexMap<Mark> referenceMarks(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy);
/// The same BFS into @p marks, which must carry no mark on entry, with @p buffers as scratch
/// space; every vertex it marks is appended to @p marked, so the caller can unmark them again.
/// For a checker that runs one BFS per read: once the buffers have grown it allocates nothing.
void referenceMarks(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy, VertexMap<Mark>& marks,
                    SweepBuffers& buffers, std::vector<VertexId>& marked);

/// The markers' knobs (SearchOptions passes them on); each is ignored by the kinds it does not name.
struct MarkerTuning {
    /// ScratchMarker: re-mark after every change of knowledge (fig. 7-1's sensitivity row).
    bool scratchRemarkOnEveryChange = false;
    /// Focused and Adaptive on a grid: expansions after which a query counts as stalled (0: default).
    std::uint64_t focusedStallExpansions = 0;
    /// Adaptive: the focused work below which it never hands over to the wavefront, and the work
    /// per touched vertex past which it does (0: AdaptiveMarker's defaults).
    std::uint64_t adaptiveFallbackFloor = 0;
    std::uint64_t adaptiveFallbackPerVertex = 0;
};

/// The marker of @p kind; on directed knowledge (Knowledge::directed()) a ScratchMarker whatever
/// the kind, the one marker whose sweep follows each edge in the direction it is travelled.
std::unique_ptr<Marker> makeMarker(MarkingKind kind, const Knowledge& knowledge, const GoalSet& goals,
                                   MarkPolicy policy, const MarkerTuning& tuning = {});

}  // namespace sensorplan
