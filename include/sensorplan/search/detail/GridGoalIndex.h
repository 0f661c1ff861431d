#pragma once
/// @file A set of grid cells that answers "the nearest member by Manhattan distance" (the focused
/// marker's goals that no search has reached yet).
#include <cstdint>
#include <utility>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// A set of cells of a W x H grid (ids y * W + x) with insert, erase and nearest(): the member of
/// least Manhattan distance to a cell, the lowest id on ties. Cells are kept as one 64-bit word
/// per 8 x 8 block, and above the words a pyramid of counts (each node the sum of its 2 x 2
/// children, up to one root); nearest() searches the pyramid best first by the distance from the
/// cell to each node's box, so it reads the nodes whose box lies nearer than the answer and their
/// 4 children: about 4 log2(W) + the answer's ring, not the set. insert/erase are O(log W).
/// Memory: 1/8 byte a cell for the words, 1/64 for the counts.
class GridGoalIndex {
  public:
    /// An empty set over a @p width x @p height grid.
    void init(std::int64_t width, std::int64_t height);
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }
    bool contains(VertexId v) const;
    /// @pre v is a cell of the grid and not in the set
    void insert(VertexId v);
    /// @pre v is in the set
    void erase(VertexId v);
    /// Empties the set in time proportional to its members (the nodes they occupy).
    void clear();
    /// The member nearest to cell (@p col, @p row) and its Manhattan distance. @pre !empty()
    std::pair<VertexId, std::int64_t> nearest(std::int64_t col, std::int64_t row) const;

  private:
    struct Node {
        std::int64_t bound;  // Manhattan distance from the query cell to the node's box
        int level;           // 0: a word (8 x 8 cells); level k: 2^k x 2^k words
        std::int64_t x, y;   // the node's column and row at its level
    };
    std::size_t wordOf(std::int64_t col, std::int64_t row, unsigned& bit) const;
    void add(std::int64_t col, std::int64_t row, std::int64_t delta);
    std::int64_t nodeBound(int level, std::int64_t x, std::int64_t y, std::int64_t col, std::int64_t row) const;
    std::uint32_t count(int level, std::int64_t x, std::int64_t y) const;

    std::int64_t width_ = 0, height_ = 0;
    std::vector<std::int64_t> levelWidth_, levelHeight_;  // nodes per row and column, by level
    std::vector<std::uint64_t> words_;                    // level 0: bit (y % 8) * 8 + x % 8 of block (x / 8, y / 8)
    std::vector<std::vector<std::uint32_t>> counts_;      // levels 1..: members under each node
    std::size_t size_ = 0;
    mutable std::vector<Node> heap_;  // nearest()'s frontier
};

}  // namespace sensorplan
