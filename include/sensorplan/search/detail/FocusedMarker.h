#pragma once
/// @file Focused incremental marking: LPA* / D* Lite over the marks, guided toward the vertex asked about.
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "sensorplan/graph/GridGeometry.h"
#include "sensorplan/graph/MixedRadixIds.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/VertexMap.h"
#include "sensorplan/search/detail/BucketQueue.h"
#include "sensorplan/search/detail/GridKeyIndex.h"
#include "sensorplan/search/detail/StackBucketQueue.h"

namespace sensorplan {

/// Marks computed only as far as the next answer needs: a backward LPA* from the goals with the
/// heuristic h(x) = graph.distanceLowerBound(x, t) toward the vertex t whose lowest neighbour is
/// asked for (the agent), repaired incrementally when knowledge changes, with D* Lite's key
/// modifier km when t moves. Answers are exact: the same as ScratchMarker's, read for read.
///
/// Per vertex s: g(s), the mark computed so far, and rhs(s), its one-step look-ahead: 0 for a
/// markable active goal, infinity for a vertex the policy does not mark, otherwise
/// min over live markable neighbours x of g(x) + 1. s is consistent when g(s) = rhs(s); every
/// inconsistent vertex is in the queue with key k(s) = min(g, rhs)(s) + H(s), H(s) = h(s, t) + km.
/// Keys are kept in slots 2 k + (g > rhs): at equal key the underconsistent vertices (g < rhs,
/// whose marks must be raised) come before the overconsistent ones (g > rhs, whose marks can be
/// lowered). A bucket queue by slot, LIFO inside a slot: an addressable one (one entry per
/// vertex), or on scattered-id graphs one of plain items (vertex, min(g, rhs), stamp) where a
/// vertex's current item is the one whose stamp its state holds and an item whose vertex changed
/// key since is dropped when it comes to the top (T below is then the lowest slot of any item,
/// or off grids the lowest bound slot + 2 sigma of the key generations below: either way never
/// above the lowest current key, which is all the proof needs). LIFO: on
/// the plateau of equal keys that an L1 heuristic gives in free space, the last vertex pushed is
/// the deepest one (largest g), so the search runs straight to the agent instead of sweeping the
/// box between goal and agent (which smaller-g-first order, D* Lite's k2, would do). The
/// addressable queue (grids and small lattices) orders its lowest slot by H first, smaller first,
/// then LIFO: the same idea made explicit, and needed once a repair reopens a plateau whose
/// vertices were pushed in no useful order.
///
/// On a plain grid a query that runs past kStallExpansions expansions (the target is in a pocket:
/// its candidates' marks are above every Manhattan key nearby, so the plain heuristic leaves a
/// plateau of up to the whole grid below their keys) switches to the pocket heuristic: h(x) =
/// D(x), the breadth-first distance from the candidates over live markable edges, up to a radius
/// r, and r + |x - L|_1 beyond, L the layer D = r (doubled at each further stall, up to
/// kPocketMaxRadius). It is admissible and consistent (see FocusedMarker.cpp), and the switches
/// keep stored keys lower bounds by raising km: + 1 into the pocket, + 0 to a larger one, and
/// on leaving it (the next query) + the largest h_pocket(x) - h(x, t), bounded over its window.
///
/// Why the answers are exact. Let d(s) be the true mark (BFS distance from the active goals over
/// live edges through markable vertices, infinity if none). The stored key of a queued vertex is
/// never above its current key: when t moves from t0 to t1, km grows by h(t0, t1) and
/// h(s, t0) <= h(s, t1) + h(t1, t0) (h is a metric); a vertex is re-pushed whenever min(g, rhs)
/// changes. Let T be the lowest stored key in the queue (infinity when empty), so every
/// inconsistent vertex has a current key >= T; and H is consistent (H(x) <= H(y) + 1 for
/// neighbours), because h is.
///  (L1) d(s) + H(s) < T  =>  s is consistent and g(s) <= d(s). Induction on d(s): a goal has
///       rhs 0, so inconsistent it would have key H(s) < T. Otherwise the predecessor p of s on
///       a shortest path has d(p) + H(p) <= d(s) + H(s) < T, so g(p) <= d(p) and
///       rhs(s) <= d(s); inconsistent, s would have key <= rhs(s) + H(s) < T.
///  (L2) s consistent, g(s) finite, and g(s) + H(s) < T, or = T with no underconsistent vertex
///       of key T (the lowest slot is odd)  =>  g(s) = d(s). g(s) >= d(s) by induction on g:
///       g(s) = rhs(s) = g(q) + 1 for a live markable neighbour q with g(q) + H(q) <= g(s) + H(s);
///       q is consistent (overconsistent its key would be < T, underconsistent <= T, and strictly
///       below T when g(s) + H(s) < T), so g(q) >= d(q) and g(s) >= d(s). And d(s) < g(s) would
///       give d(s) + H(s) < T, so g(s) <= d(s) by (L1).
///  (L3) s overconsistent with key T and no underconsistent vertex of key T  =>  rhs(s) = d(s):
///       rhs(s) = g(q) + 1 with q as in (L2) exact, so rhs(s) >= d(s); d(s) < rhs(s) would put
///       s under (L1), which makes it consistent.
/// Hence a popped overconsistent vertex gets its true mark (it is at the lowest slot, odd, and
/// its key is checked current before it is expanded), and since knowledge only ever loses edges,
/// markable vertices and goals between resets, true marks never decrease: every finite g(s) is a
/// lower bound of d(s) from then on. A vertex s that (L2) or (L3) does not settle is bounded
/// below by d(s) >= T - H(s) (the contrapositive of (L1)), by d(s) >= g(s) when g(s) is finite,
/// by d(s) >= min over active goals of h(goal, s) (h is admissible), and by a bounded
/// breadth-first search around s over live markable edges: a shortest goal path to s either
/// meets a goal within distance r - 1 or crosses the layer at distance r at some x, so
/// d(s) >= min(nearest goal met, min over the layer of r + bound(x)) for every r; a component
/// exhausted without a goal proves s unmarkable (pockets walled off by the P-DFS tree).
///
/// The stopping rule of lowestNeighbor(v) (t = v, so H(w) <= km + 1 for a neighbour w; km with
/// the pocket heuristic): the
/// markable live neighbours are split into settled ones (exact marks) and the others (lower
/// bounds). Let best be the lowest settled mark, the first in graph order on ties. The answer
/// is known when every unsettled neighbour before best's in graph order has a bound > best and
/// every one after it a bound >= best: none of them can then beat best or tie with it earlier.
/// When the queue is empty every vertex is consistent and exact, and no finite mark among the
/// neighbours proves that none can be marked. Otherwise the queue's top is expanded and the
/// rule tested again (only when T or a neighbour's state changed). So ties among neighbours are
/// resolved as soon as the neighbour that wins is settled, without sweeping the plateau.
///
/// Events: a closed edge re-derives rhs of an end that it supported; a vertex entering the P-DFS
/// tree becomes unmarkable at once (g = rhs = infinity, as if all its edges closed) and its
/// dependants re-derive rhs; a retired goal re-derives its rhs; reset() starts over.
///
/// Partial expansion (PEA*, Yoshizumi et al. 2000; lattices past Knowledge's record of 16
/// directions, partial_): an overconsistent u expanded at the top T (a slot) offers g(u) + 1 only
/// to the neighbours s whose key as such, g(u) + 1 + H(s), is at most T (toward the target); the
/// others (in graph order, the first 32) get one deferred item of u's, tag g(u) | kDeferTag, stamp
/// the mask of them, at their least key, and u the flag kDeferFlag (counted in deferred_). When
/// it surfaces (with g(u) unchanged) the masked neighbours at the top are offered, and u is queued
/// again for the rest. Invariant: for every u with finite g and every live neighbour s, either
/// rhs(s) <= g(u) + 1 or u's current deferral masks s under a key <= g(u) + 1 + H(s). So rhs* =
/// min(rhs, the deferred offers) is LPA*'s one-step look-ahead, stored rhs >= rhs*, and (L1)-(L3)
/// hold for rhs*: a vertex whose stored rhs is above rhs* has a deferred offer of key <= rhs* + H
/// in the queue, so T <= that key, and settled() (g + H < T, or = T) or the (L3) test in decide()
/// (rhs + H = T) cannot hold for it on the stored values; an unstored candidate reads g = rhs =
/// infinity, whose bounds (T - H, goal distance, localBound()) need only d(s) >= T - H. The
/// deferral ends when g(u) changes (an expansion, under: g = infinity; over again: all neighbours
/// offered or deferred anew; a tree entry): the old items' tags no longer match and are dropped. A
/// closed edge needs nothing (the offer reads the live neighbours when it is made), nor does a
/// raised rhs(u) (g(u) stays until u is expanded). A re-key (the target moved, km grew) puts a
/// deferred item at g(u) + H(u), a lower bound of its neighbours' keys (H is consistent), and when
/// that is at the top the offer computes the exact ones: so the lanes' sigma bound and the key
/// epochs stay lower bounds. The marks, hence every answer, are LPA*'s; pops and expansions differ.
class FocusedMarker : public Marker {
  public:
    FocusedMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy);

