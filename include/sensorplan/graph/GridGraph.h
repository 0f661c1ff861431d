#pragma once
/// @file A 4-connected W x H grid with blocked cells and cut edges: the thesis's ch. 5-7 test bed.
#include <cstdint>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/graph/GridGeometry.h"

namespace sensorplan {

/// A 4-connected grid of width x height cells. The topology (Graph::neighbors) is the full grid,
/// as the robot assumes; the blocked cells and cut edges are the true world, read only by a
/// GridSensor and by the oracle (trueNeighbors, reachableFrom). Vertex id = y * width + x; x is
/// the column, y the row, both from 0.
///
/// Compass names, the one convention of the library (cell-closing's preference schemes and
/// headings use them): as a map file is printed, row 0 first, north is y - 1, south y + 1, east
/// x + 1, west x - 1. Task-space grids (TaskGrid, SheetGraph) name axes, not compass points.
///
/// Final: its gridGeometry() promises that neighbors() and distanceLowerBound() are the
/// geometry's, which a derived class could break.
class GridGraph final : public Graph {
  public:
    /// Largest grid accepted (cells); larger ones are refused so a bad map cannot exhaust memory.
    static constexpr std::uint64_t kMaxCells = GridGeometry::kMaxCells;

    /// @throws std::invalid_argument when a dimension is zero or the grid exceeds kMaxCells.
    GridGraph(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    VertexId id(int x, int y) const { return static_cast<VertexId>(y) * width_ + x; }
    int x(VertexId v) const { return static_cast<int>(v % width_); }
    int y(VertexId v) const { return static_cast<int>(v / width_); }
    bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

    void setBlocked(VertexId v, bool blocked = true);
    bool blocked(VertexId v) const { return blocked_[v] != 0; }
    /// Cuts the edge between two 4-adjacent cells (an obstacle between them).
    /// @throws std::invalid_argument when the cells are not adjacent.
    void cutEdge(VertexId u, VertexId v);
    bool cut(VertexId u, VertexId v) const;
    std::size_t cutEdgeCount() const { return cut_.size(); }

    /// The truth: a move u -> v between adjacent cells succeeds iff neither cell is blocked and
    /// the edge is not cut.
    bool passable(VertexId u, VertexId v) const;

    /// Neighbours over passable edges (the true graph the oracle searches).
    void trueNeighbors(VertexId v, std::vector<VertexId>& out) const;
    /// The oracle: per cell, 1 when it is reachable from @p start over passable edges
    /// (breadth-first over trueNeighbors), start included (even when blocked). Agents never see it.
    std::vector<char> reachableFrom(VertexId start) const;

    // Graph
    /// Order: east, south, west, north (x + 1, y + 1, x - 1, y - 1), every agent's tie-break order.
    void neighbors(VertexId v, std::vector<VertexId>& out) const override;
    /// Calls @p fn(w) for each neighbour in neighbors()'s order, inline and without a list (the
    /// markers' breadth-first sweeps visit every vertex per recomputation; the virtual call, the
    /// list and the division by the width were most of their time). GridGeometry::forEachNeighbor.
    template <class Fn>
    void forEachNeighbor(VertexId v, Fn&& fn) const {
        geometry_.forEachNeighbor(v, std::forward<Fn>(fn));
    }
    std::uint64_t idBound() const override { return static_cast<std::uint64_t>(width_) * height_; }
    std::optional<std::uint64_t> vertexCount() const override { return idBound(); }
    bool isVertex(VertexId v) const override { return v < idBound(); }
    /// Manhattan distance (manhattan() for vertices).
    std::uint64_t distanceLowerBound(VertexId a, VertexId b) const override;
    /// y(v) without a division (GridGeometry::rowOf). @pre v < kMaxCells
    std::uint64_t rowOf(VertexId v) const { return geometry_.rowOf(v); }
    /// The Manhattan distance of two vertices, inline and without a division. @pre both below idBound()
    std::uint64_t manhattan(VertexId a, VertexId b) const { return geometry_.manhattan(a, b); }
    /// Ids, neighbour order and bound are exactly the geometry's (for Knowledge and the markers).
    const GridGeometry* gridGeometry() const override { return &geometry_; }
    void vertices(std::vector<VertexId>& out) const override;
    std::string describe(VertexId v) const override;

  private:
    static std::uint64_t edgeKey(VertexId u, VertexId v);
    int width_;
    int height_;
    GridGeometry geometry_;
    std::vector<std::uint8_t> blocked_;
    std::unordered_set<std::uint64_t> cut_;
};

}  // namespace sensorplan
