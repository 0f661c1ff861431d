#pragma once
/// @file How an agent keeps its marks: from scratch, incrementally (ch. 6) or focused on the agent.
/// Nothing else, so that SearchOptions (and every planner header) can name it without pulling in
/// the markers.
#include <string>

namespace sensorplan {

/// How marks are kept.
enum class MarkingKind {
    Scratch,      ///< full breadth-first marking, redone whenever knowledge changed
    Incremental,  ///< ch. 6: repair only invalid subgraphs, only as far as the next move needs
    Focused,      ///< LPA* / D* Lite: marks only toward the agent (heuristic), repaired incrementally
};

/// Parses "incremental" / "scratch" / "focused". @throws std::invalid_argument naming the value.
MarkingKind parseMarkingKind(const std::string& name);
const char* toString(MarkingKind kind);

}  // namespace sensorplan
