#include "sensorplan/search/detail/GridGoalIndex.h"

#include <algorithm>
#include <limits>

namespace sensorplan {

void GridGoalIndex::init(std::int64_t width, std::int64_t height) {
    width_ = width;
    height_ = height;
    levelWidth_.assign(1, (width + 7) / 8);
    levelHeight_.assign(1, (height + 7) / 8);
    while (levelWidth_.back() > 1 || levelHeight_.back() > 1) {
        levelWidth_.push_back((levelWidth_.back() + 1) / 2);
        levelHeight_.push_back((levelHeight_.back() + 1) / 2);
    }
    words_.assign(static_cast<std::size_t>(levelWidth_[0] * levelHeight_[0]), 0);
    counts_.assign(levelWidth_.size(), {});
    for (std::size_t k = 1; k < levelWidth_.size(); ++k)
        counts_[k].assign(static_cast<std::size_t>(levelWidth_[k] * levelHeight_[k]), 0);
    size_ = 0;
}

std::size_t GridGoalIndex::wordOf(std::int64_t col, std::int64_t row, unsigned& bit) const {
    bit = static_cast<unsigned>((row % 8) * 8 + col % 8);
    return static_cast<std::size_t>((row / 8) * levelWidth_[0] + col / 8);
}

bool GridGoalIndex::contains(VertexId v) const {
    const auto id = static_cast<std::int64_t>(v);
    unsigned bit = 0;
    const std::size_t w = wordOf(id % width_, id / width_, bit);
    return (words_[w] >> bit) & 1u;
}

void GridGoalIndex::add(std::int64_t col, std::int64_t row, std::int64_t delta) {
    std::int64_t x = col / 8, y = row / 8;
    for (std::size_t k = 1; k < counts_.size(); ++k) {
        x /= 2;
        y /= 2;
        auto& c = counts_[k][static_cast<std::size_t>(y * levelWidth_[k] + x)];
        c = static_cast<std::uint32_t>(static_cast<std::int64_t>(c) + delta);
    }
}

void GridGoalIndex::insert(VertexId v) {
    const auto id = static_cast<std::int64_t>(v);
    const std::int64_t col = id % width_, row = id / width_;
    unsigned bit = 0;
    words_[wordOf(col, row, bit)] |= std::uint64_t{1} << bit;
    add(col, row, +1);
    ++size_;
}

void GridGoalIndex::erase(VertexId v) {
    const auto id = static_cast<std::int64_t>(v);
    const std::int64_t col = id % width_, row = id / width_;
    unsigned bit = 0;
    words_[wordOf(col, row, bit)] &= ~(std::uint64_t{1} << bit);
    add(col, row, -1);
    --size_;
}

std::uint32_t GridGoalIndex::count(int level, std::int64_t x, std::int64_t y) const {
    const auto k = static_cast<std::size_t>(level);
    const auto i = static_cast<std::size_t>(y * levelWidth_[k] + x);
    return level == 0 ? (words_[i] != 0 ? 1u : 0u) : counts_[k][i];
}

void GridGoalIndex::clear() {
    if (size_ == 0) return;
    heap_.clear();
    heap_.push_back(Node{0, static_cast<int>(levelWidth_.size()) - 1, 0, 0});
    while (!heap_.empty()) {  // (a stack here: every occupied node is visited and zeroed)
        const Node n = heap_.back();
        heap_.pop_back();
        const auto k = static_cast<std::size_t>(n.level);
        const auto i = static_cast<std::size_t>(n.y * levelWidth_[k] + n.x);
        if (n.level == 0) {
            words_[i] = 0;
            continue;
        }
        counts_[k][i] = 0;
        for (std::int64_t cy = 2 * n.y; cy <= 2 * n.y + 1 && cy < levelHeight_[k - 1]; ++cy)
            for (std::int64_t cx = 2 * n.x; cx <= 2 * n.x + 1 && cx < levelWidth_[k - 1]; ++cx)
                if (count(n.level - 1, cx, cy) != 0) heap_.push_back(Node{0, n.level - 1, cx, cy});
    }
    size_ = 0;
}

std::int64_t GridGoalIndex::nodeBound(int level, std::int64_t x, std::int64_t y, std::int64_t col,
                                      std::int64_t row) const {
    const std::int64_t side = std::int64_t{8} << level;
    const std::int64_t x0 = x * side, x1 = std::min(width_, x0 + side) - 1;
    const std::int64_t y0 = y * side, y1 = std::min(height_, y0 + side) - 1;
    const std::int64_t dx = col < x0 ? x0 - col : col > x1 ? col - x1 : 0;
    const std::int64_t dy = row < y0 ? y0 - row : row > y1 ? row - y1 : 0;
    return dx + dy;
}

std::pair<VertexId, std::int64_t> GridGoalIndex::nearest(std::int64_t col, std::int64_t row) const {
    constexpr std::int64_t kFar = std::numeric_limits<std::int64_t>::max();
    std::int64_t bestD = kFar, bestId = kFar;
    auto later = [](const Node& a, const Node& b) { return a.bound > b.bound; };  // (a min-heap by bound)
    heap_.clear();
    const int top = static_cast<int>(levelWidth_.size()) - 1;
    heap_.push_back(Node{nodeBound(top, 0, 0, col, row), top, 0, 0});
    while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end(), later);
        const Node n = heap_.back();
        heap_.pop_back();
        if (n.bound > bestD) break;  // (= may still hold a lower id)
        if (n.level == 0) {
            for (std::uint64_t bits = words_[static_cast<std::size_t>(n.y * levelWidth_[0] + n.x)]; bits != 0;
                 bits &= bits - 1) {
                const auto b = static_cast<std::int64_t>(__builtin_ctzll(bits));
                const std::int64_t c = n.x * 8 + b % 8, r = n.y * 8 + b / 8;
                const std::int64_t d = (c > col ? c - col : col - c) + (r > row ? r - row : row - r);
                const std::int64_t id = r * width_ + c;
                if (d < bestD || (d == bestD && id < bestId)) {
                    bestD = d;
                    bestId = id;
                }
            }
            continue;
        }
        const auto k = static_cast<std::size_t>(n.level - 1);
        for (std::int64_t cy = 2 * n.y; cy <= 2 * n.y + 1 && cy < levelHeight_[k]; ++cy)
            for (std::int64_t cx = 2 * n.x; cx <= 2 * n.x + 1 && cx < levelWidth_[k]; ++cx) {
                if (count(n.level - 1, cx, cy) == 0) continue;
                const std::int64_t bound = nodeBound(n.level - 1, cx, cy, col, row);
                if (bound > bestD) continue;
                heap_.push_back(Node{bound, n.level - 1, cx, cy});
                std::push_heap(heap_.begin(), heap_.end(), later);
            }
    }
    return {static_cast<VertexId>(bestId), bestD};
}

}  // namespace sensorplan