    void reset() override;
    void onEdgeClosed(VertexId u, VertexId v) override;
    void onTreeEntered(VertexId v) override;
    void onGoalsRetired(const std::vector<VertexId>& vertices) override;
    std::optional<MarkedNeighbor> lowestNeighbor(VertexId v) override;

    /// The mark computed for @p v so far (kUnmarked when none): a lower bound of its true mark,
    /// exact where the search has settled it.
    Mark mark(VertexId v) const;
    /// Queue pops that expanded a vertex (for measurements).
    std::uint64_t expansions() const { return expansions_; }
    /// Vertices the local searches behind the lower bounds have visited (for measurements).
    std::uint64_t localVisits() const { return localVisits_; }
    /// Queue items handled: pops (the ones that only re-queued a top whose key had grown included)
    /// and the items each compaction of the stacked queue reads (AdaptiveMarker's work measure).
    std::uint64_t pops() const { return pops_; }
    /// Expansions of the last lowestNeighbor() call.
    std::uint64_t queryExpansions() const { return queryExpansions_; }
    /// Distinct vertices written since the last reset() (the region the marks have reached).
    std::uint64_t touchedSinceReset() const { return touchedCount_; }
    /// Vertices in the queue or pending (the inconsistent ones), and the ones holding a deferred item.
    std::size_t queued() const { return queued_ + deferred_; }
    /// Queue items held, the ones no longer current included: on grids queued() less the pending
    /// goals; on scattered-id graphs at most 3 queued() + the floor + 1 (compaction).
    std::size_t queueItems() const { return stacked_ ? stacks_.size() : queue_.size(); }
    /// Items no longer current that the stacked queue may hold before it is compacted.
    static constexpr std::size_t kCompactFloor = std::size_t{1} << 16;
    /// Sets that floor (tests: to see compaction on small graphs).
    void setCompactFloor(std::size_t items) { compactFloor_ = items; }
    /// Expansions after which a query on a grid counts as stalled (kStallExpansions by default;
    /// tests set it low so that the pocket heuristic runs on small grids).
    static constexpr std::uint64_t kStallExpansions = 1024;
    /// Partial expansion (below) on or off; on by default on lattices of more than 8 joints (tests:
    /// on any scattered-id graph off grids). Call before the first query.
    void setPartialExpansion(bool on) { partial_ = on && generational_; }
    void setStallExpansions(std::uint64_t expansions) { stallExpansions_ = std::max<std::uint64_t>(1, expansions); }

