#include "ProofBound.h"

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::cli {

const char* const kProveUnreachableHelp =
    "all (default), none or N moves: how far the run goes to prove the cells it has not cleaned "
    "unreachable. all: the complete algorithm (it ends only when every cell left is proved unreachable). "
    "N: once the run has made more than N moves since it last covered a new cell, it gives up every cell "
    "left (unproved_cells, never counted as unreachable) and ends: the complete run cut short. none: N = 0";

std::optional<std::uint64_t> parseProveUnreachable(const std::string& text) {
    if (text == "all") return std::nullopt;
    if (text == "none") return 0;
    constexpr std::uint64_t kMax = 1000000000000ull;
    std::uint64_t value = 0;
    bool ok = !text.empty() && text.size() <= 13;
    for (const char c : text) {
        if (!ok) break;
        ok = c >= '0' && c <= '9';
        value = value * 10 + static_cast<std::uint64_t>(c - '0');
    }
    if (!ok || value > kMax)
        throw InputError("--prove-unreachable \"" + quotedPrefix(text, 40) +
                         "\": expected all, none or a number of moves from 0 (none) to 1000000000000");
    return value;
}

std::string proveUnreachableText(const std::optional<std::uint64_t>& bound) {
    return bound ? std::to_string(*bound) : std::string("all");
}

}  // namespace sensorplan::cli
