#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

#include "sensorplan/search/detail/GridKeyIndex.h"

namespace sensorplan {
namespace {

constexpr std::uint32_t kOut = GridKeyIndex::kNone;

/// The least key w + 2 |v - (col, row)|_1 by a scan of every cell.
std::int64_t scan(const std::vector<std::uint32_t>& weight, std::int64_t width, std::int64_t col, std::int64_t row) {
    std::int64_t best = -1;
    for (std::size_t v = 0; v < weight.size(); ++v) {
        if (weight[v] == kOut) continue;
        const std::int64_t c = static_cast<std::int64_t>(v) % width, r = static_cast<std::int64_t>(v) / width;
        const std::int64_t key = weight[v] + 2 * (std::abs(c - col) + std::abs(r - row));
        if (best < 0 || key < best) best = key;
    }
    return best;
}

TEST(GridKeyIndex, NearestMatchesAScanThroughInsertsAndErases) {
    // Odd sides (partial words and nodes at the borders), weights with many ties.
    for (const auto& [width, height] : {std::pair<std::int64_t, std::int64_t>{37, 21}, {8, 8}, {1, 50}, {130, 3}}) {
        std::mt19937 rng(7);
        GridKeyIndex index;
        index.init(width, height);
        std::vector<std::uint32_t> weight(static_cast<std::size_t>(width * height), kOut);
        auto w = [&](VertexId v) { return weight[v]; };
        std::size_t members = 0, checks = 0;
        for (int step = 0; step < 3000; ++step) {
            const VertexId v = rng() % weight.size();
            if (weight[v] == kOut) {
                weight[v] = rng() % 9;
                index.insert(v, weight[v]);
                ++members;
            } else if (rng() % 2 == 0) {
                weight[v] = kOut;  // (erase reads the others' weights, not v's)
                index.erase(v, w);
                --members;
            }
            ASSERT_EQ(index.size(), members);
            if (members == 0) continue;
            const std::int64_t col = rng() % width, row = rng() % height;
            const auto [u, key] = index.nearest(col, row, w);
            ASSERT_EQ(key, scan(weight, width, col, row)) << width << "x" << height << " step " << step;
            ASSERT_NE(weight.at(u), kOut);  // a member, and of that key
            ASSERT_EQ(key, weight[u] + 2 * (std::abs(static_cast<std::int64_t>(u) % width - col) +
                                            std::abs(static_cast<std::int64_t>(u) / width - row)));
            ++checks;
        }
        EXPECT_GT(checks, 1000u);
        index.clear();
        EXPECT_TRUE(index.empty());
        index.insert(0, 5);  // (cleared: the old minima are gone too)
        EXPECT_EQ(index.nearest(width - 1, height - 1, [](VertexId) { return 5u; }),
                  (std::pair<VertexId, std::int64_t>{0, 5 + 2 * (width - 1 + height - 1)}));
    }
}

}  // namespace
}  // namespace sensorplan
