#pragma once
/// @file Where the CLI translates a parser's reason (sensorplan/core/Parsed.h) into the user's error:
/// the one place an option's value becomes an InputError.
#include <string>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Parsed.h"

namespace sensorplan::cli {

/// The value @p parsed read from option @p option's text @p text.
/// @throws InputError "OPTION \"TEXT\": REASON" (exit 2) when the parser refused the text.
template <class T>
T optionValue(const std::string& option, const std::string& text, const Parsed<T>& parsed) {
    if (!parsed.value) throw InputError(option + " \"" + text + "\": " + parsed.reason);
    return *parsed.value;
}

}  // namespace sensorplan::cli
