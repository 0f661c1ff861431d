#pragma once
/// @file A list of vertex ids in 4 bytes each where they fit, in blocks that never move.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// A sequence of VertexIds read like a std::vector (size, [], at, front, back, iteration), kept in
/// 32 bits per id until an id needs more (then in 64 bits: a lattice of 2^36 ids), in blocks of
/// kBlock ids allocated one at a time. Why: the trajectory of a coverage run (1.4-1.6 moves per
/// cell), P-DFS's trunk and the markers' lists of touched vertices were std::vector<VertexId>s of
/// millions of entries: 8 bytes each, up to twice that in spare capacity, and three times it while
/// a doubling copied them (cover-pdfs at 1024^2: 25 MB for the trajectory alone). Here an entry
/// costs 4 bytes and growth at most one block, with no copy.
///
/// Blocks emptied by pop_back() are kept for the next push_back() (as a vector keeps its
/// capacity); clear() gives them back.
class IdVector {
  public:
    using value_type = VertexId;
    using size_type = std::size_t;
    using difference_type = std::ptrdiff_t;
    using reference = VertexId;
    using const_reference = VertexId;

    /// Ids per block (64 KiB narrow, 128 KiB wide).
    static constexpr std::size_t kBlockShift = 14;
    static constexpr std::size_t kBlock = std::size_t{1} << kBlockShift;

    class const_iterator {
      public:
        using iterator_category = std::random_access_iterator_tag;
        using value_type = VertexId;
        using difference_type = std::ptrdiff_t;
        using pointer = const VertexId*;
        using reference = VertexId;

        const_iterator() = default;
        const_iterator(const IdVector* v, std::size_t i) : v_(v), i_(i) {}
        VertexId operator*() const { return (*v_)[i_]; }
        VertexId operator[](difference_type k) const { return (*v_)[i_ + static_cast<std::size_t>(k)]; }
        const_iterator& operator++() { return ++i_, *this; }
        const_iterator operator++(int) { return {v_, i_++}; }
        const_iterator& operator--() { return --i_, *this; }
        const_iterator operator--(int) { return {v_, i_--}; }
        const_iterator& operator+=(difference_type k) { return i_ += static_cast<std::size_t>(k), *this; }
        const_iterator& operator-=(difference_type k) { return i_ -= static_cast<std::size_t>(k), *this; }
        friend const_iterator operator+(const_iterator a, difference_type k) { return a += k; }
        friend const_iterator operator+(difference_type k, const_iterator a) { return a += k; }
        friend const_iterator operator-(const_iterator a, difference_type k) { return a -= k; }
        friend difference_type operator-(const const_iterator& a, const const_iterator& b) {
            return static_cast<difference_type>(a.i_) - static_cast<difference_type>(b.i_);
        }
        friend bool operator==(const const_iterator& a, const const_iterator& b) { return a.i_ == b.i_; }
        friend bool operator!=(const const_iterator& a, const const_iterator& b) { return a.i_ != b.i_; }
        friend bool operator<(const const_iterator& a, const const_iterator& b) { return a.i_ < b.i_; }
        friend bool operator>(const const_iterator& a, const const_iterator& b) { return a.i_ > b.i_; }
        friend bool operator<=(const const_iterator& a, const const_iterator& b) { return a.i_ <= b.i_; }
        friend bool operator>=(const const_iterator& a, const const_iterator& b) { return a.i_ >= b.i_; }

      private:
        const IdVector* v_ = nullptr;
        std::size_t i_ = 0;
    };
    using iterator = const_iterator;

