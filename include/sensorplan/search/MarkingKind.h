#pragma once
/// @file How an agent keeps its marks: from scratch, incrementally (ch. 6), focused on the agent, or
/// focused until that stops paying. Nothing else, so that SearchOptions (and every planner header)
/// can name it without pulling in the markers.
#include <array>
#include <optional>
#include <string>

#include "sensorplan/core/Parsed.h"

namespace sensorplan {

/// How marks are kept. Every kind gives the same answers read for read (exact marks), so the
/// agents make the same moves with each; they differ in marks made and time.
enum class MarkingKind {
    Scratch,      ///< full breadth-first marking, redone whenever knowledge changed
    Incremental,  ///< ch. 6: repair only invalid subgraphs, only as far as the next move needs
    Focused,      ///< LPA* / D* Lite: marks only toward the agent (heuristic), repaired incrementally
    Adaptive,     ///< focused until a query shows its heuristic no longer prunes, then incremental
};

/// The one marking default of the library: what SearchOptions starts with, and what the front
/// ends (CLI, OMPL planner) should start with. Never much worse than the better of focused and
/// incremental (docs/PERFORMANCE.md, "One marking default").
constexpr MarkingKind kDefaultMarking = MarkingKind::Adaptive;

/// Every kind, in the order of the name table (toString, parseMarkingKind, the error messages).
constexpr std::array<MarkingKind, 4> kMarkingKinds = {MarkingKind::Incremental, MarkingKind::Scratch,
                                                      MarkingKind::Focused, MarkingKind::Adaptive};

/// The kind named @p name ("incremental", "scratch", "focused", "adaptive"), or nothing.
std::optional<MarkingKind> markingKindNamed(const std::string& name);
/// The accepted names as a phrase for messages: "incremental, scratch, focused or adaptive".
std::string markingKindNames();
/// Reads a marking name: the kind, or the reason "unknown marking 'NAME' (expected incremental,
/// scratch, focused or adaptive)". Never throws.
Parsed<MarkingKind> parseMarkingKind(const std::string& name);
const char* toString(MarkingKind kind);

}  // namespace sensorplan
