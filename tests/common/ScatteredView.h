#pragma once
// A graph that is another in every respect but says its ids are scattered (Graph::scatteredIds()),
// so that small graphs exercise what large lattices get: hashed per-vertex tables and the focused
// marker's StackBucketQueue. The base's digits (mixedRadixIds()) are passed through.
#include "sensorplan/graph/Graph.h"

namespace sensorplan::testing {

class ScatteredView : public Graph {
  public:
    explicit ScatteredView(const Graph& base) : base_(base) {}
    void neighbors(VertexId v, std::vector<VertexId>& out) const override { base_.neighbors(v, out); }
    std::uint64_t idBound() const override { return base_.idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return base_.vertexCount(); }
    bool isVertex(VertexId v) const override { return base_.isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { base_.vertices(out); }
    std::uint64_t distanceLowerBound(VertexId a, VertexId b) const override { return base_.distanceLowerBound(a, b); }
    const MixedRadixIds* mixedRadixIds() const override { return base_.mixedRadixIds(); }
    std::string describe(VertexId v) const override { return base_.describe(v); }
    bool scatteredIds() const override { return true; }

  private:
    const Graph& base_;
};

}  // namespace sensorplan::testing
