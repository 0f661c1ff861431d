#include "sensorplan/search/MarkingKind.h"

#include <stdexcept>

namespace sensorplan {

MarkingKind parseMarkingKind(const std::string& name) {
    if (name == "incremental") return MarkingKind::Incremental;
    if (name == "scratch") return MarkingKind::Scratch;
    if (name == "focused") return MarkingKind::Focused;
    throw std::invalid_argument("unknown marking '" + name + "' (expected incremental, scratch or focused)");
}

const char* toString(MarkingKind kind) {
    switch (kind) {
        case MarkingKind::Scratch:
            return "scratch";
        case MarkingKind::Incremental:
            return "incremental";
        case MarkingKind::Focused:
            return "focused";
    }
    return "?";
}

}  // namespace sensorplan
