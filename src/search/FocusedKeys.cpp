// FocusedMarker's keys on the stacked queue: its items (pushed, re-keyed, compacted, rebuilt;
// the deferred ones of partial expansion), the packed digits' heuristic table and the key
// generations (the lanes of the queue and the bound on each).
// Split from FocusedMarker.cpp; detail/FocusedMarker.h, "Key generations", says why they are sound.
#include <algorithm>
#include <limits>

#include "sensorplan/search/detail/FocusedMarker.h"

namespace sensorplan {
namespace {
/// pushItem() compacts the stacked queue when its non-current items pass the floor
/// (FocusedMarker::kCompactFloor by default) and kCompactShare times the current ones: the cost,
/// a state read per item, is then paid about once per item left behind.
constexpr std::size_t kCompactShare = 2;
}  // namespace

void FocusedMarker::pushItem(VertexId v, State& s, std::uint32_t slot, std::uint64_t epoch, std::uint64_t word) {
    pushItem(v, s, slot, epoch, word, gens_.back().lane);
}

void FocusedMarker::pushItem(VertexId v, State& s, std::uint32_t slot, std::uint64_t epoch, std::uint64_t word,
                             std::size_t lane) {
    if (nextStamp_ == std::numeric_limits<std::int32_t>::max()) {  // stamps ran out: renumber the current items
        write(v, s);
        rebuildStacks(false);
        s.entry = state(v).entry;
    }
    // Items no longer current (their vertex's key changed since) are dropped when they surface,
    // but some never do: compact once they outnumber the current ones (and a floor), so the
    // queue's memory stays near its live size. Counted before v joins queued_: the queue then
    // holds exactly queued_ current items. (Counted after, a vertex new to the queue made the
    // difference -1 when nothing was stale, which wrapped to SIZE_MAX, and every such push
    // compacted the whole queue: a reset queuing coverage's goals everywhere was quadratic.)
    compactIfStale();
    if (s.entry == kNoEntry) ++queued_;
    s.entry = nextStamp_++;
    keyedIn(lane, epoch);
    stacks_.push(slot, StackBucketQueue::Item{word, static_cast<std::uint32_t>(std::min(s.g, s.rhs)), s.entry}, lane);
}

void FocusedMarker::compactIfStale() {
    // (live may exceed the items for a moment: a deferred item popped and not yet pushed again)
    const std::size_t live = queued_ + deferred_;
    const std::size_t stale = stacks_.size() > live ? stacks_.size() - live : 0;
    if (stale > compactFloor_ && stale > kCompactShare * live) compactStacks();
}

void FocusedMarker::pushDeferred(VertexId u, const State& su, std::uint32_t slot, std::uint32_t mask) {
    compactIfStale();
    keyedIn(gens_.back().lane, epoch_);
    const std::uint64_t word = packed_ ? radix_->pack(u) : u;
    const StackBucketQueue::Item item{word, static_cast<std::uint32_t>(su.g) | kDeferTag,
                                      static_cast<std::int32_t>(mask)};
    stacks_.push(slot, item, gens_.back().lane);
}

std::uint32_t FocusedMarker::currentSlot(const StackBucketQueue::Item& item, std::uint32_t slot,
                                         std::uint64_t epoch) const {
    if (item.tag & kDeferTag) {  // u's deferred neighbours' keys are >= g(u) + 1 + H(u) - 1 (H is consistent)
        const std::int64_t g = item.tag & ~kDeferTag;
        const std::int64_t h = packed_ ? packedHeuristic(item.vertex) : heuristic(item.vertex);
        const std::int64_t current = 2 * (g + h + km_) + 1;
        if (current >= std::numeric_limits<std::int32_t>::max()) keyOutOfRange(itemVertex(item));
        return static_cast<std::uint32_t>(current);
    }
    if (packed_) {  // H from the item's digits: a shift and a mask each
        const std::int64_t current = 2 * (std::int64_t{item.tag} + packedHeuristic(item.vertex) + km_) + (slot & 1);
        if (current >= std::numeric_limits<std::int32_t>::max()) keyOutOfRange(radix_->unpack(item.vertex));
        return static_cast<std::uint32_t>(current);
    }
    const KeyEpoch& e = epochs_[epoch % kEpochsKept];
    if (epoch == kNoEpoch || e.epoch != epoch || 2 * e.changed.size() > targetDigits_.size())
        return slotOf(item.vertex, item.tag, (slot & 1) != 0);
    // Its key grew by km's growth + h's change on the digits where the targets differ (h is a
    // sum over digits): the slot slotOf() would give.
    std::int64_t grown = km_ - e.km;
    for (const std::size_t j : e.changed) {
        const std::uint32_t x = radix_->digit(item.vertex, j);
        grown += static_cast<std::int64_t>(radix_->digitDistance(j, x, targetDigits_[j])) -
                 static_cast<std::int64_t>(radix_->digitDistance(j, x, e.digits[j]));
    }
    const std::int64_t current = std::int64_t{slot} + 2 * grown;
    if (current >= std::numeric_limits<std::int32_t>::max()) keyOutOfRange(item.vertex);
    return static_cast<std::uint32_t>(current);
}

void FocusedMarker::compactStacks() {
    pops_ += stacks_.size();  // (work: every item is read)
    oldDirty_ = true;
    stacks_.compact([this](const StackBucketQueue::Item& item) { return current(item); });
}

void FocusedMarker::rebuildStacks(bool rekey) {
    stackScratch_.clear();
    oldDirty_ = true;
    stacks_.forEachInLanes([this](std::size_t lane, std::uint32_t slot, const StackBucketQueue::Item& item) {
        if (current(item))
            stackScratch_.push_back(Requeue{slot, itemVertex(item), generationOf(lane).epoch, lane,
                                            (item.tag & kDeferTag) != 0, static_cast<std::uint32_t>(item.stamp)});
    });
    stacks_.clear();
    queued_ = 0;
    nextStamp_ = 0;
    // (forEach's order is not the queue's: LIFO order inside a slot is not kept, which changes
    // only the order of expansions among equal keys, never an answer)
    for (const Requeue& r : stackScratch_) {
        State s = state(r.vertex);
        if (r.deferred) {  // (re-keyed: the least key its deferred neighbours can have, currentSlot()'s)
            keyedIn(rekey ? gens_.back().lane : r.lane, rekey ? kNoEpoch : r.epoch);
            const std::uint64_t word = packed_ ? radix_->pack(r.vertex) : r.vertex;
            const StackBucketQueue::Item item{word, static_cast<std::uint32_t>(s.g) | kDeferTag,
                                              static_cast<std::int32_t>(r.mask)};
            stacks_.push(rekey ? currentSlot(item, r.slot, kNoEpoch) : r.slot, item,
                         rekey ? gens_.back().lane : r.lane);
            continue;
        }
        s.entry = kNoEntry;
        pushItem(r.vertex, s, rekey ? slotOf(r.vertex, s) : r.slot, rekey ? kNoEpoch : r.epoch,
                 packed_ ? radix_->pack(r.vertex) : r.vertex, rekey ? gens_.back().lane : r.lane);
        states_.set(r.vertex, s);
    }
    stackScratch_.clear();
}

void FocusedMarker::tabulateSteps() {
    uDigits_.assign(radix_->size(), 0);
    steps_.clear();
    std::uint64_t stride = 1;
    for (std::size_t j = 0; j < radix_->size(); ++j) {
        const std::uint32_t r = radix_->radix(j);
        if (r > 1) {
            const auto d = static_cast<std::int64_t>(stride);
            const auto top = static_cast<std::int64_t>(r - 1) * d;
            steps_.push_back(Step{d, j, Step::kUp});
            steps_.push_back(Step{-d, j, Step::kDown});
            if (r > 2) {  // (radix 2: the same steps as up and down)
                steps_.push_back(Step{top, j, Step::kToTop});
                steps_.push_back(Step{-top, j, Step::kToZero});
            }
        }
        stride *= r;
    }
    std::sort(steps_.begin(), steps_.end(), [](const Step& a, const Step& b) { return a.delta < b.delta; });
    // A difference of ids two digits' steps share says nothing: such neighbours are decoded whole.
    for (std::size_t i = 0; i + 1 < steps_.size(); ++i)
        if (steps_[i].delta == steps_[i + 1].delta) steps_[i].kind = steps_[i + 1].kind = Step::kAmbiguous;
}

std::int64_t FocusedMarker::neighborHeuristic(VertexId u, std::int64_t hu, VertexId s) const {
    if (target_ == kNoVertex) return 0;
    if (radix_ == nullptr || pocketOn_) return heuristic(s);
    // s differs from u in one digit j (a lattice's neighbour): H(s) = H(u) less j's term plus its new one.
    const std::int64_t delta = static_cast<std::int64_t>(s) - static_cast<std::int64_t>(u);
    const auto it = std::lower_bound(steps_.begin(), steps_.end(), delta,
                                     [](const Step& a, std::int64_t d) { return a.delta < d; });
    if (it == steps_.end() || it->delta != delta || it->kind == Step::kAmbiguous) return heuristic(s);
    const std::uint32_t x = uDigits_[it->digit], r = radix_->radix(it->digit);
    std::uint32_t y;
    switch (it->kind) {
        case Step::kUp:
            y = x + 1;
            break;
        case Step::kDown:
            y = x - 1;
            break;
        case Step::kToTop:
            y = x == 0 ? r - 1 : r;
            break;
        default:
            y = x == r - 1 ? 0 : r;
            break;
    }
    if (y >= r) return heuristic(s);  // (not the step it looks like)
    const std::uint32_t t = targetDigits_[it->digit];
    return hu - static_cast<std::int64_t>(radix_->digitDistance(it->digit, x, t)) +
           static_cast<std::int64_t>(radix_->digitDistance(it->digit, y, t));
}

void FocusedMarker::packDigits() {
    // Fields of two digits while the table stays within kPairTableLimit, else of one.
    const auto fields = [this](std::size_t per) {
        hDigits_.clear();
        std::size_t entries = 0;
        for (std::size_t j = 0; j < radix_->size(); j += per) {
            const std::size_t count = std::min(per, radix_->size() - j);
            const auto lowBits = static_cast<unsigned>(__builtin_popcountll(radix_->packedMask(j)));
            unsigned bits = lowBits;
            if (count == 2) bits += static_cast<unsigned>(__builtin_popcountll(radix_->packedMask(j + 1)));
            const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
            hDigits_.push_back(PackedDigit{radix_->packedShift(j), mask, entries, j, count, lowBits});
            entries += static_cast<std::size_t>(mask + 1);
        }
        return entries;
    };
    std::size_t entries = fields(2);
    if (entries > kPairTableLimit) {
        entries = fields(1);
        packed_ = entries <= kPackedTableLimit;
    }
    hTable_.assign(packed_ ? entries : 0, 0);
    if (!packed_) hDigits_.clear();
    tabulatedFor_.assign(radix_->size(), 0);
}

void FocusedMarker::tabulateHeuristic() {
    // Only the fields whose target digits changed are filled again (a move changes one digit).
    const bool none = target_ == kNoVertex;
    for (const PackedDigit& f : hDigits_) {
        bool same = none == tabulatedNone_;
        for (std::size_t j = f.first; same && !none && j < f.first + f.count; ++j)
            same = tabulatedFor_[j] == targetDigits_[j];
        if (same) continue;
        const std::uint32_t lowCount = std::uint32_t{1} << f.lowBits;
        const auto highCount = static_cast<std::uint32_t>((f.mask + 1) >> f.lowBits);
        for (std::uint32_t y = 0; y < highCount; ++y) {
            const bool yIn = f.count == 1 || y < radix_->radix(f.first + 1);
            const std::uint32_t hy =
                none || f.count == 1 || !yIn ? 0 : radix_->digitDistance(f.first + 1, y, targetDigits_[f.first + 1]);
            for (std::uint32_t x = 0; x < lowCount; ++x) {
                const bool in = yIn && x < radix_->radix(f.first);
                const std::uint32_t h =
                    none || !in ? 0 : hy + radix_->digitDistance(f.first, x, targetDigits_[f.first]);
                hTable_[f.offset + (std::size_t{y} << f.lowBits) + x] = static_cast<std::uint16_t>(h);
            }
        }
    }
    tabulatedNone_ = none;
    if (!none) tabulatedFor_ = targetDigits_;
}

std::pair<std::uint32_t, std::size_t> FocusedMarker::lowestBound() const {
    const std::size_t newest = gens_.back().lane;
    if (gens_.size() == 1) return {stacks_.topSlot(newest), newest};
    constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
    if (oldDirty_) {
        oldDirty_ = false;
        oldBound_ = kNone;
        for (std::size_t i = 0; i + 1 < gens_.size(); ++i) {
            const Generation& g = gens_[i];
            if (stacks_.laneSize(g.lane) == 0) continue;
            const std::uint64_t bound =
                std::uint64_t{stacks_.topSlot(g.lane)} + 2 * static_cast<std::uint64_t>(g.sigma);
            if (bound < oldBound_) {
                oldBound_ = bound;
                oldLane_ = g.lane;
            }
        }
    }
    std::uint64_t best = oldBound_;
    std::size_t at = oldLane_;
    if (stacks_.laneSize(newest) != 0 && stacks_.topSlot(newest) <= best) {  // (the newest first on ties)
        best = stacks_.topSlot(newest);
        at = newest;
    }
    // (a bound past the slots' range is no lower bound the queue could use: kept at its top)
    const std::uint64_t limit = std::numeric_limits<std::int32_t>::max();
    return {static_cast<std::uint32_t>(std::min(best, limit)), at};
}

void FocusedMarker::clearGenerations() {
    gens_.assign(1, Generation{});
    oldDirty_ = true;
    stacks_.setLanes(generational_ ? kGenerations : 1);
}

void FocusedMarker::forgetGenerations() {
    if (!generational_) return;
    oldDirty_ = true;
    for (Generation& g : gens_) {
        g.valid = false;
        g.sigma = 0;
    }
    openGeneration();
}

void FocusedMarker::openGeneration() {
    if (!generational_) return;
    oldDirty_ = true;
    for (Generation& g : gens_) {  // (h(g's target, target_) read from the digits' table when packed)
        if (!g.valid) continue;
        const std::int64_t h = packed_ ? packedHeuristic(g.word) : distance(g.target, target_);
        g.sigma = std::max<std::int64_t>(0, km_ - g.km - h);
    }
    // Generations left empty go; an empty newest one is reused.
    const std::size_t newest = gens_.back().lane;
    gens_.erase(std::remove_if(gens_.begin(), gens_.end() - 1,
                               [this](const Generation& g) { return stacks_.laneSize(g.lane) == 0; }),
                gens_.end() - 1);
    if (stacks_.laneSize(newest) != 0) {
        if (gens_.size() == kGenerations) {
            // Merge the adjacent pair that loses the least: the items of the one with the larger
            // sigma take the other's (the newer one's record, or none when either has none).
            std::size_t pick = 0;
            std::uint64_t pickLoss = std::numeric_limits<std::uint64_t>::max(), pickSize = pickLoss;
            for (std::size_t i = 0; i + 1 < gens_.size(); ++i) {
                const Generation &a = gens_[i], &b = gens_[i + 1];
                const std::uint64_t na = stacks_.laneSize(a.lane), nb = stacks_.laneSize(b.lane);
                const std::uint64_t loss = a.sigma >= b.sigma ? static_cast<std::uint64_t>(a.sigma - b.sigma) * na
                                                              : static_cast<std::uint64_t>(b.sigma - a.sigma) * nb;
                if (loss < pickLoss || (loss == pickLoss && na + nb < pickSize)) {
                    pick = i;
                    pickLoss = loss;
                    pickSize = na + nb;
                }
            }
            Generation& a = gens_[pick];
            Generation& b = gens_[pick + 1];
            Generation merged = b;
            merged.valid = a.valid && b.valid;
            if (a.epoch != b.epoch) merged.epoch = kNoEpoch;
            merged.sigma = std::min(a.sigma, b.sigma);
            // (the smaller lane is spliced into the larger one)
            if (stacks_.laneSize(a.lane) > stacks_.laneSize(b.lane)) {
                stacks_.mergeLane(b.lane, a.lane);
                merged.lane = a.lane;
            } else {
                stacks_.mergeLane(a.lane, b.lane);
            }
            b = merged;
            gens_.erase(gens_.begin() + static_cast<std::ptrdiff_t>(pick));
        }
        std::size_t lane = 0;  // a lane no generation holds
        while (std::any_of(gens_.begin(), gens_.end(), [lane](const Generation& g) { return g.lane == lane; })) ++lane;
        gens_.push_back(Generation{});
        gens_.back().lane = lane;
    }
    Generation& now = gens_.back();
    now.km = km_;
    now.target = target_;
    now.word = packed_ && target_ != kNoVertex ? radix_->pack(target_) : 0;
    now.valid = target_ != kNoVertex;
    now.sigma = 0;
}

}  // namespace sensorplan
