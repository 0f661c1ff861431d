#include "sensorplan/search/Problem.h"

#include <stdexcept>
#include <vector>

namespace sensorplan {

const char* toString(ProblemKind kind) {
    switch (kind) {
        case ProblemKind::FindGoal:
            return "find-goal";
        case ProblemKind::CoverGoal:
            return "cover-goal";
    }
    return "?";
}

Problem Problem::findGoal(VertexId start, GoalSet goals) {
    Problem p;
    p.kind = ProblemKind::FindGoal;
    p.start = start;
    p.goals = std::move(goals);
    return p;
}

Problem Problem::coverGoal(const Graph& graph, VertexId start) {
    if (!graph.vertexCount()) throw std::invalid_argument("Problem::coverGoal: the graph cannot be enumerated");
    GoalSet goals;
    if (graph.gridGeometry() != nullptr) {
        // A grid's vertices are its ids from 0 up (GridGraph::vertices()): counted here, not listed
        // (the list cost 8 bytes per cell at the start of a coverage run, 512 MiB at 2^26 cells).
        goals.reserveGoals(static_cast<std::size_t>(graph.idBound()));
        for (VertexId v = 0; v < graph.idBound(); ++v)
            if (v != start) goals.addGoal(v);
        return coverGoal(start, std::move(goals));
    }
    std::vector<VertexId> all;
    graph.vertices(all);
    goals.reserveGoals(all.size());
    for (VertexId v : all)
        if (v != start) goals.addGoal(v);
    return coverGoal(start, std::move(goals));
}

Problem Problem::coverGoal(VertexId start, GoalSet groups) {
    Problem p;
    p.kind = ProblemKind::CoverGoal;
    p.start = start;
    p.goals = std::move(groups);
    p.goals.retire(start);
    return p;
}

}  // namespace sensorplan