    IdVector() = default;
    IdVector(std::initializer_list<VertexId> ids) {
        for (VertexId v : ids) push_back(v);
    }
    IdVector& operator=(std::initializer_list<VertexId> ids) {
        clear();
        for (VertexId v : ids) push_back(v);
        return *this;
    }
    /// A copy as a std::vector (for callers that take one; it costs 8 bytes per id).
    operator std::vector<VertexId>() const { return std::vector<VertexId>(begin(), end()); }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    VertexId operator[](std::size_t i) const {
        return wide_ ? wideBlocks_[i >> kBlockShift][i & (kBlock - 1)]
                     : narrowBlocks_[i >> kBlockShift][i & (kBlock - 1)];
    }
    /// @throws std::out_of_range when @p i >= size()
    VertexId at(std::size_t i) const {
        if (i >= size_)
            throw std::out_of_range("IdVector::at: index " + std::to_string(i) + " of " + std::to_string(size_));
        return (*this)[i];
    }
    VertexId front() const { return (*this)[0]; }
    VertexId back() const { return (*this)[size_ - 1]; }
    const_iterator begin() const { return {this, 0}; }
    const_iterator end() const { return {this, size_}; }

    void push_back(VertexId v) {
        if (!wide_ && v > UINT32_MAX) widen();
        if (wide_)
            pushInto(wideBlocks_, v);
        else
            pushInto(narrowBlocks_, static_cast<std::uint32_t>(v));
        ++size_;
    }
    /// Overwrites entry @p i. @pre i < size()
    void set(std::size_t i, VertexId v) {
        if (!wide_ && v > UINT32_MAX) widen();
        if (wide_)
            wideBlocks_[i >> kBlockShift][i & (kBlock - 1)] = v;
        else
            narrowBlocks_[i >> kBlockShift][i & (kBlock - 1)] = static_cast<std::uint32_t>(v);
    }
    /// Drops the entries from @p n on. @pre n <= size()
    void truncate(std::size_t n) {
        while (size_ > n) pop_back();
    }
    /// @pre !empty()
    void pop_back() {
        --size_;
        if (wide_)
            wideBlocks_[size_ >> kBlockShift].pop_back();
        else
            narrowBlocks_[size_ >> kBlockShift].pop_back();
    }
    void clear() {
        narrowBlocks_.clear();
        narrowBlocks_.shrink_to_fit();
        wideBlocks_.clear();
        wideBlocks_.shrink_to_fit();
        size_ = 0;
        wide_ = false;
    }
    /// Bytes of the blocks held.
    std::size_t bytes() const {
        return narrowBlocks_.size() * kBlock * sizeof(std::uint32_t) + wideBlocks_.size() * kBlock * sizeof(VertexId);
    }

    friend bool operator==(const IdVector& a, const IdVector& b) { return equal(a, b); }
    friend bool operator!=(const IdVector& a, const IdVector& b) { return !equal(a, b); }
    friend bool operator==(const IdVector& a, const std::vector<VertexId>& b) { return equal(a, b); }
    friend bool operator!=(const IdVector& a, const std::vector<VertexId>& b) { return !equal(a, b); }
    friend bool operator==(const std::vector<VertexId>& a, const IdVector& b) { return equal(b, a); }
    friend bool operator!=(const std::vector<VertexId>& a, const IdVector& b) { return !equal(b, a); }

  private:
    template <class Seq>
    static bool equal(const IdVector& a, const Seq& b) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i] != b[i]) return false;
        return true;
    }

    template <class U>
    void pushInto(std::vector<std::vector<U>>& blocks, U v) {
        const std::size_t b = size_ >> kBlockShift;
        if (b == blocks.size()) {
            blocks.emplace_back();
            if (b > 0) blocks.back().reserve(kBlock);  // the first grows as it fills: short lists stay small
        }
        blocks[b].push_back(v);
    }

    void widen() {
        for (const std::vector<std::uint32_t>& narrow : narrowBlocks_) {
            wideBlocks_.emplace_back();
            wideBlocks_.back().reserve(kBlock);
            wideBlocks_.back().assign(narrow.begin(), narrow.end());
        }
        narrowBlocks_.clear();
        narrowBlocks_.shrink_to_fit();
        wide_ = true;
    }

    std::vector<std::vector<std::uint32_t>> narrowBlocks_;  // while every id fits 32 bits
    std::vector<std::vector<VertexId>> wideBlocks_;         // from the first id that does not
    std::size_t size_ = 0;
    bool wide_ = false;
};

}  // namespace sensorplan
