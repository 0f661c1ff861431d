// VertexMap: dense for small id bounds, an open-addressing table for huge ones; both must behave
// like a map with a default value.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <unordered_map>

#include "sensorplan/search/HugePageAllocator.h"
#include "sensorplan/search/PrefaultPages.h"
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

GTEST_TEST(VertexMap, GrowsIncrementallyWithEveryGetRightDuringTheMove) {
    // Setup: a hashed map filled one key at a time, with updates of old keys mixed in.
    // Expect: a growth is spread over many sets (growing() stays true for a while, each set moves
    // at most kMigrateSlots old slots, so it lasts at least old capacity / kMigrateSlots sets),
    // and during it every get, forEach and storedCount agree with a reference map.
    VertexMap<std::uint32_t> map(std::uint64_t{1} << 50, 77);
    std::map<VertexId, std::uint32_t> ref;
    std::vector<VertexId> keys;  // ref's keys, to pick one at random
    std::mt19937_64 rng(11);
    std::size_t growths = 0, setsWhileGrowing = 0, longestGrowth = 0, run = 0, capacityAtStart = 0;
    for (std::uint32_t i = 0; i < 40000; ++i) {
        const bool update = !keys.empty() && rng() % 3 == 0;
        const VertexId v = update ? keys[rng() % keys.size()] : (rng() >> 16) * 3;  // ids below 2^50
        if (!ref.count(v)) keys.push_back(v);
        const bool wasGrowing = map.growing();
        const std::size_t bytesBefore = map.bytes();
        map.set(v, i);
        ref[v] = i;
        if (map.growing()) {
            if (!wasGrowing) {
                ++growths;
                run = 0;
                capacityAtStart = bytesBefore / (sizeof(VertexId) + sizeof(std::uint32_t));
            }
            ++setsWhileGrowing;
            longestGrowth = std::max(longestGrowth, ++run);
            if (capacityAtStart >= 1024) {
                ASSERT_LE(run * VertexMap<std::uint32_t>::kMigrateSlots,
                          capacityAtStart + VertexMap<std::uint32_t>::kMigrateSlots);
            }
            // Spot checks while two tables are in use: a key just set, an old one, an absent one.
            ASSERT_EQ(map.get(v), i);
            const VertexId old = keys[rng() % keys.size()];
            ASSERT_EQ(map.get(old), ref[old]);
            ASSERT_EQ(map.get(v + 1), ref.count(v + 1) ? ref[v + 1] : 77u);
        }
        ASSERT_EQ(map.storedCount(), ref.size());
        if (i % 4999 == 0) {
            std::map<VertexId, std::uint32_t> seen;
            map.forEach([&](VertexId w, std::uint32_t x) { ASSERT_TRUE(seen.emplace(w, x).second) << w; });
            ASSERT_EQ(seen, ref);
        }
    }
    EXPECT_GE(growths, 10u);
    EXPECT_GT(longestGrowth, 1000u);  // the largest growth was spread over many sets
    EXPECT_GT(setsWhileGrowing, longestGrowth);
    for (const auto& [v, x] : ref) ASSERT_EQ(map.get(v), x);
    // At most 3/4 full: bytes stay within (4/3 .. 16/3) x entries x slot size, counting a growth.
    EXPECT_LE(map.bytes(), ref.size() * (sizeof(VertexId) + sizeof(std::uint32_t)) * 16 / 3);
}

GTEST_TEST(VertexMap, UpdateEachAndCopiesDuringGrowth) {
    VertexMap<std::uint32_t> map(std::uint64_t{1} << 40, 0);
    std::uint32_t n = 0;
    while (!map.growing() || n < 2000) {  // stop in the middle of a growth
        map.set(VertexId{n} * 7919, n + 1);
        ++n;
    }
    ASSERT_TRUE(map.growing());
    const VertexMap<std::uint32_t> copy = map;
    map.updateEach([](std::uint32_t& x) { x *= 2; });
    for (std::uint32_t i = 1; i <= n; ++i) {
        ASSERT_EQ(map.get(VertexId{i - 1} * 7919), 2 * i);
        ASSERT_EQ(copy.get(VertexId{i - 1} * 7919), i);
    }
    EXPECT_EQ(map.get(5), 0u);
}

GTEST_TEST(VertexMap, DenseFormOfARecordWithANonZeroDefault) {
    // Non-integral values with a default other than zero bytes are filled at construction.
    struct Pair {
        std::int32_t a;
        std::int32_t b;
    };
    VertexMap<Pair> map(1000, Pair{-1, 3});
    EXPECT_EQ(map.get(999).a, -1);
    map.set(10, Pair{4, 5});
    std::size_t stored = 0;
    map.forEach([&](VertexId v, const Pair& p) {
        ++stored;
        EXPECT_EQ(v, 10u);
        EXPECT_EQ(p.b, 5);
    });
    EXPECT_EQ(stored, 1u);
    map.clear();
    EXPECT_EQ(map.get(10).b, 3);
    EXPECT_EQ(map.bytes(), 1000 * sizeof(Pair));
}

