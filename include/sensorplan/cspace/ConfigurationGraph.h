#pragma once
/// @file The interface of graphs over joint space (JointLattice, SheetGraph): topology plus configurations.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/cspace/TaskGroups.h"
#include "sensorplan/graph/Graph.h"
#include "sensorplan/kinematics/JointLimits.h"

namespace sensorplan {

/// A Graph whose vertices stand for joint configurations of an arm, every edge being the straight
/// joint motion jointDifference(limits(), configuration(u), configuration(v)). The joint space is
/// the graph's own: dof() joints with limits(), which may be a part of an arm's joints (held
/// joints left out) or shifted (a base yaw added to joint 0); mapping it onto the arm is the
/// caller's business. Agents see only the Graph; scenes, planners and pictures use the rest.
class ConfigurationGraph : public Graph {
  public:
    /// Maps a configuration of this graph to a task cell (e.g. forward kinematics then
    /// TaskGrid::cellOf), or std::nullopt when it maps onto none.
    using TaskMap = std::function<std::optional<std::size_t>(const Eigen::VectorXd&)>;

    /// Joints of the graph's configurations.
    virtual int dof() const = 0;
    /// One per joint.
    virtual const std::vector<JointLimits>& limits() const = 0;
    /// Configuration of @p v (size dof()). @pre isVertex(v)
    virtual Eigen::VectorXd configuration(VertexId v) const = 0;
    /// The vertex nearest to @p q (each graph says in which sense), kNoVertex for an empty graph.
    /// @throws std::invalid_argument when q.size() != dof() or q has a non-finite value
    virtual VertexId nearest(const Eigen::VectorXd& q) const = 0;

    /// The goal groups of the task cells (ch. 4.5): every vertex v with map(configuration(v)) == c,
    /// c < cellCount, in group c. This one implementation enumerates the vertices; a graph built
    /// over a task grid (SheetGraph) knows its vertices' cells and overrides it.
    /// @param shouldStop polled every 4096 vertices (on the calling thread); when it returns true
    ///        std::nullopt is returned
    /// @param threads how many threads call @p map and configuration() at once (1: only the caller;
    ///        more only when both are safe to call concurrently, as pure forward kinematics is). The
    ///        groups are the same whatever the count: vertices join them in id order.
    /// @throws std::logic_error when the graph has no vertexCount(); what @p map throws
    virtual std::optional<TaskGroups> taskGroups(const TaskMap& map, std::size_t cellCount,
                                                 const std::function<bool()>& shouldStop = {},
                                                 unsigned threads = 1) const;
};

}  // namespace sensorplan
