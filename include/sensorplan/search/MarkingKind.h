#pragma once
/// @file How an agent keeps its marks: from scratch or incrementally (ch. 6). Nothing else, so that
/// SearchOptions (and every planner header) can name it without pulling in the markers.
#include <string>

namespace sensorplan {

/// How marks are kept.
enum class MarkingKind {
    Scratch,      ///< full breadth-first marking, redone whenever knowledge changed
    Incremental,  ///< ch. 6: repair only invalid subgraphs, only as far as the next move needs
};

/// Parses "incremental" / "scratch". @throws std::invalid_argument naming the value.
MarkingKind parseMarkingKind(const std::string& name);
const char* toString(MarkingKind kind);

}  // namespace sensorplan