  private:
    static constexpr Mark kInf = std::numeric_limits<Mark>::max() / 4;
    static constexpr std::int32_t kNoEntry = BucketQueue::kNone;
    enum : std::uint32_t {
        kGoalFlag = 1,
        kWatchFlag = 2,
        kTouchedFlag = 4,
        kPendingFlag = 8,
        kDeferFlag = 16,      // a deferred item of the vertex's is queued (partial expansion, below)
        kDeferEndedFlag = 32  // it defers no more (endDeferral()); StoredState keeps flags bits 0-5
    };
    struct State {  // 16 bytes, no padding
        Mark g = kInf;
        Mark rhs = kInf;
        // The vertex's queue entry (BucketQueue) or its current item's stamp (StackBucketQueue);
        // kNoEntry when it is consistent (not queued).
        std::int32_t entry = kNoEntry;
        // 32 bits, not 8: a 13-byte State was copied as two overlapping 8-byte moves through the
        // stack, a failed store-to-load forwarding on every write (most of write()'s time).
        std::uint32_t flags = 0;
    };
    /// A State as a hashed states_ holds it, 12 bytes: g and rhs lie in [0, kInf] = [0, 2^29 - 1] (finite
    /// marks stay below kInf: slotOf() refuses keys past 31 bits), so each takes 29 bits of a
    /// word and the flags (6 bits) the 3 bits left in each. On the 15-link horn, 296 K vertices
    /// in a table of 512 K slots: 20-byte slots (with the key) where 16-byte states made 24.
    struct StoredState {
        std::uint32_t gFlags;    // g, then flags bits 0-2 from bit kMarkBits up
        std::uint32_t rhsFlags;  // rhs, then flags bit 3 and up
        std::int32_t entry;
    };
    static constexpr unsigned kMarkBits = 29;
    static constexpr std::uint32_t kMarkMask = (std::uint32_t{1} << kMarkBits) - 1;
    static_assert(kInf == static_cast<Mark>(kMarkMask), "marks in [0, kInf] take kMarkBits bits");
    static StoredState stored(const State& s) {
        return StoredState{static_cast<std::uint32_t>(s.g) | s.flags << kMarkBits,
                           static_cast<std::uint32_t>(s.rhs) | (s.flags >> (32 - kMarkBits)) << kMarkBits, s.entry};
    }
    static State loaded(const StoredState& p) {
        return State{static_cast<Mark>(p.gFlags & kMarkMask), static_cast<Mark>(p.rhsFlags & kMarkMask), p.entry,
                     (p.gFlags >> kMarkBits) | (p.rhsFlags >> kMarkBits) << (32 - kMarkBits)};
    }
    /// The states by vertex: a dense map of States (grids, small lattices), or on scattered ids a
    /// hashed map of StoredStates growing in place (HashGrowth::InPlace). (Stored 12 bytes, the
    /// dense states of a focused coverage of a 1024^2 grid took 4 MiB less and 4% more time.)
    class StateMap {
      public:
        StateMap(const Graph& graph, const State& defaultValue)
            : dense_(graph, defaultValue),
              hashed_(dense_.dense() ? 0 : graph.idBound(), stored(defaultValue), VertexStorage::Hashed) {}
        State get(VertexId v) const { return dense_.dense() ? dense_.get(v) : loaded(hashed_.get(v)); }
        void set(VertexId v, const State& s) {
            if (dense_.dense())
                dense_.set(v, s);
            else
                hashed_.set(v, stored(s));
        }
        bool dense() const { return dense_.dense(); }
        void clear() { dense_.dense() ? dense_.clear() : hashed_.clear(); }

