#pragma once
/// @file Effective resistance of unit-resistor networks: the "density of feasible paths" of fig. 7-17.
#include <cstddef>
#include <utility>
#include <vector>

#include "sensorplan/graph/GridGraph.h"

namespace sensorplan::eval {

/// A circuit of unit resistors (thesis ch. 7.4.4: every edge of the graph is a resistor). Nodes
/// are 0 .. nodeCount - 1; a pair listed twice is two resistors in parallel; self-loops carry no
/// current and are ignored.
struct ResistorNetwork {
    std::size_t nodeCount = 0;
    std::vector<std::pair<std::size_t, std::size_t>> resistors;
};

/// Which Eigen sparse solver solves the grounded Laplacian system.
enum class ResistanceSolver {
    SimplicialLDLT,     ///< direct sparse Cholesky (exact up to rounding); the default
    ConjugateGradient,  ///< iterative, relative residual 1e-12
};

/// Effective resistance between @p source and the set @p grounds tied together at 0 V: the
/// voltage at the source when a unit current is injected there. Solves L_r v = e_source, where
/// L_r is the Laplacian of the source's connected component with the grounded nodes' rows and
/// columns removed (nodes outside the component carry no current and are left out, so L_r is
/// positive definite).
/// @return 0 when the source is grounded; +infinity when no ground is connected to the source.
/// @throws std::invalid_argument for a node index out of range, no ground, or a solver failure.
double effectiveResistance(const ResistorNetwork& network, std::size_t source, const std::vector<std::size_t>& grounds,
                           ResistanceSolver solver = ResistanceSolver::SimplicialLDLT);

/// Which edges of a grid become resistors.
enum class GridEdges {
    Assumed,  ///< every edge of the 4-connected grid, as the robot assumes before it moves (freespace assumption)
    Actual,   ///< only passable edges (no blocked end, not cut)
};

/// The grid as a circuit, node = vertex id, one unit resistor per edge of @p edges.
ResistorNetwork gridNetwork(const GridGraph& grid, GridEdges edges);

/// Fig. 7-17's density of feasible paths: effective resistance from @p start to the grounded
/// @p goals in the optimistic graph divided by that in the actual graph; in [0, 1] (Rayleigh's
/// monotonicity law), 1 without obstacles, 0 when no goal is reachable.
/// @pre start is not a goal
double feasiblePathDensity(const GridGraph& grid, VertexId start, const std::vector<VertexId>& goals,
                           ResistanceSolver solver = ResistanceSolver::SimplicialLDLT);

}  // namespace sensorplan::eval
