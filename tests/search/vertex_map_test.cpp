// VertexMap: dense for small id bounds, an open-addressing table for huge ones; both must behave
// like a map with a default value.
#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

#include "sensorplan/search/VertexMap.h"

namespace sensorplan {
namespace {

GTEST_TEST(VertexMap, HashedFormAgreesWithAReferenceMapThroughGrowthAndClear) {
    // Setup: an id bound of 2^40 (hashed), 200k random sets over a range with repeats.
    // Expect: every get equals what a std::unordered_map with the same default says.
    VertexMap<int> map(std::uint64_t{1} << 40, -1);
    ASSERT_FALSE(map.dense());
    std::unordered_map<VertexId, int> ref;
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<VertexId> id(0, 300000);
    for (int i = 0; i < 200000; ++i) {
        const VertexId v = id(rng) * 4096;  // lattice-like strides
        map.set(v, i);
        ref[v] = i;
    }
    EXPECT_EQ(map.storedCount(), ref.size());
    for (VertexId v = 0; v <= 300000; v += 7) {
        const auto it = ref.find(v * 4096);
        EXPECT_EQ(map.get(v * 4096), it == ref.end() ? -1 : it->second);
    }
    EXPECT_EQ(map.get(1), -1);  // never set
    map.clear();
    EXPECT_EQ(map.storedCount(), 0u);
    EXPECT_EQ(map.get(ref.begin()->first), -1);
    map.set(5, 9);
    EXPECT_EQ(map.get(5), 9);
}

GTEST_TEST(VertexMap, DenseFormForSmallBounds) {
    VertexMap<int> map(100, 7);
    ASSERT_TRUE(map.dense());
    EXPECT_EQ(map.get(42), 7);
    map.set(42, 1);
    EXPECT_EQ(map.get(42), 1);
    map.clear();
    EXPECT_EQ(map.get(42), 7);
}

}  // namespace
}  // namespace sensorplan
