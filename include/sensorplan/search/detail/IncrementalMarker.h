#pragma once
/// @file Incremental mark repair, the thesis's simplified D* for unit-weight graphs (ch. 6).
#include <algorithm>
#include <vector>

#include "sensorplan/search/IdVector.h"
#include "sensorplan/search/Marker.h"

namespace sensorplan {

/// A stack of vertices ordered by mark, lowest on top (ch. 6: clear_stack, mark_stack). Marks are
/// small integers, so it is a bucket queue. Entries remember the mark they were pushed with; an
/// entry whose vertex no longer carries that mark is stale and skipped when popped.
class MarkStack {
  public:
    /// Inline: a reset of a cover-goal marker pushes every goal (perf: a call per push was 6-18%
    /// of the cover oracles and of `sensorplan grid --algorithm cover-pdfs-forget`).
    void push(VertexId v, Mark m) {
        const auto i = static_cast<std::size_t>(m);
        if (i >= buckets_.size()) buckets_.resize(i + 1);
        buckets_[i].ids.push_back(v);
        if (size_ == 0 || m < lowest_) lowest_ = m;
        ++size_;
    }
    /// push(), then, once bucket @p m has grown to its limit, drops its stale entries (@p markOf
    /// of the vertex is not @p m), keeping the live ones in order, and sets the limit to twice
    /// what is left. Why: a bucket above the lowest is popped only when every lower one is empty,
    /// and settle() drops stale entries from the top only. On an open map OSP coverage answers
    /// from mark 0 near the agent for the whole run, while every retired goal's clearing pushes
    /// its marked neighbours onto bucket 1: 3 entries per cell, all but a few thousand stale (12
    /// bytes per cell at 1024^2, the open map's extra over a random one).
    ///
    /// Only for a stack whose every marking of a vertex pushes it (mark_stack): an entry stale now
    /// that comes back to life (its vertex re-marked with the same mark) then has a live twin in
    /// the same bucket, so the vertices a pop finds live are the same, only some in a later place
    /// (which changes no mark and no count: mark_next() and clear_next() treat a frontier as a set).
    template <class MarkOf>
    void pushPruning(VertexId v, Mark m, MarkOf markOf) {
        push(v, m);
        Bucket& b = buckets_[static_cast<std::size_t>(m)];
        if (b.ids.size() < b.limit) return;
        IdVector live;
        for (VertexId w : b.ids)
            if (markOf(w) == m) live.push_back(w);
        size_ -= b.ids.size() - live.size();
        b.ids = std::move(live);  // gives the stale entries' blocks back (truncate() would keep them)
        b.limit = std::max(kPruneAt, 2 * b.ids.size());
    }
    bool empty() const { return size_ == 0; }
    /// Lowest mark among the entries (stale ones included). @pre !empty()
    Mark lowest() const { return lowest_; }
    /// Pops every entry with the lowest mark into @p out. @pre !empty()
    Mark popLowest(IdVector& out);
    /// The last entry pushed at the lowest mark. @pre !empty()
    VertexId top() const { return buckets_[static_cast<std::size_t>(lowest_)].ids.back(); }
    /// Drops top(). @pre !empty()
    void popTop();
    void clear();

  private:
    // IdVectors: the reset of a cover-goal marker pushes every goal at mark 0, and a clearing may
    // push most of the marked vertices as its boundary (vectors of 8-byte ids that doubled: 24
    // bytes per cell at 1024^2, the largest item of cover-pdfs).
    struct Bucket {
        IdVector ids;
        std::size_t limit = kPruneAt;  // pushPruning() prunes at this size
    };
    /// One IdVector block: a bucket below it is never scanned.
    static constexpr std::size_t kPruneAt = IdVector::kBlock;
    std::vector<Bucket> buckets_;
    Mark lowest_ = 0;
    std::size_t size_ = 0;
};

/// Chapter 6 as written: clear_stack / mark_stack, clear_next / mark_next, and propagate_marks
/// with the buffer condition lowest(clear_stack) <= lowest(mark_stack) + 2. Marks are propagated
/// lazily, only until the lowest neighbour of the vertex asked about is known exactly.
///
/// Invalid roots come from the two trigger events of ch. 6.3: OSP's failed move to the sole low
/// neighbour (onEdgeClosed), and P-DFS's move into a marked vertex (onTreeEntered). Retired goals
/// (cover-goal) are invalid roots too: they lose their mark of zero.
///
/// When is a neighbour's mark safe to read? Marks only grow under new closures, so every stale
/// mark is at least lowest(clear_stack), and every vertex not yet (re)marked will get at least
/// lowest(mark_stack) + 1. The lowest marked neighbour with mark L is exact when
/// L < lowest(clear_stack) and L <= lowest(mark_stack) + 1; until then propagate_marks runs.
/// (Ch. 6's loop stops as soon as any neighbour is marked, which may read a stale mark; this
/// condition is the one the text's intent needs, and CheckedMarker verifies it.)
///
/// Why not the literal rule: it livelocks. On a 3x2 grid, start (2,1), goal (0,1), edges
/// (0,1)-(1,1) and (1,1)-(2,1) cut, OSP's failed move west leaves (2,1) an invalid root still
/// carrying its stale mark 2; the robot has a marked neighbour ((2,0), 3), so nothing is cleared;
/// at (2,0) the stale 2 ties with (1,0)'s 2 and comes first in graph order, and the robot shuttles
/// between (2,1) and (2,0) forever (tests/search/marker_stopping_rule_test.cpp, which runs the
/// literal rule in a test-only copy and finds it livelocking in 77 of 200 ch. 7 problems on 10x10
/// and 107 of 200 on 20x20). An equivalent fix is to clear the whole invalid subgraph
/// (clear_next until clear_stack is empty) before any mark is read; the rule above keeps the
/// clearing lazy instead and reads a mark only once it is provably exact.
class IncrementalMarker : public Marker {
  public:
    IncrementalMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy);

