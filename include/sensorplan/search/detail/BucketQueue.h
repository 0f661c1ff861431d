#pragma once
/// @file An addressable bucket queue over small integer priorities (the focused marker's queue).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// A min-priority queue of vertices whose priorities ("slots") are small non-negative integers:
/// one singly linked stack of nodes per slot, LIFO inside a slot, and a two-level bitmap of the
/// non-empty slots so the lowest one is found in a few word scans however far apart the slots are.
/// Addressable: insert() returns a handle the caller keeps (in its per-vertex state) to move() or
/// erase() the entry later, so the queue holds at most one live entry per vertex.
/// Each entry carries a 32-bit tag for the caller (the focused marker keeps the vertex's
/// min(g, rhs) there, so a stale key is recomputed without reading the vertex's state).
///
/// Lazy: a move pushes a new node for the entry on its new slot and erase() only retires the
/// entry; a node is current while its version is the entry's, and stale nodes are dropped when
/// they reach the top of the lowest slot (or by a sweep once they outnumber the live entries).
/// So no operation touches another entry (a doubly linked list writes the old head's back link
/// on every insert: a cache miss), and the order of the current nodes in a slot is that of a
/// list with move-to-front: the entry moved or inserted last comes first.
/// Entries and nodes live in pools with free lists: no allocation in steady state.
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
            free_ = pool_[index(h)].nextFree;
        } else {
            if (pool_.size() >= static_cast<std::size_t>(std::numeric_limits<Handle>::max()))
                throw std::length_error("BucketQueue: more than 2^31 queued vertices");
            h = static_cast<Handle>(pool_.size());
            pool_.push_back({});
        }
        Entry& e = pool_[index(h)];
        e.vertex = vertex;
        e.tag = tag;
        ++size_;
        push(h, e, slot);
        return h;
    }

    /// Moves entry @p h to @p slot (to the front of that slot, even when it is the same).
    void move(Handle h, std::uint32_t slot) {
        Entry& e = pool_[index(h)];
        ++e.version;  // its node in the old slot goes stale
        ++stale_;
        push(h, e, slot);
        if (stale_ > 2 * size_ + 4096) sweep();
    }
    void setTag(Handle h, std::uint32_t tag) { pool_[index(h)].tag = tag; }

    void erase(Handle h) {
        Entry& e = pool_[index(h)];
        ++e.version;
        e.nextFree = free_;
        free_ = h;
        --size_;
        ++stale_;
        if (stale_ > 2 * size_ + 4096) sweep();
    }

    /// erase(top()) without leaving a stale node behind. @pre !empty()
    void eraseTop() {
        const std::size_t s = topSlot();
        const std::int32_t n = heads_[s];
        const Handle h = nodes_[index(n)].entry;
        heads_[s] = nodes_[index(n)].next;
        freeNode(n);
        if (heads_[s] == kNone) clearBits(s);
        Entry& e = pool_[index(h)];
        ++e.version;
        e.nextFree = free_;
        free_ = h;
        --size_;
    }

    /// @pre !empty()
    std::uint32_t topSlot() const {
        for (;;) {
            if (heads_[lowest_] == kNone) lowest_ = findFrom(lowest_);
            if (dropStale(lowest_) != kNone) return static_cast<std::uint32_t>(lowest_);
        }
    }
    /// The entry moved or inserted last into the lowest slot. @pre !empty()
    Handle top() const { return nodes_[index(heads_[topSlot()])].entry; }

    VertexId vertex(Handle h) const { return pool_[index(h)].vertex; }
    std::uint32_t slot(Handle h) const { return pool_[index(h)].slot; }
    std::uint32_t tag(Handle h) const { return pool_[index(h)].tag; }

    /// Calls f(handle) for every entry (any order; f must not change the queue).
    template <class F>
    void forEach(F&& f) const {
        for (std::size_t w = 0; w < words_.size(); ++w)
            for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) {
                const std::size_t s = 64 * w + lowestBit(bits);
                for (std::int32_t n = heads_[s]; n != kNone; n = nodes_[index(n)].next)
                    if (current(nodes_[index(n)])) f(nodes_[index(n)].entry);
            }
    }

    void clear() {
        for (std::size_t w = 0; w < words_.size(); ++w)
            for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) heads_[64 * w + lowestBit(bits)] = kNone;
        std::fill(words_.begin(), words_.end(), 0);
        std::fill(summary_.begin(), summary_.end(), 0);
        pool_.clear();
        nodes_.clear();
        free_ = kNone;
        freeNodes_ = kNone;
        size_ = 0;
        stale_ = 0;
        lowest_ = 0;
    }

  private:
    struct Entry {
        VertexId vertex = kNoVertex;
        std::uint32_t slot = 0;
        std::uint32_t tag = 0;
        std::uint32_t version = 0;  // bumped by every move and erase: older nodes are stale
        Handle nextFree = kNone;    // in the free list
    };
    struct Node {
        Handle entry = kNone;
        std::uint32_t version = 0;  // the entry's version when pushed
        std::int32_t next = kNone;  // below it in its slot, or in the free list
    };
    static std::size_t index(std::int32_t h) { return static_cast<std::size_t>(h); }
    /// @pre bits != 0
    static std::size_t lowestBit(std::uint64_t bits) { return static_cast<std::size_t>(__builtin_ctzll(bits)); }
    bool current(const Node& n) const { return pool_[index(n.entry)].version == n.version; }

    void push(Handle h, Entry& e, std::uint32_t slot) {
        const std::size_t s = slot;
        if (s >= heads_.size()) grow(s);
        e.slot = slot;
        std::int32_t n = freeNodes_;
        if (n != kNone) {
            freeNodes_ = nodes_[index(n)].next;
        } else {
            n = newNode();
        }
        nodes_[index(n)] = Node{h, e.version, heads_[s]};
        if (heads_[s] == kNone) {
            words_[s / 64] |= std::uint64_t{1} << (s % 64);
            summary_[s / 4096] |= std::uint64_t{1} << (s / 64 % 64);
        }
        heads_[s] = n;
        if (size_ == 1 || s < lowest_) lowest_ = s;  // size_ counts the entry: 1 when it is the only one
    }

    /// push()'s slow path: a node past the pool's end (out of line so that push() inlines).
    [[gnu::noinline]] std::int32_t newNode() {
        if (nodes_.size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
            throw std::length_error("BucketQueue: more than 2^31 queue nodes");
        nodes_.push_back({});
        return static_cast<std::int32_t>(nodes_.size() - 1);
    }

    void freeNode(std::int32_t n) const {
        nodes_[index(n)].next = freeNodes_;
        freeNodes_ = n;
    }

    /// Pops the stale nodes off the top of slot @p s; its current top node, or kNone when none is
    /// left (the slot's bits are then cleared).
    std::int32_t dropStale(std::size_t s) const {
        std::int32_t n = heads_[s];
        while (n != kNone && !current(nodes_[index(n)])) {
            const std::int32_t next = nodes_[index(n)].next;
            freeNode(n);
            --stale_;
            n = next;
        }
        heads_[s] = n;
        if (n == kNone) clearBits(s);
        return n;
    }

    void clearBits(std::size_t s) const {
        words_[s / 64] &= ~(std::uint64_t{1} << (s % 64));
        if (words_[s / 64] == 0) summary_[s / 4096] &= ~(std::uint64_t{1} << (s / 64 % 64));
    }

    /// Drops every stale node (the current ones keep their order).
    [[gnu::noinline]] void sweep() const {
        for (std::size_t w = 0; w < words_.size(); ++w)
            for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) {
                const std::size_t s = 64 * w + lowestBit(bits);
                std::int32_t* link = &heads_[s];
                while (*link != kNone) {
                    const std::int32_t n = *link;
                    if (current(nodes_[index(n)])) {
                        link = &nodes_[index(n)].next;
                    } else {
                        *link = nodes_[index(n)].next;
                        freeNode(n);
                    }
                }
                if (heads_[s] == kNone) clearBits(s);
            }
        stale_ = 0;
    }

    [[gnu::noinline]] void grow(std::size_t s) {
        std::size_t n = std::max<std::size_t>(4096, heads_.size());
        while (n <= s) n *= 2;
        heads_.resize(n, kNone);
        words_.resize(n / 64, 0);
        summary_.resize(n / 4096, 0);
    }

    /// The lowest non-empty slot at or above @p from. @pre some slot at or above it is non-empty
    std::size_t findFrom(std::size_t from) const {
        std::size_t w = from / 64;
        std::uint64_t bits = words_[w] & (~std::uint64_t{0} << (from % 64));
        if (bits != 0) return 64 * w + lowestBit(bits);
        ++w;  // the next non-empty word, through the summary
        std::size_t g = w / 64;
        if (g >= summary_.size()) throw std::logic_error("BucketQueue: no entry above the lowest slot");
        std::uint64_t sum = summary_[g] & (~std::uint64_t{0} << (w % 64));
        while (sum == 0) {
            if (++g >= summary_.size()) throw std::logic_error("BucketQueue: no entry above the lowest slot");
            sum = summary_[g];
        }
        w = 64 * g + lowestBit(sum);
        return 64 * w + lowestBit(words_[w]);
    }

    std::vector<Entry> pool_;
    // Mutable: topSlot() and sweep() drop stale nodes, which changes no entry.
    mutable std::vector<Node> nodes_;
    mutable std::vector<std::int32_t> heads_;     // per slot: its top node, kNone when empty
    mutable std::vector<std::uint64_t> words_;    // bit s: slot s has a node
    mutable std::vector<std::uint64_t> summary_;  // bit w: words_[w] != 0
    Handle free_ = kNone;
    mutable std::int32_t freeNodes_ = kNone;
    std::size_t size_ = 0;
    mutable std::size_t stale_ = 0;   // nodes of moved or erased entries still in a slot
    mutable std::size_t lowest_ = 0;  // no slot below holds a current node
};

}  // namespace sensorplan
