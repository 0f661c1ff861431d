#pragma once
/// @file A set of weighted grid cells that answers "the member of least weight + 2 x Manhattan
/// distance" (the focused marker's vertices parked out of its bucket queue on grids).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// A set of cells of a W x H grid (ids y * W + x), each with a 32-bit weight w the caller keeps
/// (passed back in as weight(v): the index stores only the minima), answering nearest(c): the
/// member of least key w(v) + 2 |v - c|_1 (the first found on ties: a plateau of equal keys is
/// not swept to find its lowest id). Cells are one 64-bit word per
/// 8 x 8 block; over the words a pyramid (each node 2 x 2 of the level below, up to one root)
/// of the least weight under each node. nearest() searches it best first by a node's least
/// weight + 2 x the distance from c to its box, reading only nodes that may hold the answer and
/// their children; insert is O(log W); erase re-reads the weights of its word (up to 63) and
/// then 4 nodes a level while the minimum changes. A member's weight must not change while it is
/// in the set (erase it, then insert it again). Memory: 1/8 byte a cell for the words, 1/16 for
/// the minima (4 bytes per word, 4/3 that with the levels above).
class GridKeyIndex {
  public:
    static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

    /// An empty set over a @p width x @p height grid.
    void init(std::int64_t width, std::int64_t height) {
        width_ = width;
        height_ = height;
        levelWidth_.assign(1, (width + 7) / 8);
        levelHeight_.assign(1, (height + 7) / 8);
        while (levelWidth_.back() > 1 || levelHeight_.back() > 1) {
            levelWidth_.push_back((levelWidth_.back() + 1) / 2);
            levelHeight_.push_back((levelHeight_.back() + 1) / 2);
        }
        words_.assign(static_cast<std::size_t>(levelWidth_[0] * levelHeight_[0]), 0);
        mins_.assign(levelWidth_.size(), {});
        for (std::size_t k = 0; k < levelWidth_.size(); ++k)
            mins_[k].assign(static_cast<std::size_t>(levelWidth_[k] * levelHeight_[k]), kNone);
        size_ = 0;
    }
    bool empty() const { return size_ == 0; }
    std::size_t size() const { return size_; }

    /// @pre v is a cell of the grid, not in the set, and @p w < kNone
    void insert(VertexId v, std::uint32_t w) {
        const auto id = static_cast<std::int64_t>(v);
        std::int64_t x = id % width_ / 8, y = id / width_ / 8;
        words_[word(x, y)] |= std::uint64_t{1} << bit(id);
        for (std::size_t k = 0; k < mins_.size(); ++k, x /= 2, y /= 2) {
            std::uint32_t& m = mins_[k][static_cast<std::size_t>(y * levelWidth_[k] + x)];
            if (m <= w) break;  // (and so are the levels above)
            m = w;
        }
        ++size_;
    }

    /// @pre v is in the set; @p weight(x) gives every member's weight
    template <class Weight>
    void erase(VertexId v, Weight&& weight) {
        const auto id = static_cast<std::int64_t>(v);
        std::int64_t x = id % width_ / 8, y = id / width_ / 8;
        const std::size_t wi = word(x, y);
        words_[wi] &= ~(std::uint64_t{1} << bit(id));
        --size_;
        std::uint32_t m = kNone;
        for (std::uint64_t bits = words_[wi]; bits != 0; bits &= bits - 1)
            m = std::min(m, weight(cellOf(x, y, __builtin_ctzll(bits))));
        mins_[0][wi] = m;
        for (std::size_t k = 1; k < mins_.size(); ++k) {
            x /= 2;
            y /= 2;
            std::uint32_t low = kNone;
            for (std::int64_t cy = 2 * y; cy <= 2 * y + 1 && cy < levelHeight_[k - 1]; ++cy)
                for (std::int64_t cx = 2 * x; cx <= 2 * x + 1 && cx < levelWidth_[k - 1]; ++cx)
                    low = std::min(low, mins_[k - 1][static_cast<std::size_t>(cy * levelWidth_[k - 1] + cx)]);
            std::uint32_t& node = mins_[k][static_cast<std::size_t>(y * levelWidth_[k] + x)];
            if (node == low) break;
            node = low;
        }
    }

