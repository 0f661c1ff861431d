#pragma once
/// @file What every parser of a user's string returns: the value read, or why there is none.
/// Parsers never throw. The boundary that knows where the string came from translates a reason,
/// once: the CLI into InputError naming the option and the value (exit 2), the OMPL planner into
/// ompl::Exception naming the planner (its setters) and a false setParam().
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace sensorplan {

/// A value of type T read from text, or the reason it could not be read.
template <class T>
struct Parsed {
    std::optional<T> value;  ///< the value read; empty when the text was refused
    /// Why the text was refused, worded to follow `OPTION "TEXT": ` (e.g. "expected an integer from
    /// 0 to 256"); empty when there is a value.
    std::string reason;

    static Parsed read(T v) { return Parsed{std::move(v), {}}; }
    static Parsed refused(std::string why) { return Parsed{std::nullopt, std::move(why)}; }
    explicit operator bool() const { return value.has_value(); }
};

/// @p text read as a decimal integer in [0, @p max]: digits only (no sign, blank or base prefix),
/// at most 20 of them, no overflow. Nothing for anything else.
std::optional<std::uint64_t> decimalUnsigned(const std::string& text, std::uint64_t max = UINT64_MAX);

}  // namespace sensorplan
