#include "sensorplan/core/Shard.h"

namespace sensorplan {

namespace {

bool decimal(const std::string& text, std::size_t& value) {
    if (text.empty() || text.size() > 9) return false;
    value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return false;
        value = value * 10 + static_cast<std::size_t>(c - '0');
    }
    return true;
}

}  // namespace

std::optional<Shard> shardNamed(const std::string& text, std::string& reason) {
    const std::size_t slash = text.find('/');
    Shard s;
    if (slash != std::string::npos && decimal(text.substr(0, slash), s.index) &&
        decimal(text.substr(slash + 1), s.count) && s.count >= 1 && s.count <= kMaxShards && s.index < s.count)
        return s;
    reason = "expected K/N, shard K of N with 0 <= K < N <= " + std::to_string(kMaxShards) + " (e.g. 0/4)";
    return std::nullopt;
}

}  // namespace sensorplan
