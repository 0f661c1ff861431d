#pragma once
/// @file Text helpers for messages and names: the number formatters and the one case fold.
#include <cstddef>
#include <string>

namespace sensorplan {

/// A number as a user would write it, for messages: the shortest form with at most
/// @p significantDigits significant digits ("-2", "nan", "0.35", "1e+07"), as std::ostream prints it.
std::string formatNumber(double value, int significantDigits = 10);

/// A number with exactly @p decimals digits after the point ("0.35", "12.0"), for tables and
/// reports where columns must line up; non-finite values as "nan", "inf", "-inf".
std::string formatFixed(double value, int decimals);

/// @p text with ASCII letters in lower case (names compared case-insensitively: options, file
/// extensions, planner names). Other bytes are kept.
std::string toLower(std::string text);

/// A user's value as an error message quotes it: whole up to @p most characters, else its first
/// ones and "... (N characters)" (a 100 kB option value is not echoed whole).
std::string quotedPrefix(const std::string& value, std::size_t most = 120);

}  // namespace sensorplan