      private:
        VertexMap<State> dense_;                              // (empty, hashed, when the ids are scattered)
        VertexMap<StoredState, HashGrowth::InPlace> hashed_;  // (empty when dense_ is dense)
    };
    struct Candidate {
        VertexId vertex = kNoVertex;
        std::int64_t h = 0;       // H(w) = h(w, t) + km
        std::int64_t hGoal = -1;  // min over active goals of h(goal, w), -1 until computed
        bool settled = false;     // decide(): the mark is known exactly
        std::int64_t value = 0;   // decide(): the exact mark when settled, else a lower bound
        // The last local search around w: its budget (0: none yet), T and expansion count then, result.
        std::uint64_t localBudget = 0;
        std::int64_t localTop = 0;
        std::uint64_t localAt = 0;
        std::int64_t localValue = 0;
    };

    /// slotOf()'s throw, out of line so that slotOf() inlines into the expansion loop.
    [[noreturn]] [[gnu::noinline, gnu::cold]] static void keyOutOfRange(VertexId v);
    State state(VertexId v) const { return states_.get(v); }
    /// Stores @p s (records first touches; a write to a watched neighbour dirties the answer).
    void write(VertexId v, State s);
    /// write()'s first touch of @p v: lists it for reset() (out of line, rare).
    [[gnu::noinline]] void recordTouch(VertexId v);
    /// Re-queues @p v after its g or rhs changed (or drops it from the queue when consistent).
    void update(VertexId v, State s);
    Mark computeRhs(VertexId v);
    std::int64_t heuristic(VertexId v) const;
    /// graph.distanceLowerBound(a, b), inline on a grid (Graph::gridGeometry()) or lattice.
    std::int64_t distance(VertexId a, VertexId b) const;
    /// The queue slot 2 (base + H(v)) + (overconsistent ? 1 : 0), base = min(g, rhs).
    /// @throws std::overflow_error when it does not fit 31 bits
    std::uint32_t slotOf(VertexId v, std::int64_t base, bool overconsistent) const;
    std::uint32_t slotOf(VertexId v, std::int64_t base, std::int64_t h, bool overconsistent) const;
    std::uint32_t slotOf(VertexId v, const State& s) const;

    /// Pops the top (the queue is not empty) and expands it, or re-queues it when its key is out of date.
    void expandTop();
    void retarget(VertexId t);
    /// Restarts the key arithmetic at km = 0 (keys lower bounds with h = 0) so keys never overflow.
    void rebase();
    /// The queue's lowest slot (queue_), or the lowest bound of any item in stacks_ (the lowest
    /// over the generations of slot + 2 sigma, below). @pre queued_ > 0
    std::uint32_t topSlot() {
        if (!pending_.empty()) releasePending();
        return stacked_ ? lowestBound().first : queue_.topSlot();
    }
    /// Moves the pending goals (below) whose key may be at or below the queue's top into the queue.
    void releasePending();
    /// stacks_: re-queues the current items only (at slotOf() when @p rekey, else where they
    /// were) under fresh stamps from 0: rebase(), and when the stamps run out. (Re-keyed by
    /// rebase() with h = 0, their slots are lower bounds under no epoch's H: kNoEpoch.)
    void rebuildStacks(bool rekey);
    /// stacks_: drops the items that are not current.
    void compactStacks();
    /// stacks_: queues a new current item for @p v (its state @p s gets the item's stamp), whose
    /// vertex field is @p word: v, or its packed digits (packed_).
    void pushItem(VertexId v, State& s, std::uint32_t slot, std::uint64_t epoch, std::uint64_t word);
    /// ... into stacks_'s lane @p lane (rebuildStacks(): the lane it came from).
    void pushItem(VertexId v, State& s, std::uint32_t slot, std::uint64_t epoch, std::uint64_t word, std::size_t lane);
    /// The vertex of a stacks_ item.
    VertexId itemVertex(const StackBucketQueue::Item& item) const {
        return packed_ ? radix_->unpack(item.vertex) : item.vertex;
    }
    /// heuristic() of the vertex whose packed digits are @p word, read from hTable_. @pre packed_
    std::int64_t packedHeuristic(std::uint64_t word) const {
        std::int64_t h = 0;
        for (const PackedDigit& d : hDigits_) h += hTable_[d.offset + ((word >> d.shift) & d.mask)];
        return h;
    }
    /// Sets up hDigits_ and hTable_ (the constructor; packed_ false when the table would be too large).
    void packDigits();
    /// Fills hTable_ for the target's digits (retarget()), with zeros when there is no target.
    void tabulateHeuristic();
    /// Whether the answer for the current candidates is known; fills @p out when it is.
    bool decide(std::optional<MarkedNeighbor>& out);
    /// (L2) with the queue's current top (decide() sets top_, underAtTop_).
    bool settled(const State& s, std::int64_t h) const;
    /// A lower bound of the true mark of @p x: exact when settled, else T - H, g, goal distance.
    std::int64_t lowerBound(VertexId x);
    /// min over active goals of h(goal, @p v).
    std::int64_t goalDistance(VertexId v);
    /// A lower bound of @p c's true mark from a bounded breadth-first search around it (exact, or
    /// none, when its component is small); stops once the bound reaches @p need.
    std::int64_t localBound(Candidate& c, std::int64_t need);

