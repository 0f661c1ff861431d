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
    std::vector<VertexId> all;
    graph.vertices(all);
    GoalSet goals;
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
