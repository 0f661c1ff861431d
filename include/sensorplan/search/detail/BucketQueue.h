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

/// A min-priority queue of vertices whose priorities ("slots") are small non-negative integers:
/// one doubly linked list per slot, LIFO inside a slot, and a SlotBitmap of the non-empty slots.
/// Addressable: insert() returns a handle the caller keeps (in its per-vertex state) to move() or
/// erase() the entry later, so the queue holds at most one entry per vertex and never a stale one.
/// Each entry carries a 32-bit tag for the caller (the focused marker keeps the vertex's
/// min(g, rhs) there, so a stale key is recomputed without reading the vertex's state).
/// Entries live in a pool with a free list: no allocation in steady state.
class BucketQueue {
  public:
    using Handle = std::int32_t;
    static constexpr Handle kNone = -1;

    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }

    /// @throws std::length_error when the pool would outgrow 2^31 entries.
    Handle insert(VertexId vertex, std::uint32_t slot, std::uint32_t tag = 0) {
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
        pool_[index(h)].vertex = vertex;
        pool_[index(h)].tag = tag;
        link(h, slot);
        ++size_;
        return h;
    }

    /// Moves entry @p h to @p slot (to the front of that slot's list, even when it is the same).
    void move(Handle h, std::uint32_t slot) {
        unlink(h);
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
        if (heads_[lowest_] == kNone) lowest_ = nonEmpty_.findFrom(lowest_);
        return static_cast<std::uint32_t>(lowest_);
    }
    /// The entry last linked into the lowest slot. @pre !empty()
    Handle top() const { return heads_[topSlot()]; }

    VertexId vertex(Handle h) const { return pool_[index(h)].vertex; }
    std::uint32_t slot(Handle h) const { return pool_[index(h)].slot; }
    std::uint32_t tag(Handle h) const { return pool_[index(h)].tag; }

    /// Calls f(handle) for every entry (any order; f must not change the queue).
    template <class F>
    void forEach(F&& f) const {
        nonEmpty_.forEach([&](std::size_t s) {
            for (Handle h = heads_[s]; h != kNone; h = pool_[index(h)].next) f(h);
        });
    }

    void clear() {
        nonEmpty_.forEach([this](std::size_t s) { heads_[s] = kNone; });
        nonEmpty_.clearAll();
        pool_.clear();
        free_ = kNone;
        size_ = 0;
        lowest_ = 0;
    }

  private:
    struct Entry {
        VertexId vertex = kNoVertex;
        std::uint32_t slot = 0;
        std::uint32_t tag = 0;
        Handle prev = kNone;  // kNone: the slot's head
        Handle next = kNone;  // in the slot's list, or in the free list
    };
    static std::size_t index(Handle h) { return static_cast<std::size_t>(h); }
    void link(Handle h, std::uint32_t slot) {
        const std::size_t s = slot;
        if (s >= heads_.size()) grow(s);
        Entry& e = pool_[index(h)];
        e.slot = slot;
        e.prev = kNone;
        e.next = heads_[s];
        if (e.next != kNone) {
            pool_[index(e.next)].prev = h;
        } else {
            nonEmpty_.set(s);
        }
        heads_[s] = h;
        if (size_ == 0 || s < lowest_) lowest_ = s;
    }

    void unlink(Handle h) {
        const Entry& e = pool_[index(h)];
        const std::size_t s = e.slot;
        if (e.prev != kNone) {
            pool_[index(e.prev)].next = e.next;
        } else {
            heads_[s] = e.next;
        }
        if (e.next != kNone) pool_[index(e.next)].prev = e.prev;
        if (heads_[s] == kNone) nonEmpty_.reset(s);
    }

    void grow(std::size_t s) {
        std::size_t n = std::max<std::size_t>(4096, heads_.size());
        while (n <= s) n *= 2;
        heads_.resize(n, kNone);
        nonEmpty_.resize(n);
    }

    std::vector<Entry> pool_;
    std::vector<Handle> heads_;  // per slot: the entry linked last, kNone when empty
    SlotBitmap nonEmpty_;        // bit s: slot s is non-empty
    Handle free_ = kNone;
    std::size_t size_ = 0;
    mutable std::size_t lowest_ = 0;  // no slot below holds an entry
};

}  // namespace sensorplan
