#include "ProofBound.h"

namespace sensorplan::cli {

const char* const kProveUnreachableHelp =
    "all (default), none or N moves: how far the run goes to prove the cells it has not cleaned "
    "unreachable. all: the complete algorithm (it ends only when every cell left is proved unreachable). "
    "N: once the run has made more than N moves since it last covered a new cell, it gives up every cell "
    "left (unproved_cells, never counted as unreachable) and ends: the complete run cut short. none: N = 0";

Parsed<std::optional<std::uint64_t>> parseProveUnreachable(const std::string& text) {
    using Bound = std::optional<std::uint64_t>;
    if (text == "all") return Parsed<Bound>::read(std::nullopt);
    if (text == "none") return Parsed<Bound>::read(0);
    if (const auto moves = decimalUnsigned(text, 1000000000000ull)) return Parsed<Bound>::read(*moves);
    return Parsed<Bound>::refused("expected all, none or a number of moves from 0 (none) to 1000000000000");
}

std::string proveUnreachableText(const std::optional<std::uint64_t>& bound) {
    return bound ? std::to_string(*bound) : std::string("all");
}

}  // namespace sensorplan::cli
