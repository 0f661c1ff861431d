#pragma once
/// @file Find-goal and cover-goal problems (thesis ch. 4.5, 7.4.5).
#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/GoalSet.h"

namespace sensorplan {

enum class ProblemKind { FindGoal, CoverGoal };

/// The one name table of problem kinds: "find-goal", "cover-goal" (the JSON's "problem" fields, the
/// summaries, the viewer's titles).
const char* toString(ProblemKind kind);

/// A sensor-based search problem: where the robot starts and which vertices it wants.
/// Find-goal ends at the first goal reached; cover-goal goes on until no goal can be reached.
struct Problem {
    ProblemKind kind = ProblemKind::FindGoal;
    VertexId start = kNoVertex;
    GoalSet goals;

    static Problem findGoal(VertexId start, GoalSet goals);
    /// Every vertex of a finite graph but the start is a goal of its own (ch. 7.4.5).
    /// @throws std::invalid_argument when the graph has no vertexCount().
    static Problem coverGoal(const Graph& graph, VertexId start);
    /// Cover-goal with given groups (e.g. all joint-space vertices of a task cell); the group
    /// holding the start is dropped, as the start's task cell is covered from the outset.
    static Problem coverGoal(VertexId start, GoalSet groups);
};

}  // namespace sensorplan
