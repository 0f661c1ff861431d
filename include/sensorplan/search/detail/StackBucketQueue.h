#pragma once
/// @file A bucket queue of plain items over small integer priorities (the focused marker's queue on lattices).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sensorplan/core/Types.h"
#include "sensorplan/search/PrefaultPages.h"
#include "sensorplan/search/detail/SlotBitmap.h"

namespace sensorplan {

/// A min-priority queue whose priorities ("slots") are small non-negative integers: one stack of
/// items per slot (LIFO inside a slot), and a SlotBitmap of the non-empty slots.
///
/// Not addressable, unlike BucketQueue: an item is a value (a vertex and two 32-bit words for the
/// caller), never moved or erased in place. The caller keeps in its per-vertex state which item
/// is current (the focused marker: a stamp), skips the others when they come to the top and
/// compact()s them away when they pile up. This is what makes the queue fast where keys go
/// stale: re-queueing the top under a higher slot reads and writes items at the tops of two
/// stacks, where BucketQueue's lists chase one entry per pop through a pool of millions (a cache
/// miss each; on an 8-10-joint arm, where D* Lite's key modifier makes most of the queue stale at
/// every move, that miss was half the marker's time). Where keys are mostly lowered instead
/// (grids: each lowering leaves an item behind) BucketQueue is twice as fast.
///
/// A slot's stack is a chain of fixed blocks of kBlockItems items from a shared pool with a free
/// list: no allocation in steady state and no copying as a stack grows (per-slot vectors grew
/// by reallocation and faulted fresh pages in, three times slower on 1024^2 grids).
///
/// Lanes (setLanes()): several such queues over the one pool, each with its own stacks, sizes
/// and lowest slot; popRekeyed() can re-queue from one into another and mergeLane() splices one
/// into another. The focused marker keeps a lane per key generation (FocusedMarker.h).
class StackBucketQueue {
  public:
    /// No default member values: the pool's blocks are allocated without being written (their
    /// pages populated in one call, prefaultPages(); written item by item they faulted one at a
    /// time, a tenth of push()'s time on the 7-link horn).
    struct Item {
        VertexId vertex;     // or any 64-bit word naming it (the focused marker: its packed digits)
        std::uint32_t tag;   // the caller's
        std::int32_t stamp;  // the caller's
    };
    static_assert(sizeof(Item) == 16, "StackBucketQueue::Item: 16 bytes (4 to a cache line)");

    /// No items at all.
    bool empty() const { return size_ == 0; }
    /// Items held (the caller's current ones and the ones it no longer counts), in every lane.
    std::size_t size() const { return size_; }

    /// Lanes: separate queues over one pool of blocks (1 at construction). The focused marker
    /// keeps its items in one lane per key generation, each of which it bounds on its own.
    std::size_t lanes() const { return lanes_.size(); }
    /// Sets the number of lanes. @pre every lane past @p n is empty
    void setLanes(std::size_t n) { lanes_.resize(std::max<std::size_t>(1, n)); }
    /// Items in lane @p lane.
    std::size_t laneSize(std::size_t lane) const { return lanes_[lane].size; }

    /// @throws std::length_error for a slot of 2^31 or more, or past 2^32 blocks
    void push(std::uint32_t slot, const Item& item, std::size_t lane = 0) {
        if (slot >= kSlotLimit)
            throw std::length_error("StackBucketQueue: slot " + std::to_string(slot) + " out of range");
        Lane& l = lanes_[lane];
        const std::size_t s = slot;
        if (s >= l.heads.size()) grow(l, s);
        std::uint32_t b = l.heads[s];
        if (b == kNone || count_[b] == kBlockItems) {
            const std::uint32_t fresh = takeBlock();
            below_[fresh] = b;
            count_[fresh] = 0;
            if (b == kNone) l.nonEmpty.set(s);
            l.heads[s] = b = fresh;
        }
        items(b)[count_[b]++] = item;
        if (l.size == 0 || s < l.lowest) l.lowest = s;
        ++l.size;
        ++size_;
    }

    /// The lowest non-empty slot of @p lane. @pre laneSize(lane) > 0
    std::uint32_t topSlot(std::size_t lane = 0) const {
        const Lane& l = lanes_[lane];
        if (l.heads[l.lowest] == kNone) l.lowest = l.nonEmpty.findFrom(l.lowest);
        return static_cast<std::uint32_t>(l.lowest);
    }
    /// The item pushed last into the lowest slot of @p lane. @pre laneSize(lane) > 0
    const Item& top(std::size_t lane = 0) const {
        const std::uint32_t b = lanes_[lane].heads[topSlot(lane)];
        return items(b)[count_[b] - 1];
    }
    /// Removes top(lane). @pre laneSize(lane) > 0
    void pop(std::size_t lane = 0) {
        const std::size_t s = topSlot(lane);
        Lane& l = lanes_[lane];
        const std::uint32_t b = l.heads[s];
        --l.size;
        --size_;
        if (--count_[b] > 0) return;
        dropEmptyTop(l, s, b);
    }

