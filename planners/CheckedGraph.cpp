#include "CheckedGraph.h"

#include <ompl/util/Exception.h>

namespace sensorplan {

CheckedGraph::CheckedGraph(std::shared_ptr<const Graph> graph, std::string owner)
    : graph_(std::move(graph)), bound_(graph_->idBound()), owner_(std::move(owner)) {}

void CheckedGraph::neighbors(VertexId v, std::vector<VertexId>& out) const {
    graph_->neighbors(v, out);
    for (VertexId w : out)
        if (w >= bound_) outOfBound("vertex " + std::to_string(v) + " has neighbour id", w);
}

void CheckedGraph::vertices(std::vector<VertexId>& out) const {
    graph_->vertices(out);
    for (VertexId w : out)
        if (w >= bound_) outOfBound("vertex list holds id", w);
}

void CheckedGraph::outOfBound(const std::string& what, VertexId id) const {
    throw ompl::Exception(owner_ + ": the graph's " + what + " " + std::to_string(id) +
                          ", outside the graph's id bound " + std::to_string(bound_) + " (idBound())");
}

}  // namespace sensorplan
