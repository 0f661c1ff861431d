#pragma once
// Knowledge with edges closed at random: the random worlds of the marker tests.
#include <random>
#include <vector>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/Knowledge.h"

namespace sensorplan::testing {

/// Closes each edge of @p graph in @p k (drawn once, from its lower end) with probability
/// @p percent / 100.
inline void closeEdgesAtRandom(Knowledge& k, const Graph& graph, unsigned percent, std::mt19937_64& rng) {
    std::vector<VertexId> nbrs;
    for (VertexId v = 0; v < graph.idBound(); ++v) {
        graph.neighbors(v, nbrs);
        for (VertexId w : nbrs)
            if (w > v && rng() % 100 < percent) k.setEdge(v, w, EdgeStatus::Closed);
    }
}

}  // namespace sensorplan::testing