    StateMap states_;
    const GridGeometry* grid_ = nullptr;    // the graph's grid geometry (distance()'s inline path, the pocket)
    const MixedRadixIds* radix_ = nullptr;  // or a lattice's digits, and the target's decoded (heuristic())
    std::vector<std::uint32_t> targetDigits_;
    std::uint64_t touchedCount_ = 0;  // first writes since reset()
    std::vector<VertexId> touched_;   // dense map: ever written, so reset() need not sweep it ...
    std::size_t touchedLimit_ = 0;    // ... unless it would list more than this many (dense only)
    bool clearAll_ = false;           // touched_ overflowed: reset() clears the whole map
    BucketQueue queue_;
    VertexId target_ = kNoVertex;
    std::int64_t km_ = 0;
    bool dirty_ = false;
    std::uint64_t expansions_ = 0;
    std::uint64_t localVisits_ = 0;
    std::uint64_t pops_ = 0;
    // Goal vertices for the goal-distance bound (used only while there are few of them).
    std::vector<VertexId> goalCache_;
    bool goalCacheBuilt_ = false;
    bool goalCacheStale_ = false;
    std::size_t activeGoalVertices_ = 0;
    std::vector<Candidate> candidates_;
    std::vector<VertexId> nbrs_;     // lowestNeighbor's and the events' neighbour lists
    std::vector<VertexId> expand_;   // expandTop's
    std::vector<VertexId> rhsNbrs_;  // computeRhs's
    std::vector<BucketQueue::Handle> rebaseScratch_;
    // Scattered-id graphs (lattices of 3+ joints) queue into stacks_, the others into queue_:
    // StackBucketQueue is twice as fast where most keys go stale (an arm: re-queueing is most of
    // the work), BucketQueue twice as fast where keys are mostly lowered (a grid); see their files.
    bool stacked_ = false;
    // On a lattice whose digits fit a word (MixedRadixIds::packable(): 7 joints of 31 steps, 10,
    // 12 of 32) stacks_'s items hold the vertex's packed digits, not its id: re-keying an item
    // whose key went stale (most of the work on an arm) then reads its H from a table per digit
    // with a shift and a mask each, where decoding the id's digits cost two multiplications each
    // (a fifth of the 7-link horn's time). The key epochs below serve the other lattices.
    bool packed_ = false;
    // packed_: H as a sum over fields of one or two adjacent digits (their bits side by side in
    // the packed word): field f's term, the digits' digitDistance() to the target's, at
    // hTable_[offset_f + the field's bits]. Pairs halve the lookups of a re-key (most of the
    // marker's time on the horn) for a table of at most kPairTableLimit entries (10 links of 31
    // steps: 5 x 1024); single digits where that would be larger.
    struct PackedDigit {
        unsigned shift;
        std::uint64_t mask;
        std::size_t offset;
        std::size_t first;  // its first digit ...
        std::size_t count;  // ... and how many (1 or 2)
        unsigned lowBits;   // the first digit's bits
    };
    std::vector<PackedDigit> hDigits_;
    std::vector<std::uint16_t> hTable_;
    std::vector<std::uint32_t> tabulatedFor_;               // the target digits hTable_ holds (tabulateHeuristic())
    bool tabulatedNone_ = true;                             // hTable_ holds zeros (no target)
    static constexpr std::size_t kPairTableLimit = 16384;   // (32 KiB)
    static constexpr std::size_t kPackedTableLimit = 4096;  // packed_ only up to this many entries (8 KiB)
    StackBucketQueue stacks_;
    struct Requeue {
        std::uint32_t slot;
        VertexId vertex;
        std::uint64_t epoch;
        std::size_t lane;
        bool deferred;       // a deferred item (else the vertex's current one) ...
        std::uint32_t mask;  // ... and its deferred neighbours
    };
    // Key generations (stacks_, off grids): the items are kept in one lane of stacks_ per
    // generation, the run of queries between two moves of the target in which they were keyed (or
    // merged, below). A generation remembers km and the target when its items were keyed; since
    // then the target walked a path of length km_ - km from there to target_, so every item's
    // key grew by at least sigma = km_ - km - h(that target, target_) (the triangle inequality:
    // h(s, t) >= h(s, t0) - h(t0, t)), which is the agent's detour since. A lane's items are
    // bounded below by their slot + 2 sigma, so the queue's top T is the lowest such bound, and an
    // item whose key went stale by more than the agent's detour is not re-keyed until T reaches
    // it (on the horn's lattice, where the agent's failed moves and detours made over a million
    // re-keys, most items' keys had grown by more). Pushes go into the newest generation; past
    // kGenerations the two adjacent ones that lose the least bound are merged (lanes spliced), and
    // a change of H that is no plain move (rebase(), reset(), the pocket) forgets every sigma.
    struct Generation {
        std::size_t lane = 0;
        std::int64_t km = 0;
        VertexId target = kNoVertex;
        std::uint64_t word = 0;  // packed_: the target's packed digits (sigma's h from hTable_)
        bool valid = false;      // km and target bound its items (false: sigma stays 0)
        // The key epoch all its items' slots were computed in (kNoEpoch: unknown, or several): the
        // items carry none (16 bytes: on an arm most of the marker's time is writing them).
        std::uint64_t epoch = std::numeric_limits<std::uint64_t>::max();
        std::int64_t sigma = 0;  // km_ - km - h(target, target_), at the last plain move
    };
    static constexpr std::size_t kGenerations = 32;
    bool generational_ = false;     // stacked_ off grids
    bool partial_ = false;          // partial expansion (generational_ only)
    std::vector<Generation> gens_;  // oldest first; the last one is the newest (pushes go there)
    // lowestBound() over the generations but the newest (which pushes change), kept until one of
    // them changes: a pop from one, a merge, new sigmas, a compaction or rebuild.
    mutable bool oldDirty_ = true;
    mutable std::uint64_t oldBound_ = 0;
    mutable std::size_t oldLane_ = 0;
    /// The lowest bound over the generations' lanes and the lane that has it. @pre !stacks_.empty()
    std::pair<std::uint32_t, std::size_t> lowestBound() const;
    /// A plain move of the target (km_ and target_ already updated): new sigmas, a new generation.
    void openGeneration();
    /// H changed otherwise: every generation's sigma is 0 from now, and a fresh one receives pushes.
    void forgetGenerations();
    /// The generations back to one, over an empty queue (reset()).
    void clearGenerations();
    /// The generation of stacks_'s lane @p lane. @pre one holds it
    Generation& generationOf(std::size_t lane) {
        if (gens_.back().lane == lane) return gens_.back();
        return *std::find_if(gens_.begin(), gens_.end(), [lane](const Generation& g) { return g.lane == lane; });
    }
    /// Items keyed in @p epoch are about to join lane @p lane: its generation's epoch is that one
    /// when the lane is empty, else none unless it is the same.
    void keyedIn(std::size_t lane, std::uint64_t epoch) {
        Generation& g = generationOf(lane);
        if (stacks_.laneSize(lane) == 0) {
            g.epoch = epoch;
        } else if (g.epoch != epoch) {
            g.epoch = kNoEpoch;
        }
    }
    std::vector<Requeue> stackScratch_;  // rebuildStacks()'s current items
    // Key epochs (stacks_): epoch_ grows whenever H changes (the target moves, km is rebased, the
    // pocket heuristic switches); an item's epoch says under which H its slot was computed, so an
    // item of this epoch is current without computing H, and one of a recent epoch whose target
    // and km are remembered (plain moves of a lattice target since) is re-keyed from the digits
    // where that target and the current one differ: slot + 2 (km's growth + h's change on them).
    static constexpr std::uint64_t kNoEpoch = std::numeric_limits<std::uint64_t>::max();
    static constexpr std::size_t kEpochsKept = 64;
    struct KeyEpoch {
        std::uint64_t epoch = kNoEpoch;  // kNoEpoch: not remembered
        std::int64_t km = 0;
        std::vector<std::uint32_t> digits;  // the target's
        std::vector<std::size_t> changed;   // the digits where the current target's differ
    };
    std::uint64_t epoch_ = 0;
    std::vector<KeyEpoch> epochs_ = std::vector<KeyEpoch>(kEpochsKept);  // by epoch % kEpochsKept
    /// H changed: a new epoch, remembered on a lattice; the earlier ones are forgotten unless
    /// @p plainMove (the target moved, km grew by the distance: what currentSlot() follows).
    void keysChanged(bool plainMove = false);
    /// Remembers epoch_ (a lattice target's digits and km) and updates the others' changed digits.
    void recordEpoch();
    /// The current slot of a stacks_ item at @p slot (its key grows, never falls, as H changes).
    /// @p epoch: the one its slot was computed in (its generation's; kNoEpoch when unknown).
    std::uint32_t currentSlot(const StackBucketQueue::Item& item, std::uint32_t slot, std::uint64_t epoch) const;
    std::size_t queued_ = 0;    // vertices with an entry or a current item (the inconsistent ones)
    std::size_t deferred_ = 0;  // vertices with kDeferFlag (a deferred item of theirs is in stacks_)
    // Partial expansion (generational_ only): a deferred item's tag is g(u) | kDeferTag.
    static constexpr std::uint32_t kDeferTag = std::uint32_t{1} << 31;
    /// Whether the queue holds nothing that proves anything (no inconsistent vertex, no deferral).
    bool queueEmpty() const { return queued_ + deferred_ == 0; }
    /// Whether the deferred item @p item (its vertex @p u, state @p su) is u's current deferral.
    static bool deferralCurrent(const State& su, const StackBucketQueue::Item& item) {
        return (su.flags & kDeferFlag) && static_cast<std::uint32_t>(su.g) == (item.tag & ~kDeferTag);
    }
    /// u's deferral ends: its mask offered, or (@p gChanged) g(u) changed with its item maybe queued, current again
    /// were u to defer at that g later (its last offer would end the new deferral): u then defers no more until
    /// reset().
    void endDeferral(State& su, bool gChanged) {
        if (!(su.flags & kDeferFlag)) return;
        su.flags &= ~static_cast<std::uint32_t>(kDeferFlag);
        if (gChanged) su.flags |= kDeferEndedFlag;
        --deferred_;
    }
    /// Offers u's contribution g(u) + 1 (u consistent at g(u) finite) to its live neighbours:
    /// the ones whose key would be at most @p upTo (a slot) now, the others deferred under one
    /// item of u's (generational_; elsewhere @p upTo is ignored and every neighbour is offered).
    /// @p among: the neighbours (bits by index in graph order) offered or deferred again; past
    /// kDeferBits every neighbour is offered.
    void offerToNeighbors(VertexId u, std::uint32_t upTo, std::uint32_t among);
    /// Pushes u's deferred item at @p slot, for the neighbours @p mask.
    void pushDeferred(VertexId u, const State& su, std::uint32_t slot, std::uint32_t mask);
    static constexpr std::size_t kDeferBits = 32;  // (a deferred item's stamp holds its mask)
    /// H(@p s) for a neighbour s of @p u, H(u) = @p hu, u's digits in uDigits_ (lattices): from
    /// the one digit they differ in, found by the difference of their ids (steps_).
    std::int64_t neighborHeuristic(VertexId u, std::int64_t hu, VertexId s) const;
    /// Sets up steps_ (the constructor, lattices).
    void tabulateSteps();
    // The differences of ids between lattice neighbours, sorted: digit j one up or down, or
    // round from its top to 0 or back (kAmbiguous: two digits' steps share the difference).
    struct Step {
        enum Kind : std::uint8_t { kUp, kDown, kToTop, kToZero, kAmbiguous };
        std::int64_t delta;
        std::size_t digit;
        Kind kind;
    };
    std::vector<Step> steps_;
    std::vector<std::uint32_t> uDigits_;  // offerToNeighbors()'s u's digits
    std::vector<std::size_t> offered_;    // offerToNeighbors() scratch: the indices offered ...
    std::vector<VertexId> liveScratch_;   // ... and the live neighbours
    /// Compacts stacks_ when the items no longer current pass the floor and twice the live ones.
    void compactIfStale();
    /// Whether a stacks_ item is current: its vertex's queue item, or its current deferral.
    bool current(const StackBucketQueue::Item& item) const {
        const State s = state(itemVertex(item));
        return item.tag & kDeferTag ? deferralCurrent(s, item) : s.entry == item.stamp;
    }
    std::int32_t nextStamp_ = 0;  // the next item's stamp
    std::size_t compactFloor_ = kCompactFloor;
    std::int64_t top_ = 0;               // decide(): the lowest key in the queue (T), and whether an
    bool underAtTop_ = false;            // underconsistent vertex has it
    std::uint64_t queryExpansions_ = 0;  // expansions in the current lowestNeighbor()
    std::vector<VertexId> localSeen_, localFrontier_, localNext_, localNbrs_;  // localBound()'s
    std::vector<std::size_t> localUsed_;                    // the slots of localSeen_ the last localBound() filled
    std::unique_ptr<VertexMap<std::uint32_t>> localStamp_;  // dense states: localBound()'s seen stamps ...
    std::uint32_t localEpoch_ = 0;                          // ... this call's stamp

