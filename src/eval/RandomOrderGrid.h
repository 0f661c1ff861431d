#pragma once
// Private to sensorplan_eval: a grid whose agents break ties between equally marked neighbours at
// random (the coverage figures' and 7-3/7-4's random-order sensitivity rows).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sensorplan/eval/Random.h"
#include "sensorplan/graph/GridGraph.h"

namespace sensorplan::eval::detail {

/// A grid whose neighbour lists (the agents' tie-break order, graph order east, south, west,
/// north in the headline) are each in one of the 24 orders, drawn per vertex: ties between equally
/// marked neighbours broken at random, the same way at every visit of the vertex. A table of
/// one order per vertex, so the markers' neighbour scans stay cheap (ShuffledGraph seeds a
/// generator per scan).
class RandomOrderGrid : public Graph {
  public:
    RandomOrderGrid(const GridGraph& grid, Rng& rng) : grid_(grid), order_(grid.idBound()) {
        for (auto& o : order_) o = static_cast<unsigned char>(rng.below(24));
    }
    void neighbors(VertexId v, std::vector<VertexId>& out) const override {
        grid_.neighbors(v, out);
        // The order-th permutation in the factorial number system.
        unsigned code = order_[v];
        for (std::size_t i = 0; i + 1 < out.size(); ++i) {
            const std::size_t left = out.size() - i;
            std::swap(out[i], out[i + code % left]);
            code /= static_cast<unsigned>(left);
        }
    }
    std::uint64_t idBound() const override { return grid_.idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return grid_.vertexCount(); }
    bool isVertex(VertexId v) const override { return grid_.isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { grid_.vertices(out); }
    std::uint64_t distanceLowerBound(VertexId a, VertexId b) const override { return grid_.distanceLowerBound(a, b); }
    std::string describe(VertexId v) const override { return grid_.describe(v); }

  private:
    const GridGraph& grid_;
    std::vector<unsigned char> order_;
};

}  // namespace sensorplan::eval::detail
