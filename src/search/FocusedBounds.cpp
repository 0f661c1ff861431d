// The lower bounds of FocusedMarker's undecided candidates that look past the queue: the goal
// distance and the local search (split from FocusedMarker.cpp, whose header,
// detail/FocusedMarker.h, states the invariants they keep).
#include <algorithm>
#include <memory>

#include "sensorplan/search/detail/FocusedMarker.h"

namespace sensorplan {
namespace {
/// The local search around an undecided neighbour visits at least kLocalMin vertices and at most
/// 1/kLocalShare of what the query has expanded, up to kLocalMax; it is redone when that budget
/// has doubled, so its cost stays a fraction of the main search's. (At share 1, equal work, it
/// tripled OSP's plan time on 1024^2 random grids, where it rarely concludes; at 4 the grids pay
/// ~10% and the lattices keep its pocket proofs. Measured in docs/PERFORMANCE.md.)
constexpr std::uint64_t kLocalShare = 4;
constexpr std::uint64_t kLocalMin = 64;
constexpr std::uint64_t kLocalMax = std::uint64_t{1} << 22;
}  // namespace

std::int64_t FocusedMarker::goalDistance(VertexId v) {
    if (!goalCacheBuilt_) {
        goalCache_ = goals_.activeGoals();
        goalCacheBuilt_ = true;
    }
    if (goalCacheStale_) {
        std::size_t k = 0;  // drop retired goals
        for (VertexId g : goalCache_)
            if (state(g).flags & kGoalFlag) goalCache_[k++] = g;
        goalCache_.resize(k);
        goalCacheStale_ = false;
    }
    std::int64_t best = kInf;
    for (VertexId g : goalCache_) best = std::min(best, distance(g, v));
    return best;
}

std::int64_t FocusedMarker::localBound(Candidate& c, std::int64_t need) {
    const std::uint64_t budget = std::clamp<std::uint64_t>(queryExpansions_ / kLocalShare, kLocalMin, kLocalMax);
    const bool fresh = c.localBudget == 0 || budget >= 2 * c.localBudget ||
                       (top_ != c.localTop && queryExpansions_ >= c.localAt + c.localBudget);
    if (!fresh) return c.localValue;
    c.localBudget = budget;
    c.localTop = top_;
    c.localAt = queryExpansions_;
    // Breadth-first from w over live edges through markable vertices. A shortest path from a goal
    // to w either lies within distance r - 1 of w (then its goal was met at distance <= r - 1) or
    // crosses the layer at distance exactly r at some x, and then is >= r + d(x) >= r + LB(x); so
    // each layer r gives the bound min(nearest goal met, min over the layer of r + LB(x)), and an
    // exhausted component the exact mark (its nearest goal, or none).
    // The vertices seen: with dense states, a per-vertex stamp of the call that saw it (nothing to
    // clear between calls); otherwise an open-addressing table kept between calls (only the slots
    // the last call used are cleared, so a call costs what it visits, not the table's size).
    const bool stamped = states_.dense();
    std::size_t capacity = 16;
    if (stamped) {
        if (!localStamp_) localStamp_ = std::make_unique<VertexMap<std::uint32_t>>(knowledge_.graph().idBound(), 0u);
        if (++localEpoch_ == 0) {  // wrapped: forget every stamp
            localStamp_->clear();
            localEpoch_ = 1;
        }
    } else {
        while (capacity < 4 * budget) capacity *= 2;
        if (localSeen_.size() < capacity) {
            localSeen_.assign(capacity, kNoVertex);
        } else {
            capacity = localSeen_.size();
            for (std::size_t i : localUsed_) localSeen_[i] = kNoVertex;
        }
        localUsed_.clear();
    }
    auto insert = [this, capacity, stamped](VertexId x) {
        if (stamped) {
            if (localStamp_->get(x) == localEpoch_) return false;
            localStamp_->set(x, localEpoch_);
            return true;
        }
        std::size_t i = static_cast<std::size_t>((x * 0x9E3779B97F4A7C15ULL) >> 20) & (capacity - 1);
        while (localSeen_[i] != kNoVertex) {
            if (localSeen_[i] == x) return false;
            i = (i + 1) & (capacity - 1);
        }
        localSeen_[i] = x;
        localUsed_.push_back(i);
        return true;
    };
    localFrontier_.assign(1, c.vertex);
    insert(c.vertex);
    std::uint64_t seen = 1;
    std::int64_t bound = 0, nearestGoal = state(c.vertex).flags & kGoalFlag ? 0 : kInf;
    for (std::int64_t r = 1;; ++r) {
        localNext_.clear();
        for (VertexId x : localFrontier_) {
            poll();
            knowledge_.liveNeighbors(x, localNbrs_);
            for (VertexId y : localNbrs_) {
                if (!markable(y) || !insert(y)) continue;
                ++localVisits_;
                if (++seen >= 2 * budget) {  // the layer outgrows the table: keep the complete layers' bound
                    c.localValue = bound;
                    return bound;
                }
                localNext_.push_back(y);
                if (state(y).flags & kGoalFlag) nearestGoal = std::min(nearestGoal, r);
            }
        }
        if (localNext_.empty()) {  // the whole component: its nearest goal is w's mark
            c.localValue = nearestGoal;
            return nearestGoal;
        }
        std::int64_t layer = nearestGoal;
        for (VertexId x : localNext_) {
            layer = std::min(layer, r + lowerBound(x));
            if (layer <= bound) break;
        }
        bound = std::max(bound, layer);
        if (bound >= need || seen >= budget) break;
        localFrontier_.swap(localNext_);
    }
    c.localValue = bound;
    return bound;
}

}  // namespace sensorplan
