// The value-or-reason shape of the parsers of user strings, and the one decimal reader they share.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "sensorplan/core/Parsed.h"

namespace sensorplan {
namespace {

// Setup: a value read, and a text refused. Expect the value and no reason; no value and the reason.
GTEST_TEST(Parsed, HoldsAValueOrAReason) {
    const Parsed<int> read = Parsed<int>::read(7);
    EXPECT_TRUE(static_cast<bool>(read));
    EXPECT_EQ(read.value, 7);
    EXPECT_TRUE(read.reason.empty());
    const Parsed<int> refused = Parsed<int>::refused("expected a number");
    EXPECT_FALSE(static_cast<bool>(refused));
    EXPECT_FALSE(refused.value.has_value());
    EXPECT_EQ(refused.reason, "expected a number");
}

// Setup: whole decimal numbers from 0 to 2^64 - 1, leading zeros included. Expect each read as it is.
GTEST_TEST(DecimalUnsigned, ReadsWholeDecimalNumbers) {
    EXPECT_EQ(decimalUnsigned("0"), 0u);
    EXPECT_EQ(decimalUnsigned("7"), 7u);
    EXPECT_EQ(decimalUnsigned("007"), 7u);
    EXPECT_EQ(decimalUnsigned("4294967296"), 4294967296u);
    EXPECT_EQ(decimalUnsigned("18446744073709551615"), UINT64_MAX);
}

// Setup: every other shape (empty, signs, blanks, a fraction or exponent, hex, trailing text, a
// non-ASCII digit). Expect nothing, and no throw.
GTEST_TEST(DecimalUnsigned, RefusesEveryOtherShape) {
    for (const std::string& bad :
         std::initializer_list<std::string>{"", "-1", "+1", " 1", "1 ", "1.0", "1e3", "0x10", "12abc", "abc", "1,000",
                                            "\xd9\xa3" /* ARABIC-INDIC DIGIT THREE */, std::string("1\0", 2)})
        EXPECT_FALSE(decimalUnsigned(bad).has_value()) << "'" << bad << "'";
}

// Setup: one past 2^64 - 1, far past it, and 21 digits. Expect nothing: overflow is refused, not wrapped.
GTEST_TEST(DecimalUnsigned, RefusesOverflow) {
    EXPECT_FALSE(decimalUnsigned("18446744073709551616").has_value());
    EXPECT_FALSE(decimalUnsigned("99999999999999999999").has_value());
    EXPECT_FALSE(decimalUnsigned("100000000000000000000").has_value());
    EXPECT_FALSE(decimalUnsigned(std::string(100000, '9')).has_value());
}

// Setup: a bound below 2^64 - 1. Expect the bound itself read, one past it refused.
GTEST_TEST(DecimalUnsigned, KeepsToItsBound) {
    EXPECT_EQ(decimalUnsigned("256", 256), 256u);
    EXPECT_FALSE(decimalUnsigned("257", 256).has_value());
    EXPECT_EQ(decimalUnsigned("0", 0), 0u);
    EXPECT_FALSE(decimalUnsigned("1", 0).has_value());
}

}  // namespace
}  // namespace sensorplan
