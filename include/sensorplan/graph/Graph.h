#pragma once
/// @file The topology interface every agent searches: graph/ holds topology only (docs/ARCHITECTURE.md).
#include <optional>
#include <string>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

class GridGeometry;
class MixedRadixIds;

/// Topology of an undirected, unweighted search graph under the freespace assumption: every
/// edge that might exist. What the robot has learnt about the edges lives in Knowledge, what is
/// really there lives behind a Sensor; the same agents therefore run on grids, joint lattices and
/// the thesis's IK sheet graphs (ch. 4).
class Graph {
  public:
    virtual ~Graph() = default;

    /// Writes the neighbours of @p v into @p out (cleared first). The order is fixed and is the
    /// tie-breaking order of every agent.
    virtual void neighbors(VertexId v, std::vector<VertexId>& out) const = 0;

    /// Every vertex id is below this bound (used to choose dense or hashed per-vertex storage).
    virtual std::uint64_t idBound() const = 0;

    /// Number of vertices when the graph is finite and small enough to enumerate; std::nullopt for
    /// implicit graphs that are only ever explored locally.
    virtual std::optional<std::uint64_t> vertexCount() const = 0;

    /// True when @p v names a vertex of this graph.
    virtual bool isVertex(VertexId v) const = 0;

    /// Enumerates the vertices (only for graphs with a vertexCount()).
    /// @pre vertexCount().has_value()
    virtual void vertices(std::vector<VertexId>& out) const = 0;

    /// A lower bound on the number of edges between @p a and @p b in this topology (every edge
    /// assumed open), for the focused markers and D* Lite: admissible (never more than the true
    /// distance) and consistent (neighbours' bounds to the same vertex differ by at most 1), and a
    /// metric (symmetric, triangle inequality). 0 when the graph knows none, which makes focused
    /// search a plain breadth-first wavefront. Grids: Manhattan; joint lattices: L1 over joint
    /// indices, the short way round on continuous joints.
    virtual std::uint64_t distanceLowerBound(VertexId a, VertexId b) const {
        (void)a;
        (void)b;
        return 0;
    }

    /// When the ids are a regular lattice's mixed-radix digits and distanceLowerBound() is exactly
    /// their L1 distance (MixedRadixIds::distance), their description, for callers that compute the
    /// bound in a loop; nullptr otherwise (the default). A graph that returns them promises it
    /// (JointLattice is final for that reason).
    virtual const MixedRadixIds* mixedRadixIds() const { return nullptr; }

    /// When the ids are a 4-connected grid's (GridGeometry) and neighbors() and
    /// distanceLowerBound() are exactly the geometry's (its neighbour order, its Manhattan
    /// distance), that geometry: Knowledge walks live neighbours and the focused marker computes
    /// its heuristic (and its pocket heuristic) inline through it. nullptr otherwise (the default).
    /// The graph's own declaration of its traits, as mixedRadixIds() is: no caller looks at types.
    virtual const GridGeometry* gridGeometry() const { return nullptr; }

    /// A short human-readable name of @p v, e.g. "(3, 4)" on a grid.
    virtual std::string describe(VertexId v) const { return std::to_string(v); }

    /// True when a search touches a small, scattered share of the ids (a lattice of three or more
    /// joints, whose neighbours lie steps^j ids apart): per-vertex tables are then hashed even
    /// where the id bound would allow a dense array, so memory follows the vertices touched
    /// instead of one page per touched vertex.
    virtual bool scatteredIds() const { return false; }
};

}  // namespace sensorplan
