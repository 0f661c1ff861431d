#include "sensorplan/search/detail/FocusedMarker.h"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>

namespace sensorplan {
namespace {
constexpr std::int64_t kNoTop = std::numeric_limits<std::int64_t>::max();
/// km above this is folded back to 0 (rebase()), so slots 2 (mark + h + km) + 1 stay in 32 bits
/// and the queue's per-slot table small (a rebase costs one pass over the queue).
constexpr std::int64_t kRebaseKm = std::int64_t{1} << 22;
/// The goal-distance bound scans the active goals; with more than this many it is not used.
constexpr std::size_t kGoalBoundLimit = 64;
/// ... and inside the local search (once per vertex) with more than this many.
constexpr std::size_t kLocalGoalLimit = 8;
/// A dense map stops listing the vertices it touched past 1/kTouchedShare of its ids (reset()
/// then refills it whole, about as cheap as clearing that many by the list).
constexpr std::uint64_t kTouchedShare = 8;
}  // namespace

void FocusedMarker::keyOutOfRange(VertexId v) {
    throw std::overflow_error("FocusedMarker: key of vertex " + std::to_string(v) + " out of range");
}

FocusedMarker::FocusedMarker(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy)
    : Marker(knowledge, goals, policy), states_(knowledge.graph(), State{}) {
    // The graph declares its traits (as SMPL's planners are handed their Heuristic*): a grid's
    // geometry or a lattice's digits give the bound inline; any other graph is asked each time.
    grid_ = knowledge.graph().gridGeometry();
    radix_ = knowledge.graph().mixedRadixIds();
    stacked_ = knowledge.graph().scatteredIds();
    generational_ = stacked_ && grid_ == nullptr;
    // Partial expansion where the lattice's degree passes Knowledge's record (more than 8 joints):
    // there a live-neighbour list costs a look-up per further direction, which deferred neighbours
    // do not pay; below it the deferred items' pops cost more than the stored vertices they save
    // (7-link horn: OSP 7% and P-DFS 21% slower, docs/PERFORMANCE.md).
    partial_ = generational_ && radix_ != nullptr && 2 * radix_->size() > Knowledge::kMaxDirections;
    if (radix_ != nullptr) tabulateSteps();
    clearGenerations();
    if (radix_ != nullptr) targetDigits_.assign(radix_->size(), 0);
    packed_ = stacked_ && radix_ != nullptr && grid_ == nullptr && radix_->packable();
    if (packed_) packDigits();
    if (grid_ != nullptr && !stacked_) pending_.init(grid_->width(), grid_->height());
    if (states_.dense()) {
        touchedLimit_ = static_cast<std::size_t>(knowledge.graph().idBound() / kTouchedShare);
        // Reserved once, kept across resets: growing it by doubling copied it and faulted fresh
        // pages at every step (about a tenth of a corner-to-corner 1024^2 plan's time).
        touched_.reserve(touchedLimit_);
    }
    reset();
}

Mark FocusedMarker::mark(VertexId v) const {
    const Mark g = state(v).g;
    return g >= kInf ? kUnmarked : g;
}

void FocusedMarker::recordTouch(VertexId v) {
    ++touchedCount_;
    // A hashed map is cleared whole (reset()), so it needs no list: listed, it grew by doubling (a
    // copy and fresh pages each time: a tenth of the 7-link horn's page faults, and on the 15-link
    // horn's lattice 8 bytes per touched vertex, twice that while it grew).
    if (clearAll_ || !states_.dense()) return;
    if (touched_.size() < touchedLimit_) {
        touched_.push_back(v);
    } else {  // most of a dense map: reset() refills it whole instead of listing it
        clearAll_ = true;
        touched_.clear();  // (its capacity kept for the next reset's list)
    }
}

void FocusedMarker::offerToNeighbors(VertexId u, std::uint32_t upTo, std::uint32_t among) {
    const Mark m = state(u).g + 1;
    const auto offer = [&](VertexId s) {
        State ss = state(s);
        if (m >= ss.rhs || (ss.flags & kGoalFlag) || !markable(s)) return;
        ss.rhs = m;
        update(s, ss);
    };
    // A deferral that ended as g(u) changed may have left its item queued, tagged with that g: were u
    // to defer again when g(u) falls back to it (a deferred offer reaching u after an underconsistent
    // expansion), the old item would be current again and its last offer would end the new deferral
    // with the new item's neighbours never offered. Such a u offers to all (kDeferEndedFlag, until reset()).
    if (!partial_ || (state(u).flags & kDeferEndedFlag)) {
        knowledge_.forEachLiveNeighbor(u, expand_, offer);
        return;
    }
    // A neighbour (of the first kDeferBits in graph order) whose key as m's overconsistent vertex
    // would be above upTo is not read (most of them on an arm would never be expanded): u's
    // deferred item stands for it, at the least such key, its bit set in the item's mask. The
    // edges' status is read only when some neighbour is offered (on a 15-link arm a live
    // neighbour list costs a look-up per direction past Knowledge's record).
    knowledge_.graph().neighbors(u, expand_);
    const std::int64_t hu = heuristic(u);
    if (radix_ != nullptr) radix_->decode(u, uDigits_.data());
    std::uint32_t least = std::numeric_limits<std::uint32_t>::max(), deferred = 0;
    offered_.clear();
    for (std::size_t i = 0; i < expand_.size(); ++i) {
        if (i < kDeferBits) {
            const std::uint32_t bit = std::uint32_t{1} << i;
            if (!(among & bit)) continue;
            const VertexId s = expand_[i];
            const std::int64_t h = neighborHeuristic(u, hu, s);
            const std::uint32_t slot = slotOf(s, m, h, true);
            if (slot > upTo) {
                least = std::min(least, slot);
                deferred |= bit;
                continue;
            }
        }
        offered_.push_back(i);
    }
    // A few offers ask for their edges one by one (a look-up each); more, for u's live list (the
    // graph's in its order, the closed ones left out), which costs a look-up per direction past
    // Knowledge's record.
    const std::size_t beyond =
        expand_.size() > Knowledge::kMaxDirections ? expand_.size() - Knowledge::kMaxDirections : 0;
    if (!offered_.empty() && offered_.size() <= beyond) {
        for (const std::size_t i : offered_)
            if (knowledge_.edge(u, expand_[i]) != EdgeStatus::Closed) offer(expand_[i]);
    } else if (!offered_.empty()) {
        knowledge_.liveNeighbors(u, liveScratch_);
        std::size_t j = 0, k = 0;
        for (std::size_t i = 0; i < expand_.size() && k < offered_.size(); ++i) {
            const bool live = j < liveScratch_.size() && liveScratch_[j] == expand_[i];
            if (live) ++j;
            if (offered_[k] != i) continue;
            ++k;
            if (live) offer(expand_[i]);
        }
    }
    State su = state(u);
    if (deferred == 0) {
        if (!(su.flags & kDeferFlag)) return;
        // (a fresh expansion's: the deferral was of an earlier g, its item may still be queued)
        endDeferral(su, among == ~std::uint32_t{0});
        write(u, su);
        return;
    }
    if (!(su.flags & kDeferFlag)) {
        su.flags |= kDeferFlag;
        ++deferred_;
        write(u, su);
    }
    pushDeferred(u, su, least, deferred);
}

inline void FocusedMarker::update(VertexId v, State s) {
    if (s.flags & kPendingFlag) dropPending(v, s);
    if (s.g == s.rhs) {
        if (s.entry != kNoEntry) {
            if (!stacked_) queue_.erase(s.entry);  // (a stacked item is simply no longer current)
            --queued_;
        }
        s.entry = kNoEntry;
    } else {
        std::uint64_t word = v;  // the stacked item's (packed: v's digits, h read from them)
        std::int64_t h;
        if (packed_) {
            word = radix_->pack(v);
            h = packedHeuristic(word);
        } else {
            h = heuristic(v);
        }
        const std::uint32_t slot = slotOf(v, std::min(s.g, s.rhs), h, s.g > s.rhs);
        const auto base = static_cast<std::uint32_t>(std::min(s.g, s.rhs));  // the entry's tag
        if (stacked_) {
            pushItem(v, s, slot, epoch_, word);
        } else if (s.entry == kNoEntry) {  // (sub h: nearer the target first among equal keys)
            s.entry = queue_.insert(v, slot, base, static_cast<std::uint32_t>(h));
            ++queued_;
        } else {
            if (queue_.slot(s.entry) != slot) queue_.move(s.entry, slot, static_cast<std::uint32_t>(h));
            queue_.setTag(s.entry, base);
        }
    }
    write(v, s);
}

void FocusedMarker::dropPending(VertexId v, State& s) {
    pending_.erase(v, [this](VertexId x) { return parkWeight(state(x)); });
    s.flags &= ~static_cast<std::uint32_t>(kPendingFlag);
    --queued_;
}

void FocusedMarker::park(VertexId v, State s) {
    s.entry = kNoEntry;
    s.flags |= kPendingFlag;
    pending_.insert(v, parkWeight(s));
    write(v, s);
    if (nearTarget_ == target_ && target_ != kNoVertex)
        lowKey_ = std::min<std::int64_t>(lowKey_, parkWeight(s) + 2 * distance(v, target_));
}

void FocusedMarker::releasePending() {
    auto weight = [this](VertexId x) { return parkWeight(state(x)); };
    if (target_ == kNoVertex) {  // (h = 0: every parked key may be the least; never met in a query)
        released_.clear();
        pending_.below(0, 0, std::numeric_limits<std::int64_t>::max(), weight, released_);
        for (const VertexId v : released_) update(v, state(v));
        return;
    }
    const auto [col, row] = gridCell(target_);
    if (nearTarget_ != target_) {
        nearTarget_ = target_;
        lowKey_ = std::numeric_limits<std::int64_t>::min();
    }
    if (queue_.empty()) {  // the least parked vertex is the top
        const auto [v, key] = pending_.nearest(col, row, weight);
        update(v, state(v));
        lowKey_ = key;
        if (pending_.empty()) return;
    }
    // Every parked vertex whose bound 2 km + key (less 2 with the pocket heuristic) is not above the top goes.
    const std::int64_t threshold = std::int64_t{queue_.topSlot()} - 2 * km_ + (pocketOn_ ? 2 : 0);
    if (threshold < lowKey_) return;
    released_.clear();
    lowKey_ = pending_.below(col, row, threshold, weight, released_);
    for (const VertexId v : released_) update(v, state(v));  // (each at its current key)
}

Mark FocusedMarker::computeRhs(VertexId v) {
    if (!markable(v)) return kInf;
    if (state(v).flags & kGoalFlag) return 0;
    Mark best = kInf;
    knowledge_.forEachLiveNeighbor(v, rhsNbrs_, [&](VertexId x) {
        const Mark g = state(x).g;
        if (g + 1 < best && markable(x)) best = g + 1;
    });
    return best;
}

void FocusedMarker::expandTop() {
    // The top's current slot from its tag (min(g, rhs)) and parity, without reading its state: D* Lite's key
    // modifier makes a key only grow when the agent moves, so a top whose current slot is higher is re-queued there,
    // and the next top looked at (stacked: here, polled as lowestNeighbor()'s loop would, while the top slot stays:
    // a re-key writes no state, so that loop would not decide() in between).
    ++pops_;
    VertexId u;
    State su;
    std::uint32_t upTo = 0;  // (stacked: the bound the top was popped at)
    if (stacked_) {
        // The generation of the lowest bound: its top slot's items are popped, the ones whose key
        // grew past that bound re-queued into the newest generation.
        const auto [bound, lane] = lowestBound();
        const std::uint32_t slot = stacks_.topSlot(lane);
        const std::uint64_t epoch = generationOf(lane).epoch;  // (its items' slots were computed then)
        StackBucketQueue::Item item;
        bool first = true;
        const auto rekey = [&](StackBucketQueue::Item& it) {
            if (!first) {
                poll();
                ++pops_;
            }
            first = false;
            if (epoch == epoch_) return slot;  // (of this epoch: its slot is current)
            return currentSlot(it, slot, epoch);
        };
        // (a stalled grid query re-keys one top, then onStall() runs; the ones re-queued are of this epoch)
        keyedIn(gens_.back().lane, epoch_);
        if (lane != gens_.back().lane) oldDirty_ = true;
        if (!stacks_.popRekeyed(rekey, item, grid_ != nullptr && queryExpansions_ >= stallAt_ ? 1 : ~std::size_t{0},
                                lane, bound, gens_.back().lane))
            return;
        u = itemVertex(item);
        su = state(u);
        upTo = std::max(slot, bound);
        if (item.tag & kDeferTag) {  // u's deferred neighbours, the ones whose key is now at the top
            if (deferralCurrent(su, item)) offerToNeighbors(u, upTo, static_cast<std::uint32_t>(item.stamp));
            return;
        }
        if (su.entry != item.stamp) return;  // u changed key since: a later item of it is current
    } else {
        if (!pending_.empty()) releasePending();
        const BucketQueue::Handle top = queue_.top();
        const std::uint32_t slot = queue_.slot(top);
        u = queue_.vertex(top);
        const std::int64_t h = heuristic(u);
        const std::uint32_t current = slotOf(u, queue_.tag(top), h, (slot & 1) != 0);
        if (current > slot) {
            if (grid_ == nullptr || pocketOn_) {  // (pocket: parked, released at once, pending_ being Manhattan's)
                queue_.move(top, current, static_cast<std::uint32_t>(h));
            } else {
                queue_.erase(top);
                park(u, state(u));
            }
            return;
        }
        su = state(u);
        queue_.erase(top);
    }
    su.entry = kNoEntry;
    --queued_;
    ++expansions_;
    ++queryExpansions_;
    if (su.g > su.rhs) {
        // Overconsistent at the lowest (odd) slot: rhs(u) is u's true mark (L3).
        su.g = su.rhs;
        write(u, su);
        if (!(su.flags & kGoalFlag)) ++marks_;  // goals' zeros were counted by reset()
        offerToNeighbors(u, upTo,
                         ~std::uint32_t{0});  // (a deferral of an earlier g ends there: its items' tags are stale)
    } else {
        // Underconsistent: u's mark is no longer supported; raise it and re-derive its dependants.
        const Mark old = su.g;
        su.g = kInf;
        endDeferral(su, true);
        update(u, su);
        knowledge_.forEachLiveNeighbor(u, expand_, [&](VertexId s) {
            State ss = state(s);
            if (ss.rhs != old + 1 || (ss.flags & kGoalFlag) || !markable(s)) return;
            const Mark rhs = computeRhs(s);
            if (rhs == ss.rhs) return;  // still supported: its key stands
            ss.rhs = rhs;
            update(s, ss);
        });
    }
}

void FocusedMarker::rebase() {
    km_ = 0;
    const VertexId t = target_;
    target_ = kNoVertex;  // h = 0: a lower bound for every target, so stored keys stay lower bounds
    if (stacked_) {
        rebuildStacks(true);
    } else {
        rebaseScratch_.clear();
        queue_.forEach([this](BucketQueue::Handle h) { rebaseScratch_.push_back(h); });
        for (BucketQueue::Handle h : rebaseScratch_) {
            const VertexId v = queue_.vertex(h);
            queue_.move(h, slotOf(v, state(v)));
        }
    }
    target_ = t;
    keysChanged();
}

void FocusedMarker::retarget(VertexId t) {
    if (pocketOn_) {
        leavePocket(t);
        if (km_ > kRebaseKm) rebase();
        return;
    }
    if (t == target_) return;
    const bool moved = target_ != kNoVertex;
    if (moved) km_ += distance(target_, t);
    target_ = t;
    if (radix_ != nullptr) radix_->decode(t, targetDigits_.data());
    if (packed_) tabulateHeuristic();
    keysChanged(moved);  // (a plain move: the earlier epochs stay remembered)
    if (km_ > kRebaseKm) rebase();
}

// ---------------------------------------------------------------------------------------------
// Events

void FocusedMarker::reset() {
    if (states_.dense() && !clearAll_) {
        for (VertexId v : touched_) states_.set(v, State{});
    } else {
        states_.clear();
    }
    touched_.clear();
    touchedCount_ = 0;
    clearAll_ = false;
    queue_.clear();
    stacks_.clear();
    clearGenerations();
    queued_ = 0;
    deferred_ = 0;
    nextStamp_ = 0;
    pending_.clear();
    nearTarget_ = kNoVertex;
    km_ = 0;  // the target is kept: keys relative to it are lower bounds for any later one
    keysChanged();
    pocketOn_ = false;  // (its distances may pass vertices markable no longer, or miss new ones)
    goalCache_.clear();
    goalCacheBuilt_ = false;
    goalCacheStale_ = false;
    const std::vector<VertexId> goals = goals_.activeGoals();
    activeGoalVertices_ = goals.size();
    for (VertexId g : goals) {
        State s = state(g);
        s.flags |= kGoalFlag;
        if (markable(g)) {
            s.rhs = 0;
            ++marks_;  // a goal's zero counts as a mark when it is set, as the other markers count it
        }
        if (s.flags & kPendingFlag) continue;               // (listed twice)
        if (s.rhs == 0 && grid_ != nullptr && !stacked_) {  // left out of the queue: see pending_
            s.flags |= kPendingFlag;
            ++queued_;
            park(g, s);
            continue;
        }
        update(g, s);
    }
}

void FocusedMarker::onEdgeClosed(VertexId u, VertexId v) {
    const State su = state(u), sv = state(v);
    // Each end re-derives its rhs when the other end's mark supported it through this edge.
    // (Only a changed rhs changes the key: an unchanged one keeps the vertex's item.)
    if (su.rhs < kInf && sv.g + 1 == su.rhs && !(su.flags & kGoalFlag)) {
        State s = su;
        s.rhs = computeRhs(u);
        if (s.rhs != su.rhs) update(u, s);
    }
    if (sv.rhs < kInf && su.g + 1 == sv.rhs && !(sv.flags & kGoalFlag)) {
        State s = state(v);  // (re-read: u's update may have renumbered the stacked queue's stamps)
        const Mark old = s.rhs;
        s.rhs = computeRhs(v);
        if (s.rhs != old) update(v, s);
    }
}

void FocusedMarker::onTreeEntered(VertexId v) {
    if (policy_ != MarkPolicy::UnvisitedOnly) return;
    State s = state(v);
    const Mark old = s.g;
    s.g = kInf;
    s.rhs = kInf;
    endDeferral(s, true);
    update(v, s);
    if (old >= kInf) return;
    knowledge_.liveNeighbors(v, nbrs_);
    for (VertexId w : nbrs_) {
        State sw = state(w);
        if (sw.rhs != old + 1 || (sw.flags & kGoalFlag) || !markable(w)) continue;
        const Mark rhs = computeRhs(w);
        if (rhs == sw.rhs) continue;
        sw.rhs = rhs;
        update(w, sw);
    }
}

void FocusedMarker::onGoalsRetired(const std::vector<VertexId>& vertices) {
    for (VertexId v : vertices) {
        State s = state(v);
        if (!(s.flags & kGoalFlag)) continue;
        s.flags &= ~static_cast<std::uint32_t>(kGoalFlag);
        --activeGoalVertices_;
        goalCacheStale_ = true;
        write(v, s);
        s.rhs = computeRhs(v);
        update(v, s);
    }
}

// ---------------------------------------------------------------------------------------------
// The query

bool FocusedMarker::settled(const State& s, std::int64_t h) const {
    if (queueEmpty()) return true;
    if (s.g != s.rhs || s.g >= kInf) return false;
    const std::int64_t key = s.g + h;
    return key < top_ || (key == top_ && !underAtTop_);  // (L2)
}

std::int64_t FocusedMarker::lowerBound(VertexId x) {
    const State s = state(x);
    const std::int64_t h = heuristic(x) + km_;
    if (settled(s, h)) return s.g;
    std::int64_t lb = top_ - h;
    if (s.g < kInf) lb = std::max<std::int64_t>(lb, s.g);
    if (activeGoalVertices_ <= kLocalGoalLimit) lb = std::max(lb, goalDistance(x));
    return lb;
}

bool FocusedMarker::decide(std::optional<MarkedNeighbor>& out) {
    const bool empty = queueEmpty();
    const std::int64_t lowest = empty ? 0 : topSlot();
    top_ = empty ? kNoTop : lowest / 2;
    underAtTop_ = !empty && lowest % 2 == 0;
    // Settled neighbours and the best of them (the first in graph order on ties); the others get
    // their lower bound T - H, raised to g when g is finite.
    std::int64_t best = kInf;
    std::size_t bestAt = candidates_.size();
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
        Candidate& c = candidates_[i];
        const State s = state(c.vertex);
        c.settled = settled(s, c.h);
        if (c.settled) {
            c.value = s.g;  // with an empty queue possibly infinite: no mark
        } else if (s.rhs < s.g && s.rhs + c.h == top_ && !underAtTop_) {
            c.settled = true;  // (L3)
            c.value = s.rhs;
        } else {
            c.value = s.g < kInf ? std::max<std::int64_t>(s.g, top_ - c.h) : top_ - c.h;
        }
        if (c.settled && c.value < best) {
            best = c.value;
            bestAt = i;
        }
    }
    // Every other neighbour must be proved no better, and not equal when before best in graph
    // order; with nothing settled, every neighbour must be proved unmarkable.
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
        Candidate& c = candidates_[i];
        const std::int64_t need = bestAt == candidates_.size() ? kInf : i < bestAt ? best + 1 : best;
        if (i == bestAt || c.value >= need) continue;
        if (c.settled) return false;  // (cannot happen: a settled one below need would be best)
        if (c.hGoal < 0) c.hGoal = activeGoalVertices_ <= kGoalBoundLimit ? goalDistance(c.vertex) : 0;
        if (c.hGoal >= need) continue;
        if (localBound(c, need) < need) return false;
    }
    if (bestAt == candidates_.size()) {
        out.reset();
    } else {
        out = MarkedNeighbor{candidates_[bestAt].vertex, static_cast<Mark>(best)};
    }
    return true;
}

