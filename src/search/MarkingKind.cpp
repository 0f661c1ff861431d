#include "sensorplan/search/MarkingKind.h"

#include <stdexcept>

namespace sensorplan {

MarkingKind parseMarkingKind(const std::string& name) {
    if (name == "incremental") return MarkingKind::Incremental;
    if (name == "scratch") return MarkingKind::Scratch;
    throw std::invalid_argument("unknown marking '" + name + "' (expected incremental or scratch)");
}

const char* toString(MarkingKind kind) {
    return kind == MarkingKind::Scratch ? "scratch" : "incremental";
}

}  // namespace sensorplan
