#pragma once
/// @file A view of a graph whose neighbour order (the agents' tie-break) is a seeded permutation.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>

#include "sensorplan/graph/Graph.h"

namespace sensorplan {

/// Presents @p base with each vertex's neighbours in a pseudo-random order fixed by the seed and
/// the vertex, so ties between equally marked neighbours are broken at random but reproducibly.
class ShuffledGraph : public Graph {
  public:
    ShuffledGraph(std::shared_ptr<const Graph> base, std::uint64_t seed) : base_(std::move(base)), seed_(seed) {}

    void neighbors(VertexId v, std::vector<VertexId>& out) const override {
        base_->neighbors(v, out);
        std::mt19937_64 rng(seed_ ^ (v * 0x9E3779B97F4A7C15ULL));
        std::shuffle(out.begin(), out.end(), rng);
    }
    std::uint64_t idBound() const override { return base_->idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return base_->vertexCount(); }
    bool isVertex(VertexId v) const override { return base_->isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { base_->vertices(out); }
    std::string describe(VertexId v) const override { return base_->describe(v); }
    std::uint64_t distanceLowerBound(VertexId a, VertexId b) const override { return base_->distanceLowerBound(a, b); }
    /// The ids are the base's, and so is how scattered a search's are.
    bool scatteredIds() const override { return base_->scatteredIds(); }

  private:
    std::shared_ptr<const Graph> base_;
    std::uint64_t seed_;
};

}  // namespace sensorplan