    /// Pops @p lane's lowest slot's items from its top down, re-queueing each one @p rekey moves:
    /// rekey(item) (which may change the item) returns the slot it belongs at, and a slot above
    /// @p bound (at least the lowest slot; kNoBound: the lowest slot) sends it there, into lane
    /// @p into. Stops at the first item rekey leaves at or below the bound, popped into @p out
    /// (true), when that slot empties, or after @p most items were re-queued (false). What pop()
    /// and push() would do item by item, without finding the top again for each (the focused
    /// marker's stale tops on an arm: most of its queue work). If rekey throws, the item it was
    /// given is still queued. @pre laneSize(lane) > 0
    template <class Rekey>
    bool popRekeyed(Rekey&& rekey, Item& out, std::size_t most = ~std::size_t{0}, std::size_t lane = 0,
                    std::uint32_t bound = kNoBound, std::size_t into = kSameLane) {
        const std::size_t s = topSlot(lane);
        const std::size_t upTo = bound == kNoBound ? s : std::max<std::size_t>(s, bound);
        if (into == kSameLane) into = lane;
        Lane& l = lanes_[lane];
        for (std::size_t moved = 0;;) {
            const std::uint32_t b = l.heads[s];
            const Item* block = items(b);
            for (std::uint32_t n = count_[b]; n > 0;) {
                Item item = block[n - 1];
                const std::uint32_t to = rekey(item);
                count_[b] = --n;
                --l.size;
                --size_;
                if (to <= upTo) {
                    if (n == 0) dropEmptyTop(l, s, b);
                    out = item;
                    return true;
                }
                push(to, item, into);  // (another slot's stack: this block stays where it is)
                if (++moved >= most) {
                    if (n == 0) dropEmptyTop(l, s, b);
                    return false;
                }
            }
            if (!dropEmptyTop(l, s, b)) return false;
        }
    }
    static constexpr std::uint32_t kNoBound = ~std::uint32_t{0};
    static constexpr std::size_t kSameLane = ~std::size_t{0};

    /// Moves every item of lane @p from into lane @p into, at its slot, on top of the items there
    /// (each slot's chain of blocks is spliced, not copied: the cost is a step per block).
    void mergeLane(std::size_t from, std::size_t into) {
        if (from == into) return;
        Lane& a = lanes_[from];
        Lane& l = lanes_[into];
        if (a.size == 0) return;
        if (l.size == 0 || a.lowest < l.lowest) l.lowest = a.lowest;  // (a's lowest may be below its lowest slot)
        a.nonEmpty.forEach([&](std::size_t s) {
            if (s >= l.heads.size()) grow(l, s);
            std::uint32_t bottom = a.heads[s];
            while (below_[bottom] != kNone) bottom = below_[bottom];
            below_[bottom] = l.heads[s];
            if (l.heads[s] == kNone) l.nonEmpty.set(s);
            l.heads[s] = a.heads[s];
            a.heads[s] = kNone;
        });
        a.nonEmpty.clearAll();
        l.size += a.size;
        a.size = 0;
        a.lowest = 0;
    }

    /// Calls f(slot, item) for every item (any order; f must not change the queue).
    template <class F>
    void forEach(F&& f) const {
        forEachInLanes([&](std::size_t, std::uint32_t slot, const Item& item) { f(slot, item); });
    }
    /// Calls f(lane, slot, item) for every item (any order; f must not change the queue).
    template <class F>
    void forEachInLanes(F&& f) const {
        for (std::size_t lane = 0; lane < lanes_.size(); ++lane) {
            const Lane& l = lanes_[lane];
            l.nonEmpty.forEach([&](std::size_t s) {
                for (std::uint32_t b = l.heads[s]; b != kNone; b = below_[b])
                    for (std::uint32_t i = 0; i < count_[b]; ++i) f(lane, static_cast<std::uint32_t>(s), items(b)[i]);
            });
        }
    }

    /// Drops every item for which @p keep(item) is false, keeping the others' order in their
    /// slots (the caller's non-current items, so they stop taking memory).
    template <class Keep>
    void compact(Keep&& keep) {
        for (Lane& l : lanes_) l.nonEmpty.forEach([&](std::size_t s) { compactSlot(l, s, keep); });
    }

    void clear() {
        for (Lane& l : lanes_) {
            l.nonEmpty.forEach([&](std::size_t s) {
                for (std::uint32_t b = l.heads[s]; b != kNone;) {
                    const std::uint32_t next = below_[b];
                    giveBlock(b);
                    b = next;
                }
                l.heads[s] = kNone;
            });
            l.nonEmpty.clearAll();
            l.size = 0;
            l.lowest = 0;
        }
        size_ = 0;
    }