    /// Empties the set in time proportional to the nodes its members occupy.
    void clear() {
        if (size_ == 0) return;
        heap_.clear();
        heap_.push_back(Node{0, static_cast<int>(levelWidth_.size()) - 1, 0, 0});
        while (!heap_.empty()) {  // (a stack here: every occupied node is visited and reset)
            const Node n = heap_.back();
            heap_.pop_back();
            const auto k = static_cast<std::size_t>(n.level);
            const auto i = static_cast<std::size_t>(n.y * levelWidth_[k] + n.x);
            mins_[k][i] = kNone;
            if (n.level == 0) {
                words_[i] = 0;
                continue;
            }
            forChildren(n, [&](std::int64_t cx, std::int64_t cy, std::uint32_t) {
                heap_.push_back(Node{0, n.level - 1, cx, cy});
            });
        }
        size_ = 0;
    }

    /// A member of least key w + 2 |v - (@p col, @p row)|_1 and that key. @pre !empty()
    template <class Weight>
    std::pair<VertexId, std::int64_t> nearest(std::int64_t col, std::int64_t row, Weight&& weight) const {
        constexpr std::int64_t kFar = std::numeric_limits<std::int64_t>::max();
        std::int64_t bestKey = kFar;
        VertexId best = kNoVertex;
        auto later = [](const Node& a, const Node& b) { return a.bound > b.bound; };  // (a min-heap by bound)
        heap_.clear();
        heap_.push_back(root(col, row));
        while (!heap_.empty()) {
            std::pop_heap(heap_.begin(), heap_.end(), later);
            const Node n = heap_.back();
            heap_.pop_back();
            if (n.bound >= bestKey) break;
            if (n.level == 0) {
                for (std::uint64_t bits = words_[word(n.x, n.y)]; bits != 0; bits &= bits - 1) {
                    const VertexId v = cellOf(n.x, n.y, __builtin_ctzll(bits));
                    const std::int64_t key = std::int64_t{weight(v)} + 2 * manhattan(v, col, row);
                    if (key < bestKey) {
                        bestKey = key;
                        best = v;
                    }
                }
                continue;
            }
            forChildren(n, [&](std::int64_t cx, std::int64_t cy, std::uint32_t m) {
                const std::int64_t bound = m + 2 * boxDistance(n.level - 1, cx, cy, col, row);
                if (bound >= bestKey) return;
                heap_.push_back(Node{bound, n.level - 1, cx, cy});
                std::push_heap(heap_.begin(), heap_.end(), later);
            });
        }
        return {best, bestKey};
    }

    /// Appends to @p out every member of key at most @p threshold (they stay in the set) and
    /// returns a lower bound of the others' keys (the least bound of the nodes it did not open,
    /// and of the keys it read above the threshold): one pass for all that must go at once.
    template <class Weight>
    std::int64_t below(std::int64_t col, std::int64_t row, std::int64_t threshold, Weight&& weight,
                       std::vector<VertexId>& out) const {
        std::int64_t rest = std::numeric_limits<std::int64_t>::max();
        if (size_ == 0) return rest;
        heap_.clear();
        heap_.push_back(root(col, row));
        while (!heap_.empty()) {  // (a stack here)
            const Node n = heap_.back();
            heap_.pop_back();
            if (n.bound > threshold) {
                rest = std::min(rest, n.bound);
                continue;
            }
            if (n.level == 0) {
                for (std::uint64_t bits = words_[word(n.x, n.y)]; bits != 0; bits &= bits - 1) {
                    const VertexId v = cellOf(n.x, n.y, __builtin_ctzll(bits));
                    const std::int64_t key = std::int64_t{weight(v)} + 2 * manhattan(v, col, row);
                    if (key <= threshold) {
                        out.push_back(v);
                    } else {
                        rest = std::min(rest, key);
                    }
                }
                continue;
            }
            forChildren(n, [&](std::int64_t cx, std::int64_t cy, std::uint32_t m) {
                heap_.push_back(Node{m + 2 * boxDistance(n.level - 1, cx, cy, col, row), n.level - 1, cx, cy});
            });
        }
        return rest;
    }

