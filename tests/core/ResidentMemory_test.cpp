// What the memory_budget and --memory read: the resident set, and the limit on its growth.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>

#include <unistd.h>

#include "sensorplan/core/ResidentMemory.h"

namespace sensorplan {
namespace {

// Setup: the resident set read, 16 MiB written, read again. Expect whole pages, and growth of at
// least half the block (the rest may have been resident before or be counted late).
GTEST_TEST(ResidentBytes, IsWholePagesAndGrowsWithWrittenMemory) {
    const std::optional<std::uint64_t> before = residentBytes();
    ASSERT_TRUE(before.has_value());  // Linux: /proc/self/statm is there
    const auto page = static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
    EXPECT_GT(*before, 0u);
    EXPECT_EQ(*before % page, 0u);
    // 16 MiB written (a fresh mapping: malloc of this size maps it) are resident afterwards.
    const std::size_t bytes = std::size_t{16} << 20;
    std::unique_ptr<char[]> block(new char[bytes]);
    std::memset(block.get(), 1, bytes);
    const std::optional<std::uint64_t> after = residentBytes();
    ASSERT_TRUE(after.has_value());
    EXPECT_GE(*after, *before + bytes / 2) << "before " << *before << ", after " << *after;
    EXPECT_EQ(block[bytes - 1], 1);
}

// Setup: a 1 MiB limit, then 8 MiB written. Expect the limit exceeded within the next 64 polls
// (it reads the resident set at every 64th), and the growth it measured past the limit.
GTEST_TEST(ResidentGrowthLimit, SaysExceededOnceTheProcessGrewPastIt) {
    ResidentGrowthLimit limit(std::uint64_t{1} << 20);
    EXPECT_FALSE(limit.poll());
    const std::size_t bytes = std::size_t{8} << 20;
    std::unique_ptr<char[]> block(new char[bytes]);
    std::memset(block.get(), 1, bytes);
    bool exceeded = false;
    for (int i = 0; i < 64 && !exceeded; ++i) exceeded = limit.poll();  // read every 64th poll
    EXPECT_TRUE(exceeded);
    EXPECT_TRUE(limit.exceeded());
    EXPECT_GT(limit.grownBytes(), limit.limitBytes());
    EXPECT_EQ(block[0], 1);
}

}  // namespace
}  // namespace sensorplan
