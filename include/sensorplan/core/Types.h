#pragma once
/// @file Basic vocabulary shared by every graph, marker and agent.
#include <cstdint>
#include <limits>

namespace sensorplan {

/// A vertex of a search graph. Ids are dense for finite graphs (GridGraph, SheetGraph) and
/// implicit mixed-radix codes for JointLattice, so they are 64-bit.
using VertexId = std::uint64_t;
inline constexpr VertexId kNoVertex = std::numeric_limits<VertexId>::max();

/// A mark (thesis ch. 5.2): the number of edges of the shortest optimistic path to a goal.
using Mark = std::int32_t;
inline constexpr Mark kUnmarked = -1;

}  // namespace sensorplan
