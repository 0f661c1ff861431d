#pragma once
// Shared fixtures for the grid tests: random problems like the thesis's (blocked cells and cut
// edges at a chosen density) and the oracle (plain BFS on the true graph).
#include <cstdint>
#include <random>
#include <vector>

#include "sensorplan/graph/GridGraph.h"

namespace sensorplan::testing {

struct RandomGridSpec {
    int width = 10;
    int height = 10;
    double blockedDensity = 0.1;  // fraction of cells blocked
    double cutDensity = 0.1;      // fraction of edges between free cells cut
};

/// A random grid: each cell blocked with probability blockedDensity, each edge cut with
/// probability cutDensity.
inline GridGraph randomGrid(const RandomGridSpec& spec, std::mt19937_64& rng) {
    GridGraph g(spec.width, spec.height);
    std::bernoulli_distribution block(spec.blockedDensity), cut(spec.cutDensity);
    for (VertexId v = 0; v < g.idBound(); ++v)
        if (block(rng)) g.setBlocked(v);
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            if (x + 1 < spec.width && cut(rng)) g.cutEdge(g.id(x, y), g.id(x + 1, y));
            if (y + 1 < spec.height && cut(rng)) g.cutEdge(g.id(x, y), g.id(x, y + 1));
        }
    return g;
}

/// A uniformly random free cell (the grid must have one).
inline VertexId randomFreeCell(const GridGraph& g, std::mt19937_64& rng) {
    std::uniform_int_distribution<VertexId> pick(0, g.idBound() - 1);
    for (;;) {
        const VertexId v = pick(rng);
        if (!g.blocked(v)) return v;
    }
}

inline bool hasFreeCell(const GridGraph& g) {
    for (VertexId v = 0; v < g.idBound(); ++v)
        if (!g.blocked(v)) return true;
    return false;
}

/// The oracle: vertices reachable from @p start over passable edges (plain BFS on the true graph).
inline std::vector<char> reachableSet(const GridGraph& g, VertexId start) {
    std::vector<char> seen(g.idBound(), 0);
    std::vector<VertexId> queue{start}, nbrs;
    seen[start] = 1;
    for (std::size_t i = 0; i < queue.size(); ++i) {
        g.trueNeighbors(queue[i], nbrs);
        for (VertexId w : nbrs)
            if (!seen[w]) {
                seen[w] = 1;
                queue.push_back(w);
            }
    }
    return seen;
}

/// N and M of ch. 5.5 (e), (f): reachable vertices, and edges of the optimistic graph that touch
/// a reachable vertex (edges to unreachable vertices included).
struct ReachableSize {
    std::uint64_t n = 0;
    std::uint64_t m = 0;
};

inline ReachableSize reachableSize(const GridGraph& g, const std::vector<char>& reach) {
    ReachableSize s;
    std::vector<VertexId> nbrs;
    for (VertexId v = 0; v < g.idBound(); ++v) {
        if (reach[v]) ++s.n;
        g.neighbors(v, nbrs);
        for (VertexId w : nbrs)
            if (w > v && (reach[v] || reach[w])) ++s.m;
    }
    return s;
}

}  // namespace sensorplan::testing
