#pragma once
/// @file D* Lite (S. Koenig, M. Likhachev, "D* Lite", AAAI-02; the optimised version of its
/// Fig. 4), the incremental heuristic search OSP (ch. 5.4) is measured against.
#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/SearchResult.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

/// D* Lite under OSP's sensor model: every edge the agent has not found closed costs 1, a failed
/// move (Sensor::tryMove) closes its edge (cost infinity), and nothing else is ever sensed.
///
/// The search runs backwards, from the active goals (each with rhs = 0, so goal sets and goal
/// groups work) towards the agent, with the heuristic Graph::distanceLowerBound(s, agent), the key
/// modifier km of the paper and a binary heap that knows each vertex's position (update and
/// remove in O(log n)); g and rhs live in a VertexMap, so implicit lattices pay only for what the
/// search touches. After each search the agent moves to the live neighbour s' with the least
/// 1 + g(s'), the first in graph order on ties (OSP's tie-break); the search is repaired when a
/// move fails and, in cover-goal problems, when a reached goal group is retired (its vertices'
/// rhs rise from 0, a change like any other). result.unreachable when rhs(agent) is infinite
/// while a goal is active.
///
/// Reported as the other agents do (SearchOptions: logAttempts, shouldStop — also polled inside
/// the search —, progress, knowledge; the marking options do not apply and are ignored), plus:
/// result.marks = g and rhs values written (a write that would leave the value unchanged is not
/// made and not counted; the goals' initial rhs = 0 count), result.expansions = vertices taken off
/// the queue and made consistent or reset to infinity (key updates of the lazy re-keying excluded).
/// @throws std::invalid_argument when the start is not a vertex or the knowledge handed over
/// belongs to another graph.
SearchResult runDStarLite(const Graph& graph, Sensor& sensor, Problem problem, const SearchOptions& options = {});

}  // namespace sensorplan