    // The pocket heuristic (grids; see heuristic()): exact distances from the candidates over
    // live edges through markable vertices up to `radius`, Manhattan beyond, tabulated over the
    // window of cells within radius + 1 of the target.
    struct Pocket {
        std::int64_t radius = 0;
        std::int64_t x0 = 0, y0 = 0, width = 0, height = 0;  // the window
        std::vector<std::int32_t> table;                     // per window cell: its heuristic value
        std::vector<std::int32_t> edge;  // per window cell: Manhattan distance to the layer at `radius`
    };
    /// Builds into @p p the pocket heuristic of @p radius from the candidates of the target.
    /// @return false when their component ends within the radius (nothing to gain).
    bool buildPocket(Pocket& p, std::int64_t radius);
    [[gnu::noinline]] std::int64_t pocketValue(const Pocket& p, VertexId v) const;
    /// (column, row) of a grid vertex, without a division.
    std::pair<std::int64_t, std::int64_t> gridCell(VertexId v) const {
        const auto row = static_cast<std::int64_t>(grid_->rowOf(v));
        return {static_cast<std::int64_t>(v) - row * static_cast<std::int64_t>(grid_->width()), row};
    }
    /// A query past stallAt_ expansions: grows the pocket, and the next stall at twice as many.
    void onStall();
    /// Switches to the pocket heuristic, or to one of twice its radius (none past kPocketMaxRadius).
    void growPocket();
    /// Leaves the pocket heuristic for the plain one towards @p t, raising km so stored keys stay
    /// lower bounds.
    void leavePocket(VertexId t);
    static constexpr std::int64_t kPocketMinRadius = 4;
    static constexpr std::int64_t kPocketMaxRadius = 64;
    std::uint64_t stallExpansions_ = kStallExpansions;
    bool pocketOn_ = false;
    Pocket pocket_, pocketNext_;
    std::uint64_t stallAt_ = kStallExpansions;  // queryExpansions_ at which the query is taken as stalled
    std::vector<std::int32_t> pocketDist_;

