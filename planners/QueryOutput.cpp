#include "QueryOutput.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <set>
#include <unordered_map>

#include <ompl/util/Console.h>

#include "sensorplan/planners/Goals.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/SearchResult.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

og::PathGeometricPtr statePath(const ob::SpaceInformationPtr& si, const ob::State* start,
                               const std::vector<VertexId>& vertices, VertexStates& states, const ob::State* goal) {
    auto path = std::make_shared<og::PathGeometric>(si);
    auto append = [&](const ob::State* s) {
        if (path->getStateCount() == 0 || !si->equalStates(path->getStates().back(), s)) path->append(s);
    };
    path->append(start);
    for (VertexId v : vertices) append(states(v));
    if (goal) append(goal);
    return path;
}

std::vector<VertexId> verifiedShortestPath(Knowledge& knowledge, Sensor& sensor, VertexId from, VertexId to,
                                           const std::function<double(VertexId, VertexId)>& length,
                                           const std::function<bool()>& stop) {
    using Entry = std::pair<double, VertexId>;
    std::vector<VertexId> nbrs;
    for (;;) {  // each round either returns or closes an edge
        if (stop()) return knowledge.shortestOpenPath(from, to);
        std::unordered_map<VertexId, std::pair<double, VertexId>> best{{from, {0.0, from}}};  // distance, parent
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        open.push({0.0, from});
        while (!open.empty()) {
            const auto [d, v] = open.top();
            open.pop();
            if (v == to) break;
            if (d > best.at(v).first) continue;
            knowledge.graph().neighbors(v, nbrs);
            for (VertexId w : nbrs) {
                if (!knowledge.visited(w) || knowledge.edge(v, w) == EdgeStatus::Closed) continue;
                const double dw = d + length(v, w);
                const auto it = best.find(w);
                if (it != best.end() && it->second.first <= dw) continue;
                best[w] = {dw, v};
                open.push({dw, w});
            }
        }
        if (!best.count(to)) return {};
        std::vector<VertexId> path{to};
        while (path.back() != from) path.push_back(best.at(path.back()).second);
        std::reverse(path.begin(), path.end());
        bool verified = true;
        for (std::size_t i = 0; verified && i + 1 < path.size(); ++i)
            if (knowledge.edge(path[i], path[i + 1]) != EdgeStatus::Open) {
                verified = sensor.tryMove(path[i], path[i + 1]);
                knowledge.setEdge(path[i], path[i + 1], verified ? EdgeStatus::Open : EdgeStatus::Closed);
            }
        if (verified) return path;
    }
}

void addKnownGraph(ob::PlannerData& data, const Knowledge& knowledge, const VertexStates& states,
                   const std::unordered_map<VertexId, std::uint64_t>& failedFrom, QueryEnd start, QueryEnd goal,
                   bool symmetric) {
    std::unordered_map<VertexId, unsigned> index;
    auto vertex = [&](VertexId v) {
        auto it = index.find(v);
        if (it != index.end()) return it->second;
        auto f = failedFrom.find(v);
        const int tag = 1 + static_cast<int>(f == failedFrom.end() ? 0 : f->second);
        const unsigned i = data.addVertex(ob::PlannerDataVertex(states.at(v), tag));
        index.emplace(v, i);
        return i;
    };
    const ob::PlannerDataEdge edge;
    const ob::Cost one(1.0);
    knowledge.forEachKnownEdge([&](VertexId u, VertexId v, EdgeStatus status) {
        if (status != EdgeStatus::Open) return;
        const unsigned i = vertex(u), j = vertex(v);
        data.addEdge(i, j, edge, one);
        if (!knowledge.directed()) data.addEdge(j, i, edge, one);  // directed: each direction on its own
    });
    // The connections to the exact start and goal states were checked in the direction travelled.
    if (start.state && start.vertex != kNoVertex) {
        const unsigned s = data.addStartVertex(ob::PlannerDataVertex(start.state, 0));
        const unsigned v = vertex(start.vertex);
        data.addEdge(s, v, edge, one);
        if (symmetric) data.addEdge(v, s, edge, one);
    }
    if (goal.state && goal.vertex != kNoVertex) {
        const unsigned g = data.addGoalVertex(ob::PlannerDataVertex(goal.state, 0));
        const unsigned v = vertex(goal.vertex);
        data.addEdge(v, g, edge, one);
        if (symmetric) data.addEdge(g, v, edge, one);
    }
}

