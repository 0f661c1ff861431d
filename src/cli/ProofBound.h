#pragma once
/// @file --prove-unreachable of `cover` and `grid`'s cover-* algorithms: how far a coverage run goes
/// to prove the cells it has not cleaned unreachable (SearchOptions::provingBudget).
#include <cstdint>
#include <optional>
#include <string>

#include "sensorplan/core/Parsed.h"

namespace sensorplan::cli {

/// The option's help, one paragraph shared by `cover` and `grid`.
extern const char* const kProveUnreachableHelp;

/// "all" (the default: the complete algorithm, nothing given up) is nothing; "none" is 0; "N" is a
/// decimal 0..1e12 (0 is none); the reason for anything else (optionValue makes it the InputError).
Parsed<std::optional<std::uint64_t>> parseProveUnreachable(const std::string& text);

/// "all", or the bound's decimal ("0" for none), as the JSON's prove_unreachable reports it.
std::string proveUnreachableText(const std::optional<std::uint64_t>& bound);

}  // namespace sensorplan::cli
