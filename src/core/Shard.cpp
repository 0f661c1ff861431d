#include "sensorplan/core/Shard.h"

namespace sensorplan {

Parsed<Shard> shardNamed(const std::string& text) {
    const std::size_t slash = text.find('/');
    if (slash != std::string::npos) {
        const auto index = decimalUnsigned(text.substr(0, slash), kMaxShards);
        const auto count = decimalUnsigned(text.substr(slash + 1), kMaxShards);
        if (index && count && *index < *count) return Parsed<Shard>::read({*index, *count});
    }
    return Parsed<Shard>::refused("expected K/N, shard K of N with 0 <= K < N <= " + std::to_string(kMaxShards) +
                                  " (e.g. 0/4)");
}

}  // namespace sensorplan