    // Parked vertices (grids): inconsistent vertices held out of queue_ (flag kPendingFlag,
    // counted in queued_): the goals reset() sets, and a top expandTop() finds keyed too low. Kept
    // in queue_, each would come to the top again every h moves of the target only to be re-keyed
    // (coverage's goals and the marks it leaves behind: N^1.5 re-keys on open maps). pending_
    // gives the lowest current key among them, 2 (min(g, rhs) + d + km) + (g > rhs) with d the
    // Manhattan distance to the target (the pocket heuristic: d - 1, a lower bound), and
    // topSlot() releases the vertex of that key into queue_ while it is not above queue_'s top;
    // any update() of a parked vertex releases it too.
    GridKeyIndex pending_;
    VertexId nearTarget_ = kNoVertex;  // the target lowKey_ is for (kNoVertex: none)
    std::int64_t lowKey_ = 0;          // a lower bound of the parked keys (less 2 km) towards it
    std::vector<VertexId> released_;   // releasePending()'s
    /// A parked vertex's weight in pending_: 2 min(g, rhs) + (g > rhs).
    static std::uint32_t parkWeight(const State& s) {
        return static_cast<std::uint32_t>(2 * std::min(s.g, s.rhs) + (s.g > s.rhs ? 1 : 0));
    }
    /// Parks @p v (state @p s, out of queue_).
    void park(VertexId v, State s);
    /// update()'s: @p v, parked, leaves pending_ (update() then queues it).
    void dropPending(VertexId v, State& s);
    std::vector<VertexId> pocketFrontier_, pocketNext2_, pocketNbrs_;
};