    void reset() override;
    void onEdgeClosed(VertexId u, VertexId v) override;
    void onTreeEntered(VertexId v) override;
    void onGoalsRetired(const std::vector<VertexId>& vertices) override;
    std::optional<MarkedNeighbor> lowestNeighbor(VertexId v) override;

    /// The mark @p v carries now (possibly stale or not yet propagated).
    Mark mark(VertexId v) const { return marks_map_.get(v); }

  private:
    // Ch. 6 as written; the thesis's names are kept.
    /// One incremental propagation (ch. 6 propagate_marks). @return marking_complete.
    bool propagate_marks();
    void clear_next();
    void mark_next();
    void setMark(VertexId v, Mark m);
    /// mark() as a function object, for settle() and MarkStack::pushPruning().
    auto markOf() const {
        return [this](VertexId v) { return marks_map_.get(v); };
    }
    /// True when a live neighbour of @p v carries mark @p m - 1 (supports @p v's mark @p m).
    bool hasLowNeighbor(VertexId v, Mark m);
    /// Pushes @p v onto clear_stack when it is marked, not a goal and has no low neighbour.
    void checkSupport(VertexId v);
    MarkStack clear_stack_;  // ch. 6 clear_stack: marked vertices that have lost their support (low marks on top)
    MarkStack mark_stack_;   // ch. 6 mark_stack: marked vertices that may have unmarked neighbours (low marks on top)
    VertexMap<Mark> marks_map_;
    // Dense map only: the vertices ever marked, so that reset() need not sweep the map, while they
    // are few against it; past 1/16 of the map (a coverage problem marks every cell: 8 bytes per
    // cell) touchedAll_, and reset() clears the map whole.
    IdVector touched_;
    bool touchedAll_ = false;
    IdVector frontier_;
    std::vector<VertexId> nbrs_;
    std::vector<VertexId> nbrs2_;
};

/// Wraps a marker and verifies its answers against a from-scratch BFS of the same knowledge: the
/// mark read must equal the reference mark, and the chosen neighbour must be the first lowest one.
/// Used by the tests ("checking mode"); slow by design (one BFS per checked read). With
/// @p checkOneIn = 1 every read is checked; with k > 1 a deterministic pseudo-random subset of
/// about one read in k (the same reads on every run of the same problem), so large graphs can be
/// checked at a bounded cost.
/// @throws std::logic_error on the first disagreement, naming the vertex and both marks.
class CheckedMarker : public Marker {
  public:
    explicit CheckedMarker(std::unique_ptr<Marker> inner, std::uint64_t checkOneIn = 1);
    void reset() override { inner_->reset(); }
    void onEdgeClosed(VertexId u, VertexId v) override { inner_->onEdgeClosed(u, v); }
    void onTreeEntered(VertexId v) override { inner_->onTreeEntered(v); }
    void onGoalsRetired(const std::vector<VertexId>& vertices) override { inner_->onGoalsRetired(vertices); }
    std::optional<MarkedNeighbor> lowestNeighbor(VertexId v) override;
    std::uint64_t checks() const { return checks_; }  ///< reads compared with the BFS
    std::uint64_t reads() const { return reads_; }    ///< reads answered, checked or not
    std::uint64_t marksMade() const override { return inner_->marksMade(); }
    void setInterrupt(std::function<bool()> interrupt) override { inner_->setInterrupt(std::move(interrupt)); }

  private:
    std::unique_ptr<Marker> inner_;
    std::uint64_t checkOneIn_ = 1;
    std::uint64_t reads_ = 0;
    std::uint64_t checks_ = 0;
    std::vector<VertexId> nbrs_;
    // The reference BFS's marks, buffers and marked vertices, kept across checks (a check undoes
    // its marks afterwards) so that a check allocates nothing.
    VertexMap<Mark> ref_;
    SweepBuffers refBuffers_;
    std::vector<VertexId> refMarked_;
};

}  // namespace sensorplan
