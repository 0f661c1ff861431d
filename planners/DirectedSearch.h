#pragma once
/// @file OSP and P-DFS on a space whose interpolation is not symmetric (a forward-only car): which
/// searches keep each direction of an edge apart, where a forward-only car's lattice is anchored,
/// and the restarts that make such a search's "unreachable" a proof on the directed lattice.
#include <functional>
#include <limits>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <Eigen/Core>

#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {

/// OSP and P-DFS on a space whose interpolation is not symmetric (a Dubins car drives forward only)
/// keep each direction of an edge apart: the motion is checked the way the agent moves, a failure
/// closes that direction only, and their marks (always the wavefront's, makeMarker()) run over the
/// directions not known closed. P-DFS backs up to its trunk over edges verified in the direction
/// travelled, or from its root (Agents.cpp, backUpDirected). DFS and D* Lite step back along their
/// tree and keep the undirected rule: an edge is open when the motion is valid both ways.
inline bool directedKnowledge(Algorithm algorithm, bool symmetric) {
    return !symmetric &&
           (algorithm == Algorithm::Osp || algorithm == Algorithm::Pdfs || algorithm == Algorithm::PdfsForget);
}

/// A forward-only car's lattice is anchored at the start's x and y, its headings on the axes, not at
/// the start's: a turn of a lattice off the axes is no arc (bench/se2_defaults' room with a start of
/// -2 rad was unsolved). When the goal's heading (a single goal state) is within kGoalHeadingSnap of
/// an axis the headings are turned onto it: the car must arrive in that heading, and OMPL's car demo
/// (-0.99 pi, 1 r from two walls) was joined to no vertex a forward-only car can reach on the axes.
/// The lattice's spacing, 1.05 r (kCarSpacingOffAxis), gives such slightly turned turns the slack
/// of two short straights.
constexpr double kGoalHeadingSnap = 0.05;  // rad: the demo's goal is 0.031 off; 0.37 off was unsolved

/// A reach that takes every connection candidate (GraphConnector::connectAll(), setGoalReach()):
/// a directed search's start and goal may join any of them, since the nearest may be one the agent
/// cannot drive out of or into (a car's vertex at a bound, facing out).
constexpr double kEveryCandidate = std::numeric_limits<double>::infinity();

/// Sets @p anchor's heading (its last coordinate) to the goal's offset from the nearest axis when
/// that is within kGoalHeadingSnap, else to 0.
void headingOfGoal(const ompl::base::ProblemDefinitionPtr& pdef, const JointSpaceMapping& mapping,
                   Eigen::VectorXd& anchor);

/// Directed knowledge, find-goal: an agent that drove into a vertex with no way on (a forward-only
/// car facing a wall, its reverse a loop) proved only that no path leaves the vertex its result
/// names (SearchResult::provedFrom: OSP's last vertex, P-DFS's root). This starts it again at the
/// start vertex with what it learnt (@p search keeps the knowledge); it never enters an unmarked
/// vertex, so each new run learns a closed direction, reaches the goal, or proves it from the start
/// vertex: no path leaves it. Then the next of @p startVertices (the vertices the start state
/// joins, in distance order, asked for once when first needed) becomes the start vertex, until
/// none is left: a proof on the directed lattice. (A cover-goal agent starts again by itself, as a
/// covering path cannot begin anew: AgentRun::goesOnPastDeadEnd().)
/// @param first the first run's result, from @p startVertex
/// @param fromStart the problem the first run solved
/// @param startVertex in: the first run's start vertex; out: the last run's
/// @return the last run's result (its trajectory from @p startVertex), with every run's moves,
///         failed moves, marks, plan time and attempts
SearchResult restartAtDeadEnds(SearchResult first, Problem fromStart, VertexId& startVertex,
                               const std::function<std::vector<VertexId>()>& startVertices,
                               const std::function<SearchResult(Problem)>& search);

}  // namespace sensorplan
