#pragma once
/// @file An addressable bucket queue over small integer priorities (the focused marker's queue).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sensorplan/core/Types.h"
#include "sensorplan/search/detail/SlotBitmap.h"

namespace sensorplan {

/// A min-priority queue of vertices whose priorities ("slots") are small non-negative integers,
/// with a second, smaller-first order ("sub") among the entries of the lowest slot: one doubly
/// linked list per slot and a SlotBitmap of the non-empty slots, and for the one slot refined last
/// one list per sub instead. Inside a list, LIFO. top() is an entry of the lowest slot: when that
/// slot is the refined one, the entry with the lowest sub that was linked last; otherwise the
/// lowest slot becomes the refined one if the refined one is empty and it holds at most
/// kRefineLimit entries, and else (a lower slot arrived while the refined one still holds
/// entries, or it is too large) its entry linked last.
///
/// Why the sub: the focused marker's lowest slot is often a plateau of equal keys over much of the
/// graph, and the vertex its query waits for sits next to the target with the smallest heuristic;
/// LIFO alone reached it only after sweeping the plateau depth first (on 1024^2 random grids with
/// the pocket heuristic, about a million expansions per run without the sub, 0.2 million with
/// it). Refining only the lowest slot keeps insertion O(1): a slot's list is redistributed by sub
/// once, when it becomes the lowest, for at most kRefineLimit entries (a top() never does more
/// work than that), and is never put back.
///
/// Addressable: insert() returns a handle the caller keeps (in its per-vertex state) to move() or
/// erase() the entry later, so the queue holds at most one entry per vertex and never a stale one.
/// Each entry carries a 32-bit tag for the caller (the focused marker keeps the vertex's
/// min(g, rhs) there, so a stale key is recomputed without reading the vertex's state).
/// Entries live in a pool with a free list: no allocation in steady state.
class BucketQueue {
  public:
    using Handle = std::int32_t;
    static constexpr Handle kNone = -1;
    /// Subs are clamped to this (the per-sub table stays small; larger ones tie).
    static constexpr std::uint32_t kMaxSub = (1u << 16) - 1;
    /// A lowest slot with more entries than this is served LIFO instead of ordered by sub.
    static constexpr std::size_t kRefineLimit = std::size_t{1} << 16;

    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }

    /// @throws std::length_error when the pool would outgrow 2^31 entries.
    Handle insert(VertexId vertex, std::uint32_t slot, std::uint32_t tag = 0, std::uint32_t sub = 0) {
        Handle h;
        if (free_ != kNone) {
            h = free_;
            free_ = pool_[index(h)].next;
        } else {
            if (pool_.size() >= static_cast<std::size_t>(std::numeric_limits<Handle>::max()))
                throw std::length_error("BucketQueue: more than 2^31 queued vertices");
            h = static_cast<Handle>(pool_.size());
            pool_.push_back({});
        }
        Entry& e = pool_[index(h)];
        e.vertex = vertex;
        e.tag = tag;
        e.sub = std::min(sub, kMaxSub);
        link(h, slot);
        ++size_;
        return h;
    }

    /// Moves entry @p h to @p slot (to the front of its list, even when it is the same), keeping its sub.
    void move(Handle h, std::uint32_t slot) {
        unlink(h);
        link(h, slot);
    }
    /// ... with a new sub.
    void move(Handle h, std::uint32_t slot, std::uint32_t sub) {
        unlink(h);
        pool_[index(h)].sub = std::min(sub, kMaxSub);
        link(h, slot);
    }
    void setTag(Handle h, std::uint32_t tag) { pool_[index(h)].tag = tag; }

    void erase(Handle h) {
        unlink(h);
        pool_[index(h)].next = free_;
        free_ = h;
        --size_;
    }

    /// @pre !empty()
    std::uint32_t topSlot() const {
        if (slotEmpty(lowest_)) lowest_ = nonEmpty_.findFrom(lowest_);
        return static_cast<std::uint32_t>(lowest_);
    }
    /// The entry with the lowest sub in the lowest slot, of those the last linked. @pre !empty()
    Handle top() {
        const std::uint32_t s = topSlot();
        if (s != refined_ && !(subSize_ == 0 && s != plainSlot_ && refine(s))) return heads_[s];
        if (subHeads_[subLowest_] == kNone) subLowest_ = subNonEmpty_.findFrom(subLowest_);
        return subHeads_[subLowest_];
    }

    VertexId vertex(Handle h) const { return pool_[index(h)].vertex; }
    std::uint32_t slot(Handle h) const { return pool_[index(h)].slot; }
    std::uint32_t tag(Handle h) const { return pool_[index(h)].tag; }
    std::uint32_t sub(Handle h) const { return pool_[index(h)].sub; }

    /// Calls f(handle) for every entry (any order; f must not change the queue).
    template <class F>
    void forEach(F&& f) const {
        nonEmpty_.forEach([&](std::size_t s) {
            if (s == refined_) {
                subNonEmpty_.forEach([&](std::size_t q) {
                    for (Handle h = subHeads_[q]; h != kNone; h = pool_[index(h)].next) f(h);
                });
            } else {
                for (Handle h = heads_[s]; h != kNone; h = pool_[index(h)].next) f(h);
            }
        });
    }

