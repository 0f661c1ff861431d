#pragma once
/// @file Per-vertex storage that costs nothing for vertices never touched on huge implicit graphs.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "sensorplan/core/Types.h"
#include "sensorplan/search/HugePageAllocator.h"

namespace sensorplan {

/// Maps vertices to values with a default for untouched vertices. Dense (a vector) when the id
/// bound is small, hashed otherwise, so a 6-DOF lattice with 32 steps per joint (2^30 ids) stores
/// only what the search touched.
///
/// The hashed form is an open-addressing table (linear probing, kNoVertex marks a free slot, no
/// erasure: entries are only set or all cleared). It lives in a few flat arrays, so building and
/// freeing a table of millions of entries is cheap; a node-based map took tens of milliseconds
/// just to free after a long search, which a planner's time limit must not pay for. The arrays
/// use huge pages (HugePageAllocator), which makes growing them cheap too.
template <class T>
class VertexMap {
  public:
    /// Id bounds up to this many entries are stored densely.
    static constexpr std::uint64_t kDenseLimit = std::uint64_t{1} << 24;

    VertexMap(std::uint64_t idBound, T defaultValue) : dense_(idBound <= kDenseLimit), default_(defaultValue) {
        if (dense_) values_.assign(static_cast<std::size_t>(idBound), defaultValue);
    }

    T get(VertexId v) const {
        if (dense_) return values_[static_cast<std::size_t>(v)];
        if (keys_.empty()) return default_;
        for (std::size_t i = slot(v);; i = (i + 1) & mask_) {
            if (keys_[i] == v) return values_[i];
            if (keys_[i] == kNoVertex) return default_;
        }
    }

    void set(VertexId v, T value) {
        if (dense_) {
            values_[static_cast<std::size_t>(v)] = value;
            return;
        }
        if (2 * (size_ + 1) > keys_.size()) grow();  // load factor at most 1/2
        std::size_t i = slot(v);
        while (keys_[i] != v && keys_[i] != kNoVertex) i = (i + 1) & mask_;
        if (keys_[i] == kNoVertex) {
            keys_[i] = v;
            ++size_;
        }
        values_[i] = value;
    }

    /// Resets every vertex to the default value.
    void clear() {
        if (dense_) {
            std::fill(values_.begin(), values_.end(), default_);
        } else {
            keys_.clear();
            values_.clear();
            size_ = 0;
            mask_ = 0;
            shift_ = 64;
        }
    }

    bool dense() const { return dense_; }
    /// Vertices stored by the hashed form (0 for the dense form).
    std::size_t storedCount() const { return size_; }

  private:
    std::size_t slot(VertexId v) const {
        // Fibonacci hashing: the high bits of the product spread lattice ids (regular strides) evenly.
        return static_cast<std::size_t>((v * 0x9E3779B97F4A7C15ULL) >> shift_);
    }

    void grow() {
        Array<VertexId> keys;
        Array<T> values;
        keys.swap(keys_);
        values.swap(values_);
        const std::size_t capacity = std::max<std::size_t>(16, 2 * keys.size());
        keys_.assign(capacity, kNoVertex);
        values_.assign(capacity, default_);
        mask_ = capacity - 1;
        shift_ = 64;
        for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
        size_ = 0;
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (keys[i] != kNoVertex) set(keys[i], values[i]);
    }

    template <class U>
    using Array = std::vector<U, HugePageAllocator<U>>;

    bool dense_;
    T default_;
    Array<T> values_;       // dense: by id; hashed: by slot
    Array<VertexId> keys_;  // hashed only: the vertex in each slot, kNoVertex when free
    std::size_t size_ = 0;
    std::size_t mask_ = 0;
    unsigned shift_ = 64;  // 64 - log2(capacity)
};

}  // namespace sensorplan