  private:
    static constexpr std::uint32_t kSlotLimit = std::uint32_t{1} << 31;
    static constexpr std::uint32_t kNone = ~std::uint32_t{0};
    static constexpr std::uint32_t kBlockItems = 128;  // 2 KiB of items a block
    static constexpr std::size_t kArenaBits = 8;       // blocks are allocated 256 at a time
    static constexpr std::size_t kArenaBlocks = std::size_t{1} << kArenaBits;
    Item* items(std::uint32_t b) const {
        return arenas_[b >> kArenaBits].get() + std::size_t{b & (kArenaBlocks - 1)} * kBlockItems;
    }
    std::uint32_t takeBlock() {
        if (free_ != kNone) {
            const std::uint32_t b = free_;
            free_ = below_[b];
            return b;
        }
        const std::size_t b = below_.size();
        if (b >= kNone) throw std::length_error("StackBucketQueue: more than 2^32 blocks");
        if (b % kArenaBlocks == 0) {
            arenas_.emplace_back(new Item[kArenaBlocks * kBlockItems]);  // (not value-initialised)
            prefaultPages(arenas_.back().get(), kArenaBlocks * kBlockItems * sizeof(Item));
        }
        below_.push_back(kNone);
        count_.push_back(0);
        return static_cast<std::uint32_t>(b);
    }
    void giveBlock(std::uint32_t b) {
        below_[b] = free_;
        free_ = b;
    }
    struct Lane {
        std::vector<std::uint32_t> heads;  // per slot: the block on top of its stack, kNone when empty
        SlotBitmap nonEmpty;               // bit s: slot s is non-empty
        std::size_t size = 0;
        mutable std::size_t lowest = 0;  // no slot below holds an item
    };
    /// Frees slot @p s's top block @p b, now empty. @return whether the slot still holds items
    bool dropEmptyTop(Lane& l, std::size_t s, std::uint32_t b) {
        l.heads[s] = below_[b];
        giveBlock(b);
        if (l.heads[s] != kNone) return true;
        l.nonEmpty.reset(s);
        return false;
    }

    /// compact() on slot @p s: a stable filter from its bottom block up (blocks spliced by
    /// mergeLane() may be part full), the blocks left empty freed. (SlotBitmap::forEach reads a copy of each word,
    /// so resetting the slot's bit here does not disturb compact()'s loop.)
    template <class Keep>
    void compactSlot(Lane& l, std::size_t s, Keep& keep) {
        chain_.clear();
        for (std::uint32_t b = l.heads[s]; b != kNone; b = below_[b]) chain_.push_back(b);
        std::reverse(chain_.begin(), chain_.end());  // bottom first
        std::size_t wb = 0;
        std::uint32_t wi = 0;
        for (const std::uint32_t b : chain_) {
            const Item* in = items(b);
            for (std::uint32_t i = 0; i < count_[b]; ++i) {
                if (!keep(in[i])) continue;
                if (wi == kBlockItems) {
                    ++wb;
                    wi = 0;
                }
                items(chain_[wb])[wi++] = in[i];
            }
        }
        for (const std::uint32_t b : chain_) {
            size_ -= count_[b];
            l.size -= count_[b];
        }
        if (wi == 0) {  // nothing kept
            for (const std::uint32_t b : chain_) giveBlock(b);
            l.heads[s] = kNone;
            l.nonEmpty.reset(s);
            return;
        }
        for (std::size_t i = 0; i < chain_.size(); ++i) {
            const std::uint32_t b = chain_[i];
            if (i < wb) {
                count_[b] = kBlockItems;
            } else if (i == wb) {
                count_[b] = wi;
            } else {
                giveBlock(b);
                continue;
            }
            below_[b] = i == 0 ? kNone : chain_[i - 1];
            size_ += count_[b];
            l.size += count_[b];
        }
        l.heads[s] = chain_[wb];
    }

    static void grow(Lane& l, std::size_t s) {
        std::size_t n = std::max<std::size_t>(4096, l.heads.size());
        while (n <= s) n *= 2;
        l.heads.resize(n, kNone);
        l.nonEmpty.resize(n);
    }

    std::vector<Lane> lanes_ = std::vector<Lane>(1);
    std::vector<std::unique_ptr<Item[]>> arenas_;
    std::vector<std::uint32_t> below_;  // per block: the block under it in its stack, or the next free one
    std::vector<std::uint32_t> count_;  // per block: items in it
    std::uint32_t free_ = kNone;
    std::vector<std::uint32_t> chain_;  // compactSlot()'s blocks of one slot
    std::size_t size_ = 0;              // in all lanes
};

}  // namespace sensorplan
