#pragma once
/// @file What a sensor-based query hands back to OMPL: its paths and its PlannerData.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/geometric/PathGeometric.h>

#include "VertexStates.h"
#include "sensorplan/core/Types.h"
#include "sensorplan/planners/StopReason.h"

namespace sensorplan {

class CoverageGoal;
class Knowledge;
class Sensor;
struct SearchResult;

/// @p start, the states of @p vertices, then @p goal (if any), each appended only when it differs
/// from the last one.
ompl::geometric::PathGeometricPtr statePath(const ompl::base::SpaceInformationPtr& si, const ompl::base::State* start,
                                            const std::vector<VertexId>& vertices, VertexStates& states,
                                            const ompl::base::State* goal);

/// On a car's lattice, the `known_shortest` solution: the shortest path from @p from to @p to
/// through the vertices @p knowledge has visited, by the space's length of each motion (@p length),
/// every edge on it verified in the direction travelled. A lazy search: the edges it does not know
/// on its best route are checked with @p sensor (motion checks, no moves; a failure closes that
/// edge and it searches again) until a route of open edges is left. Why: P-DFS's open edges are its
/// tree, whose branch to the goal wanders (1.8x RRTConnect's length on Reeds-Shepp, 2.9-3.5x on
/// Dubins in bench/se2_defaults); the vertices it visited are valid and lie around that branch.
/// When @p stop fires between rounds: Knowledge::shortestOpenPath() (the planner's termination
/// condition holds here too). Empty when no route through visited vertices is left (never after a
/// query that reached @p to with this knowledge: its trajectory's edges are open).
std::vector<VertexId> verifiedShortestPath(Knowledge& knowledge, Sensor& sensor, VertexId from, VertexId to,
                                           const std::function<double(VertexId, VertexId)>& length,
                                           const std::function<bool()>& stop);

/// One end of the last query: the exact state and the graph vertex it connected to.
struct QueryEnd {
    const ompl::base::State* state = nullptr;
    VertexId vertex = kNoVertex;
};

/// Adds to @p data every edge @p knowledge knows open, both ways (cost 1), its vertices tagged
/// 1 + the failed attempts made from them (@p failedFrom), and the connections to the query's
/// exact @p start and @p goal (tagged 0; back edges only where @p symmetric).
void addKnownGraph(ompl::base::PlannerData& data, const Knowledge& knowledge, const VertexStates& states,
                   const std::unordered_map<VertexId, std::uint64_t>& failedFrom, QueryEnd start, QueryEnd goal,
                   bool symmetric);

/// Distinct task cells of @p goal the configurations of @p trajectory fall in.
std::uint64_t coveredCells(const CoverageGoal& goal, const std::vector<VertexId>& trajectory, VertexStates& states);

/// Why a solve() that got past its checks of the planner's own state ended with @p status.
/// ABORT is the memory budget (@p overBudget), the proof of @p unreachable (OMPL 1.5's
/// kUnreachableStatus) or else a graph too large to enumerate for a cover goal (poseGoals).
/// Informs (OMPL_INFORM) that planner @p name proved no goal reachable on its graph (@p userGraph:
/// the user's vertices, else its lattice). @p oneWay: the space's motions are one-way (Dubins) and
/// the knowledge undirected, so the proof is about the edges valid both ways.
void informUnreachable(const std::string& name, bool userGraph, bool oneWay);

StopReason stopReasonOf(const ompl::base::PlannerStatus& status, bool overBudget, bool unreachable);

/// The benchmark columns of the last query (PlannerData::properties): moves, failed_moves, marks,
/// motion_checks, merge_checks, goal_unreachable, stop_reason (StopReason's value), covered_vertices, executed_length
/// (0 without @p executed), executed_states, failed_attempts (summed over @p failedFrom), known_edges,
/// and covered_cells for a cover-goal query.
/// Motion checks of a query: trying edges, and checking the returned path's merged segments.
struct QueryChecks {
    std::uint64_t edges = 0;
    std::uint64_t merged = 0;
};

void addQueryProperties(ompl::base::PlannerData& data, const SearchResult& result, bool unreachable, StopReason reason,
                        QueryChecks checks, const ompl::geometric::PathGeometric* executed,
                        const std::unordered_map<VertexId, std::uint64_t>& failedFrom, std::uint64_t knownEdges,
                        std::optional<std::uint64_t> cells);

}  // namespace sensorplan
