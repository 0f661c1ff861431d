#pragma once
/// @file Text helpers for messages and names: the one number formatter and the one case fold.
#include <string>

namespace sensorplan {

/// A number as a user would write it, for messages: the shortest form with at most
/// @p significantDigits significant digits ("-2", "nan", "0.35", "1e+07"), as std::ostream prints it.
std::string formatNumber(double value, int significantDigits = 10);

/// @p text with ASCII letters in lower case (names compared case-insensitively: options, file
/// extensions, planner names). Other bytes are kept.
std::string toLower(std::string text);

}  // namespace sensorplan