    void clear() {
        nonEmpty_.forEach([this](std::size_t s) { heads_[s] = kNone; });
        nonEmpty_.clearAll();
        subNonEmpty_.forEach([this](std::size_t q) { subHeads_[q] = kNone; });
        subNonEmpty_.clearAll();
        refined_ = kNoSlot;
        plainSlot_ = kNoSlot;
        subSize_ = 0;
        subLowest_ = 0;
        pool_.clear();
        free_ = kNone;
        size_ = 0;
        lowest_ = 0;
    }

  private:
    static constexpr std::size_t kNoSlot = std::numeric_limits<std::size_t>::max();
    struct Entry {
        VertexId vertex = kNoVertex;
        std::uint32_t slot = 0;
        std::uint32_t tag = 0;
        std::uint32_t sub = 0;
        Handle prev = kNone;  // kNone: the list's head
        Handle next = kNone;  // in the list, or in the free list
    };
    static std::size_t index(Handle h) { return static_cast<std::size_t>(h); }
    bool slotEmpty(std::size_t s) const { return s == refined_ ? subSize_ == 0 : heads_[s] == kNone; }

    void link(Handle h, std::uint32_t slot) {
        const std::size_t s = slot;
        if (s >= heads_.size()) grow(s);
        Entry& e = pool_[index(h)];
        e.slot = slot;
        if (s == refined_) {
            linkSub(h);
        } else {
            pushFront(h, heads_, nonEmpty_, s);
        }
        if (size_ == 0 || s < lowest_) lowest_ = s;
    }

    /// Links @p h at the front of list @p i of @p heads, setting bit i of @p bits when it was empty.
    void pushFront(Handle h, std::vector<Handle>& heads, SlotBitmap& bits, std::size_t i) {
        Entry& e = pool_[index(h)];
        e.prev = kNone;
        e.next = heads[i];
        if (e.next != kNone) {
            pool_[index(e.next)].prev = h;
        } else {
            bits.set(i);
        }
        heads[i] = h;
    }
    /// Unlinks @p h from list @p i of @p heads, resetting bit i of @p bits when it is left empty.
    void remove(Handle h, std::vector<Handle>& heads, SlotBitmap& bits, std::size_t i) {
        const Entry& e = pool_[index(h)];
        if (e.prev != kNone) {
            pool_[index(e.prev)].next = e.next;
        } else {
            heads[i] = e.next;
        }
        if (e.next != kNone) pool_[index(e.next)].prev = e.prev;
        if (heads[i] == kNone) bits.reset(i);
    }

    [[gnu::noinline]] void linkSub(Handle h) {
        Entry& e = pool_[index(h)];
        const std::size_t q = e.sub;
        if (q >= subHeads_.size()) {
            std::size_t n = std::max<std::size_t>(256, subHeads_.size());  // (subs: heuristic values, mostly small)
            while (n <= q) n *= 2;
            subHeads_.resize(n, kNone);
            subNonEmpty_.resize(n);
        }
        pushFront(h, subHeads_, subNonEmpty_, q);
        if (subSize_ == 0 || q < subLowest_) subLowest_ = q;
        if (subSize_++ == 0) nonEmpty_.set(refined_);
    }

    void unlink(Handle h) {
        const std::size_t s = pool_[index(h)].slot;
        if (s == refined_) {
            unlinkSub(h);
        } else {
            remove(h, heads_, nonEmpty_, s);
        }
    }

    [[gnu::noinline]] void unlinkSub(Handle h) {
        remove(h, subHeads_, subNonEmpty_, pool_[index(h)].sub);
        if (--subSize_ == 0) nonEmpty_.reset(refined_);
    }

    /// Makes @p s, the lowest slot, the refined one: its entries relinked by sub (oldest first, so
    /// LIFO among equal subs is kept). @pre the refined slot, if any, is empty.
    /// @return false, refining nothing, when s holds more than kRefineLimit entries (it is then
    /// served LIFO until another slot is lowest: a refine's cost stays bounded).
    [[gnu::noinline]] bool refine(std::size_t s) {
        scratch_.clear();
        for (Handle h = heads_[s]; h != kNone; h = pool_[index(h)].next) {
            if (scratch_.size() == kRefineLimit) {
                plainSlot_ = s;
                return false;
            }
            scratch_.push_back(h);
        }
        heads_[s] = kNone;
        refined_ = s;  // (s's bit in nonEmpty_ stays set: it is not empty)
        for (auto it = scratch_.rbegin(); it != scratch_.rend(); ++it) linkSub(*it);
        return true;
    }

    void grow(std::size_t s) {
        std::size_t n = std::max<std::size_t>(4096, heads_.size());
        while (n <= s) n *= 2;
        heads_.resize(n, kNone);
        nonEmpty_.resize(n);
    }

    std::vector<Entry> pool_;
    std::vector<Handle> heads_;  // per slot (but the refined one): the entry linked last, kNone when empty
    SlotBitmap nonEmpty_;        // bit s: slot s is non-empty
    std::size_t refined_ = kNoSlot;
    std::size_t plainSlot_ = kNoSlot;  // the last slot refine() found too large
    std::vector<Handle> subHeads_;     // per sub, for the refined slot
    SlotBitmap subNonEmpty_;
    std::size_t subSize_ = 0;      // entries in the refined slot
    std::size_t subLowest_ = 0;    // no sub below holds an entry (while subSize_ > 0)
    std::vector<Handle> scratch_;  // refine()'s
    Handle free_ = kNone;
    std::size_t size_ = 0;
    mutable std::size_t lowest_ = 0;  // no slot below holds an entry
};

}  // namespace sensorplan
