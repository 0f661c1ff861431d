#pragma once
/// @file Per-vertex storage that costs nothing for vertices never touched on huge implicit graphs.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sensorplan/graph/Types.h"

namespace sensorplan {

/// Maps vertices to values with a default for untouched vertices. Dense (a vector) when the id
/// bound is small, hashed otherwise, so a 6-DOF lattice with 32 steps per joint (2^30 ids) stores
/// only what the search touched.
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
        auto it = map_.find(v);
        return it == map_.end() ? default_ : it->second;
    }

    void set(VertexId v, T value) {
        if (dense_)
            values_[static_cast<std::size_t>(v)] = value;
        else
            map_[v] = value;
    }

    /// Resets every vertex to the default value.
    void clear() {
        if (dense_)
            std::fill(values_.begin(), values_.end(), default_);
        else
            map_.clear();
    }

    bool dense() const { return dense_; }

  private:
    bool dense_;
    T default_;
    std::vector<T> values_;
    std::unordered_map<VertexId, T> map_;
};

}  // namespace sensorplan