std::optional<MarkedNeighbor> FocusedMarker::lowestNeighbor(VertexId v) {
    if (!goals_.anyActive()) return std::nullopt;  // nothing can be marked
    retarget(v);
    knowledge_.liveNeighbors(v, nbrs_);
    candidates_.clear();
    for (VertexId w : nbrs_) {
        if (!markable(w)) continue;
        Candidate c;
        c.vertex = w;
        c.h = heuristic(w) + km_;
        candidates_.push_back(c);
        State s = state(w);
        s.flags |= kWatchFlag;
        write(w, s);
    }
    std::optional<MarkedNeighbor> out;
    if (!candidates_.empty()) {
        dirty_ = true;
        queryExpansions_ = 0;
        stallAt_ = stallExpansions_;
        std::int64_t lastTop = -1;
        for (;;) {
            const std::int64_t top = queueEmpty() ? kNoTop : topSlot();
            if (dirty_ || top != lastTop) {
                dirty_ = false;
                lastTop = top;
                if (decide(out)) break;
            }
            if (queueEmpty()) throw std::logic_error("FocusedMarker: undecided with every vertex consistent");
            poll();
            expandTop();
            if (grid_ != nullptr && queryExpansions_ >= stallAt_) onStall();
        }
    }
    for (const Candidate& c : candidates_) {
        State s = state(c.vertex);
        s.flags &= ~static_cast<std::uint32_t>(kWatchFlag);
        states_.set(c.vertex, s);
    }
    return out;
}

}  // namespace sensorplan