GTEST_TEST(VertexMap, LargeDenseFormReadsTheDefaultAfterClear) {
    // 2^24 ids of 4 bytes: the array comes from fresh zero pages and clear() gives them back.
    VertexMap<std::int32_t> map(VertexMap<std::int32_t>::kDenseLimit, -5);
    ASSERT_TRUE(map.dense());
    EXPECT_EQ(map.get(12345678), -5);
    map.set(12345678, 0);
    map.set(0, 9);
    EXPECT_EQ(map.get(12345678), 0);
    map.clear();
    EXPECT_EQ(map.get(12345678), -5);
    EXPECT_EQ(map.get(0), -5);
}

GTEST_TEST(VertexMap, InPlaceGrowthAgreesWithAReferenceMapThroughWrappedClusters) {
    // Setup: HashGrowth::InPlace, filled one key at a time with updates mixed in; a third of the
    // keys hash to the very top of the table at every size up to 2^8 slots (their clusters wrap
    // round to slot 0, the case the in-place rehash must take out first), the rest anywhere.
    // Expect: after every set, storedCount, a get of the key just set, of an old key and of an
    // absent one agree with a reference map; forEach lists each key once; the table stays at most
    // 3/4 full; a copy and updateEach keep their own values.
    using Map = VertexMap<std::uint32_t, HashGrowth::InPlace>;
    Map map(std::uint64_t{1} << 50, 77);
    ASSERT_FALSE(map.dense());
    std::map<VertexId, std::uint32_t> ref;
    std::vector<VertexId> keys;
    std::mt19937_64 rng(5);
    const auto topHashed = [&rng] {  // v + 1 (the stored key) with the top 8 hash bits set
        for (;;) {
            const VertexId v = rng() >> 16;
            if (((v + 1) * 0x9E3779B97F4A7C15ULL) >> 56 == 0xFF) return v;
        }
    };
    for (std::uint32_t i = 0; i < 30000; ++i) {
        const bool update = !keys.empty() && rng() % 4 == 0;
        const VertexId v = update ? keys[rng() % keys.size()] : (i % 3 == 0 ? topHashed() : rng() >> 16);
        if (!ref.count(v)) keys.push_back(v);
        map.set(v, i);
        ref[v] = i;
        ASSERT_EQ(map.storedCount(), ref.size());
        ASSERT_EQ(map.get(v), i);
        const VertexId old = keys[rng() % keys.size()];
        ASSERT_EQ(map.get(old), ref[old]);
        ASSERT_EQ(map.get(v + (VertexId{1} << 51)), 77u);  // (ids below 2^48 were set)
        if (i < 300 || i % 2999 == 0) {
            std::map<VertexId, std::uint32_t> seen;
            map.forEach([&](VertexId w, std::uint32_t x) { ASSERT_TRUE(seen.emplace(w, x).second) << w; });
            ASSERT_EQ(seen, ref) << "after set " << i;
        }
        ASSERT_FALSE(map.growing());
    }
    for (const auto& [v, x] : ref) ASSERT_EQ(map.get(v), x);
    const std::size_t slot = 2 * sizeof(std::uint32_t) + sizeof(std::uint32_t);
    EXPECT_LE(map.bytes(), ref.size() * slot * 8 / 3);
    EXPECT_GE(map.bytes(), ref.size() * slot * 4 / 3);
    const Map copy = map;
    map.updateEach([](std::uint32_t& x) { x += 1; });
    for (const auto& [v, x] : ref) {
        ASSERT_EQ(map.get(v), x + 1);
        ASSERT_EQ(copy.get(v), x);
    }
    map.clear();
    EXPECT_EQ(map.storedCount(), 0u);
    EXPECT_EQ(map.get(keys.front()), 77u);
    map.set(keys.front(), 1);
    EXPECT_EQ(map.get(keys.front()), 1u);
}

GTEST_TEST(VertexMap, InPlaceSlotsOfATwelveByteValueTakeTwentyBytes) {
    // The key is stored in two 32-bit halves so a 4-byte-aligned value follows it unpadded.
    struct Three {
        std::uint32_t a, b, c;
    };
    VertexMap<Three, HashGrowth::InPlace> map(std::uint64_t{1} << 40, Three{1, 2, 3});
    map.set(9, Three{4, 5, 6});  // the first set: 16 slots
    EXPECT_EQ(map.bytes(), 16u * 20u);
    EXPECT_EQ(map.get(9).c, 6u);
    EXPECT_EQ(map.get(8).c, 3u);
}