std::uint64_t coveredCells(const CoverageGoal& goal, const std::vector<VertexId>& trajectory, VertexStates& states) {
    std::set<std::size_t> cells;
    for (VertexId v : trajectory)
        if (auto c = goal.taskMap()(states.configuration(v))) cells.insert(*c);
    return cells.size();
}

StopReason stopReasonOf(const ob::PlannerStatus& status, bool overBudget, bool unreachable) {
    switch (static_cast<ob::PlannerStatus::StatusType>(status)) {
        case ob::PlannerStatus::EXACT_SOLUTION:
            return StopReason::Solved;
        case ob::PlannerStatus::TIMEOUT:
            return StopReason::Timeout;
        case ob::PlannerStatus::INVALID_START:
            return StopReason::InvalidStart;
        case ob::PlannerStatus::INVALID_GOAL:
        case ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE:
            return StopReason::InvalidGoal;
        default:
            break;
    }
    if (overBudget) return StopReason::MemoryBudget;
    if (unreachable) return StopReason::ProvedUnreachable;
    return StopReason::LatticeTooLarge;
}

void addQueryProperties(ob::PlannerData& data, const SearchResult& result, bool unreachable, StopReason reason,
                        QueryChecks checks, const og::PathGeometric* executed,
                        const std::unordered_map<VertexId, std::uint64_t>& failedFrom, std::uint64_t knownEdges,
                        std::optional<std::uint64_t> cells) {
    auto& p = data.properties;
    p["moves INTEGER"] = std::to_string(result.moves);
    p["failed_moves INTEGER"] = std::to_string(result.failedMoves);
    p["marks INTEGER"] = std::to_string(result.marks);
    p["motion_checks INTEGER"] = std::to_string(checks.edges);
    p["merge_checks INTEGER"] = std::to_string(checks.merged);
    p["goal_unreachable BOOLEAN"] = unreachable ? "1" : "0";
    p["stop_reason ENUM"] = std::to_string(static_cast<int>(reason));
    p["covered_vertices INTEGER"] = std::to_string(result.covered);
    p["executed_length REAL"] = std::to_string(executed ? executed->length() : 0.0);
    p["executed_states INTEGER"] = std::to_string(executed ? executed->getStateCount() : 0);
    std::uint64_t failed = 0;
    for (const auto& kv : failedFrom) failed += kv.second;
    p["failed_attempts INTEGER"] = std::to_string(failed);
    p["known_edges INTEGER"] = std::to_string(knownEdges);
    if (cells) p["covered_cells INTEGER"] = std::to_string(*cells);
}

void informUnreachable(const std::string& name, bool userGraph, bool oneWay) {
    constexpr const char* kFormat =
        "%s: no path on this graph: every path to the goal through its %s is blocked (proved by the search; "
        "a finer lattice or a sampling planner may still find one in the continuous space)%s";
    const char* on = userGraph ? "vertices" : "lattice";
    if (!oneWay) {
        OMPL_INFORM(kFormat, name.c_str(), on, "");
        return;
    }
    // An agent that steps back along its tree (DFS, D* Lite) keeps the undirected rule on a
    // one-way space: its proof is not one about the directed lattice OSP searches (on a Dubins car
    // it is the usual end, the car's reverse motions being loops), so it is a warning, which a
    // user at OMPL's LOG_WARN sees beside the ABORT and goal_unreachable = 1.
    OMPL_WARN(kFormat, name.c_str(), on,
              "; the space's motions are one-way and this planner steps back along its tree, so an edge "
              "counted only where its motion is valid both ways (OSP and PDFS keep the directions apart)");
}

}  // namespace sensorplan
