#pragma once
/// @file A user's graph (SensorBasedPlanner::setGraph) whose ids are checked as the search reads them.
#include <memory>
#include <string>

#include "sensorplan/graph/Graph.h"

namespace sensorplan {

/// Forwards every question to the user's graph and checks what comes back before the search
/// indexes its tables with it: a neighbour or a listed vertex at or above idBound() is an
/// ompl::Exception naming the vertex and the id (solve() returns ABORT), never a write past a
/// dense table or a table grown to the bad id. The check costs one comparison an id.
class CheckedGraph final : public Graph {
  public:
    /// @p owner prefixes the messages (the planner's name).
    CheckedGraph(std::shared_ptr<const Graph> graph, std::string owner);

    void neighbors(VertexId v, std::vector<VertexId>& out) const override;
    std::uint64_t idBound() const override { return bound_; }
    std::optional<std::uint64_t> vertexCount() const override { return graph_->vertexCount(); }
    bool isVertex(VertexId v) const override { return v < bound_ && graph_->isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override;
    std::uint64_t distanceLowerBound(VertexId a, VertexId b) const override { return graph_->distanceLowerBound(a, b); }
    const MixedRadixIds* mixedRadixIds() const override { return graph_->mixedRadixIds(); }
    std::string describe(VertexId v) const override { return graph_->describe(v); }
    bool scatteredIds() const override { return graph_->scatteredIds(); }

  private:
    [[noreturn]] void outOfBound(const std::string& what, VertexId id) const;

    std::shared_ptr<const Graph> graph_;
    std::uint64_t bound_;
    std::string owner_;
};

}  // namespace sensorplan
