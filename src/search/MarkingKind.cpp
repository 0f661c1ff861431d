#include "sensorplan/search/MarkingKind.h"

namespace sensorplan {

const char* toString(MarkingKind kind) {
    switch (kind) {
        case MarkingKind::Scratch:
            return "scratch";
        case MarkingKind::Incremental:
            return "incremental";
        case MarkingKind::Focused:
            return "focused";
        case MarkingKind::Adaptive:
            return "adaptive";
    }
    return "?";
}

std::optional<MarkingKind> markingKindNamed(const std::string& name) {
    for (MarkingKind kind : kMarkingKinds)
        if (name == toString(kind)) return kind;
    return std::nullopt;
}

std::string markingKindNames() {
    std::string out;
    for (std::size_t i = 0; i < kMarkingKinds.size(); ++i) {
        if (i > 0) out += i + 1 == kMarkingKinds.size() ? " or " : ", ";
        out += toString(kMarkingKinds[i]);
    }
    return out;
}

Parsed<MarkingKind> parseMarkingKind(const std::string& name) {
    if (const auto kind = markingKindNamed(name)) return Parsed<MarkingKind>::read(*kind);
    return Parsed<MarkingKind>::refused("unknown marking '" + name + "' (expected " + markingKindNames() + ")");
}

}  // namespace sensorplan
