// The sensor-based planners' stop condition, asked at most once per interval (sensorplan/planners/ThrottledStop.h).
#include <gtest/gtest.h>

#include <chrono>

#include "sensorplan/planners/ThrottledStop.h"

namespace sensorplan {
namespace {

// Setup: a condition that counts the times it is asked, behind an interval of an hour. Expect it
// asked on the first call only; the calls in between answer false.
GTEST_TEST(ThrottledStop, AsksOnTheFirstCallThenOncePerInterval) {
    int asked = 0;
    ThrottledStop stop([&] { return ++asked > 100; }, std::chrono::hours(1));
    EXPECT_FALSE(stop());
    for (int i = 0; i < 1000; ++i) EXPECT_FALSE(stop());
    EXPECT_EQ(asked, 1);
}

// Setup: an interval of zero, a condition true from its third asking on. Expect it asked at every
// call until then, and never again once it said true.
GTEST_TEST(ThrottledStop, StaysTrueWithoutAskingAgain) {
    int asked = 0;
    ThrottledStop stop([&] { return ++asked >= 3; }, std::chrono::nanoseconds(0));
    EXPECT_FALSE(stop());
    EXPECT_FALSE(stop());
    EXPECT_TRUE(stop());
    EXPECT_TRUE(stop());
    EXPECT_TRUE(stop());
    EXPECT_EQ(asked, 3);
}

// Setup: a condition true at once. Expect the first call to say so (a planner handed an expired
// condition makes no move).
GTEST_TEST(ThrottledStop, SeesAConditionTrueFromTheStart) {
    ThrottledStop stop([] { return true; });
    EXPECT_TRUE(stop());
}

}  // namespace
}  // namespace sensorplan