TEST(GrowZeroedHugePageArray, KeepsTheOldBytesAndZeroesTheRest) {
    // Setup: arrays grown small to small, small to large (2 MiB and up: remapped from then on) and
    // large to larger, with a pattern written over every old byte's page.
    // Expect: the old bytes survive each growth, the new ones read zero, the array stays writable.
    std::size_t bytes = 1000;
    auto* a = static_cast<unsigned char*>(allocateZeroedHugePageArray(bytes));
    const auto pattern = [](std::size_t i) { return static_cast<unsigned char>(1 + i % 253); };
    for (std::size_t i = 0; i < bytes; ++i) a[i] = pattern(i);
    for (const std::size_t next : {std::size_t{70000}, std::size_t{3} << 20, std::size_t{5} << 20,
                                   (std::size_t{5} << 20) + 4096, std::size_t{13} << 20}) {
        a = static_cast<unsigned char*>(growZeroedHugePageArray(a, bytes, next));
        for (std::size_t i = 0; i < bytes; i += 511) ASSERT_EQ(a[i], pattern(i)) << bytes << " -> " << next;
        ASSERT_EQ(a[bytes - 1], pattern(bytes - 1));
        for (std::size_t i = bytes; i < next; i += 509) ASSERT_EQ(a[i], 0) << bytes << " -> " << next;
        ASSERT_EQ(a[next - 1], 0);
        for (std::size_t i = bytes; i < next; ++i) a[i] = pattern(i);
        bytes = next;
    }
    freeZeroedHugePageArray(a, bytes);
}

TEST(PrefaultPages, KeepsWhatAnArrayHoldsAndLeavesItWritable) {
    // Populating is a hint about timing only: written bytes stay, unwritten ones read zero, with
    // ranges that start and end inside a page, and ones too small to be populated.
    for (const std::size_t bytes : {std::size_t{100}, std::size_t{70000}, std::size_t{3} << 20}) {
        auto* a = static_cast<unsigned char*>(allocateZeroedHugePageArray(bytes));
        for (std::size_t i = 0; i < bytes / 2; i += 997) a[i] = static_cast<unsigned char>(1 + i % 251);
        prefaultPages(a + 13, bytes - 13);
        for (std::size_t i = 0; i < bytes; ++i) {
            const unsigned char expected = i < bytes / 2 && i % 997 == 0 ? static_cast<unsigned char>(1 + i % 251) : 0;
            ASSERT_EQ(a[i], expected) << bytes << " bytes, byte " << i;
        }
        a[bytes - 1] = 7;
        EXPECT_EQ(a[bytes - 1], 7);
        freeZeroedHugePageArray(a, bytes);
    }
}

TEST(ZeroedHugePageArray, ReadsZeroAgainAfterZeroingWhateverTheHugePageThreshold) {
    // hugeFrom below the array's size (VertexMap's filled tables): a mapping rounded up to 2 MiB,
    // zeroed by giving its pages back; above it: calloc and memset. Both read as zero when fresh
    // and after zero(), and keep what is written.
    const std::size_t bytes = std::size_t{100} << 10;
    for (const std::size_t hugeFrom : {std::size_t{64} << 10, kHugePageBytes}) {
        auto* a = static_cast<unsigned char*>(allocateZeroedHugePageArray(bytes, hugeFrom));
        for (std::size_t i = 0; i < bytes; i += 4093) ASSERT_EQ(a[i], 0) << hugeFrom;
        for (std::size_t i = 0; i < bytes; i += 4093) a[i] = 3;
        EXPECT_EQ(a[4093], 3);
        zeroHugePageArray(a, bytes, hugeFrom);
        for (std::size_t i = 0; i < bytes; ++i) ASSERT_EQ(a[i], 0) << hugeFrom << " byte " << i;
        freeZeroedHugePageArray(a, bytes, hugeFrom);
    }
}

TEST(VertexMap, DenseTableOnHugePagesKeepsValuesThroughCopyAndClear) {
    // 20,000 16-byte values (320 KiB, above kFilledHugeFrom) with a default that is not zero:
    // filled at construction, copied deeply, cleared back to the default.
    struct Value {
        std::int64_t a = -1;
        std::int64_t b = 7;
    };
    VertexMap<Value> map(20000, Value{});
    ASSERT_TRUE(map.dense());
    map.set(19999, Value{1, 2});
    VertexMap<Value> copy = map;
    map.clear();
    EXPECT_EQ(map.get(19999).a, -1);
    EXPECT_EQ(map.get(0).b, 7);
    EXPECT_EQ(copy.get(19999).b, 2);
    EXPECT_EQ(copy.get(12345).a, -1);
}

}  // namespace
}  // namespace sensorplan
