// MixedRadixIds (division by multiplication) against plain 64-bit division, on random radices
// (1 up to 4096, and single digits up to 2^31) and ids up to the product's bound.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "sensorplan/graph/MixedRadixIds.h"

namespace sensorplan {
namespace {

TEST(MixedRadixIds, DigitsAndDistanceMatchPlainDivision) {
    std::mt19937_64 rng(11);
    for (int round = 0; round < 400; ++round) {
        std::vector<std::uint32_t> radices;
        std::vector<bool> wraps;
        long double product = 1;
        const int digits = 1 + static_cast<int>(rng() % 12);
        for (int j = 0; j < digits; ++j) {
            // small radices mostly, now and then one up to 2^31 (a single large digit)
            std::uint32_t r = rng() % 8 == 0 ? 1 + static_cast<std::uint32_t>(rng() % (1u << 31))
                                             : 1 + static_cast<std::uint32_t>(rng() % 4096);
            if (product * r >= 0x1p62L) break;
            product *= r;
            radices.push_back(r);
            wraps.push_back(rng() % 2 == 0);
        }
        if (radices.empty()) continue;
        const MixedRadixIds ids(radices, wraps);
        const auto bound = static_cast<std::uint64_t>(product);
        std::vector<std::uint32_t> t(radices.size());
        for (int k = 0; k < 200; ++k) {
            // ids near the top of the range as well as anywhere in it
            const std::uint64_t a =
                k % 4 == 0 ? bound - 1 - rng() % std::min<std::uint64_t>(bound, 1000) : rng() % bound;
            const std::uint64_t b = rng() % bound;
            std::uint64_t ra = a, rb = b, expected = 0;
            ids.decode(b, t.data());
            for (std::size_t j = 0; j < radices.size(); ++j) {
                const std::uint64_t x = ra % radices[j], y = rb % radices[j];
                ra /= radices[j];
                rb /= radices[j];
                ASSERT_EQ(ids.digit(a, j), x) << "id " << a << " digit " << j;
                ASSERT_EQ(t[j], y) << "id " << b << " digit " << j;
                std::uint64_t diff = x > y ? x - y : y - x;
                if (wraps[j]) diff = std::min<std::uint64_t>(diff, radices[j] - diff);
                expected += diff;
            }
            ASSERT_EQ(ids.distance(a, t.data()), expected);
            ASSERT_EQ(ids.distance(a, b), expected);
        }
    }
}

TEST(MixedRadixIds, RefusesBadRadices) {
    EXPECT_THROW(MixedRadixIds({3, 0}, {}), std::invalid_argument);
    EXPECT_THROW(MixedRadixIds({3, 4}, {true}), std::invalid_argument);
    EXPECT_THROW(MixedRadixIds({1u << 31, 1u << 31, 4}, {}), std::invalid_argument);
}

TEST(MixedRadixIds, PacksDigitsIntoOneWordWhenTheyFit) {
    std::mt19937_64 rng(23);
    int packed = 0;
    for (int round = 0; round < 300; ++round) {
        std::vector<std::uint32_t> radices;
        long double product = 1;
        unsigned bits = 0;
        const int digits = 1 + static_cast<int>(rng() % 14);
        for (int j = 0; j < digits; ++j) {
            const std::uint32_t r = 1 + static_cast<std::uint32_t>(rng() % (rng() % 4 == 0 ? 70000 : 40));
            if (product * r >= 0x1p62L) break;
            product *= r;
            radices.push_back(r);
            unsigned b = 0;
            while ((std::uint64_t{r - 1} >> b) != 0) ++b;
            bits += b;
        }
        if (radices.empty()) continue;
        const MixedRadixIds ids(radices, {});
        ASSERT_EQ(ids.packable(), bits <= 64) << bits << " bits";
        if (!ids.packable()) continue;
        ++packed;
        const auto bound = static_cast<std::uint64_t>(product);
        for (int k = 0; k < 100; ++k) {
            const std::uint64_t v = k == 0 ? bound - 1 : rng() % bound;
            const std::uint64_t p = ids.pack(v);
            for (std::size_t j = 0; j < radices.size(); ++j) {
                ASSERT_EQ(ids.packedDigit(p, j), ids.digit(v, j)) << "id " << v << " digit " << j;
                ASSERT_EQ((p >> ids.packedShift(j)) & ids.packedMask(j), ids.digit(v, j));
                ASSERT_EQ(ids.radix(j), radices[j]);
            }
            ASSERT_EQ(ids.unpack(p), v);
        }
    }
    EXPECT_GT(packed, 100);
    EXPECT_TRUE(MixedRadixIds(std::vector<std::uint32_t>(10, 31), {}).packable());   // 10 x 5 bits
    EXPECT_FALSE(MixedRadixIds(std::vector<std::uint32_t>(15, 17), {}).packable());  // 15 x 5 bits
}

}  // namespace
}  // namespace sensorplan