inline void FocusedMarker::write(VertexId v, State s) {
    if (!(s.flags & kTouchedFlag)) {
        s.flags |= kTouchedFlag;
        recordTouch(v);
    }
    if (s.flags & kWatchFlag) dirty_ = true;
    states_.set(v, s);
}

inline std::int64_t FocusedMarker::heuristic(VertexId v) const {
    if (target_ == kNoVertex) return 0;
    if (pocketOn_) return pocketValue(pocket_, v);
    if (radix_ != nullptr) return static_cast<std::int64_t>(radix_->distance(v, targetDigits_.data()));
    return distance(v, target_);
}

inline std::uint32_t FocusedMarker::slotOf(VertexId v, std::int64_t base, std::int64_t h, bool overconsistent) const {
    const std::int64_t slot = 2 * (base + h + km_) + (overconsistent ? 1 : 0);
    if (slot >= std::numeric_limits<std::int32_t>::max()) keyOutOfRange(v);
    return static_cast<std::uint32_t>(slot);
}

inline std::uint32_t FocusedMarker::slotOf(VertexId v, std::int64_t base, bool overconsistent) const {
    return slotOf(v, base, heuristic(v), overconsistent);
}

inline std::uint32_t FocusedMarker::slotOf(VertexId v, const State& s) const {
    return slotOf(v, std::min(s.g, s.rhs), s.g > s.rhs);
}

inline std::int64_t FocusedMarker::distance(VertexId a, VertexId b) const {
    if (grid_ != nullptr) return static_cast<std::int64_t>(grid_->manhattan(a, b));
    if (radix_ != nullptr) return static_cast<std::int64_t>(radix_->distance(a, b));
    return static_cast<std::int64_t>(knowledge_.graph().distanceLowerBound(a, b));
}

}  // namespace sensorplan
