#pragma once
/// @file The id arithmetic of a 4-connected grid: what the markers and Knowledge need of a grid to
/// walk its neighbours and compute its bound inline (Graph::gridGeometry()).
#include <cstdint>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// A W x H grid of ids y * W + x, 4-connected, neighbours in the order east, south, west, north
/// (x + 1, y + 1, x - 1, y - 1), at most 2^26 cells. No obstacles: topology and metric only.
class GridGeometry {
  public:
    /// Largest grid (cells) whose rows rowOf() computes exactly.
    static constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 26;

    /// @pre 0 < width, 0 < height, width * height <= kMaxCells (GridGraph checks them)
    GridGeometry(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    std::uint64_t cells() const { return static_cast<std::uint64_t>(width_) * height_; }

    /// y(v) without a division. The column comes without one too: for ids n < 2^26 = kMaxCells
    /// and 2^F >= width 2^26, c = ceil(2^F / width) gives floor(n c / 2^F) = floor(n / width)
    /// (Lemire, Kaser, Kurz, "Faster remainder by direct computation", 2019), and n c < 2^54
    /// fits 64 bits. @pre v < kMaxCells
    std::uint64_t rowOf(VertexId v) const { return (v * rowReciprocal_) >> rowShift_; }

    /// Calls @p fn(w) for each neighbour of @p v in the grid's order, inline and without a list.
    template <class Fn>
    void forEachNeighbor(VertexId v, Fn&& fn) const {
        const std::uint64_t w = static_cast<std::uint64_t>(width_);
        const std::uint64_t row = rowOf(v);
        const std::uint64_t x = v - row * w;
        if (x + 1 < w) fn(v + 1);
        if (v + w < cells()) fn(v + w);
        if (x > 0) fn(v - 1);
        if (v >= w) fn(v - w);
    }

    /// The Manhattan distance of two cells, inline and without a division. @pre both below cells()
    std::uint64_t manhattan(VertexId a, VertexId b) const {
        const std::uint64_t w = static_cast<std::uint64_t>(width_);
        const std::uint64_t ra = rowOf(a), rb = rowOf(b);
        const std::uint64_t xa = a - ra * w, xb = b - rb * w;
        return (xa > xb ? xa - xb : xb - xa) + (ra > rb ? ra - rb : rb - ra);
    }

  private:
    int width_;
    int height_;
    unsigned rowShift_ = 0;            // F: 26 + ceil(log2 width)
    std::uint64_t rowReciprocal_ = 0;  // ceil(2^F / width): row = id * it >> F
};

}  // namespace sensorplan