  private:
    struct Node {
        std::int64_t bound;
        int level;          // 0: a word (8 x 8 cells); level k: 2^k x 2^k words
        std::int64_t x, y;  // the node's column and row at its level
    };
    std::size_t word(std::int64_t x, std::int64_t y) const { return static_cast<std::size_t>(y * levelWidth_[0] + x); }
    unsigned bit(std::int64_t id) const { return static_cast<unsigned>((id / width_ % 8) * 8 + id % width_ % 8); }
    VertexId cellOf(std::int64_t x, std::int64_t y, int b) const {
        return static_cast<VertexId>((y * 8 + b / 8) * width_ + x * 8 + b % 8);
    }
    /// Calls f(x, y, min) for each occupied child of @p n (level >= 1).
    template <class F>
    void forChildren(const Node& n, F&& f) const {
        const auto k = static_cast<std::size_t>(n.level - 1);
        for (std::int64_t cy = 2 * n.y; cy <= 2 * n.y + 1 && cy < levelHeight_[k]; ++cy)
            for (std::int64_t cx = 2 * n.x; cx <= 2 * n.x + 1 && cx < levelWidth_[k]; ++cx) {
                const std::uint32_t m = mins_[k][static_cast<std::size_t>(cy * levelWidth_[k] + cx)];
                if (m != kNone) f(cx, cy, m);
            }
    }
    /// The top level's one node, bounded by its least weight and its box's distance.
    Node root(std::int64_t col, std::int64_t row) const {
        const int top = static_cast<int>(levelWidth_.size()) - 1;
        return Node{mins_[static_cast<std::size_t>(top)][0] + 2 * boxDistance(top, 0, 0, col, row), top, 0, 0};
    }
    /// |v's column - col| + |v's row - row|.
    std::int64_t manhattan(VertexId v, std::int64_t col, std::int64_t row) const {
        const auto id = static_cast<std::int64_t>(v);
        const std::int64_t c = id % width_, r = id / width_;
        return (c > col ? c - col : col - c) + (r > row ? r - row : row - r);
    }
    /// Manhattan distance from (col, row) to the box of node (x, y) at @p level.
    std::int64_t boxDistance(int level, std::int64_t x, std::int64_t y, std::int64_t col, std::int64_t row) const {
        const std::int64_t side = std::int64_t{8} << level;
        const std::int64_t x0 = x * side, x1 = std::min(width_, x0 + side) - 1;
        const std::int64_t y0 = y * side, y1 = std::min(height_, y0 + side) - 1;
        const std::int64_t dx = col < x0 ? x0 - col : col > x1 ? col - x1 : 0;
        const std::int64_t dy = row < y0 ? y0 - row : row > y1 ? row - y1 : 0;
        return dx + dy;
    }

    std::int64_t width_ = 0, height_ = 0;
    std::vector<std::int64_t> levelWidth_, levelHeight_;  // nodes per row and column, by level
    std::vector<std::uint64_t> words_;                    // bit (y % 8) * 8 + x % 8 of block (x / 8, y / 8)
    std::vector<std::vector<std::uint32_t>> mins_;        // by level: the least weight under each node, kNone if none
    std::size_t size_ = 0;
    mutable std::vector<Node> heap_;  // nearest()'s frontier
};

}  // namespace sensorplan
