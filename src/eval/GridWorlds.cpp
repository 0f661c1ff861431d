#include "sensorplan/eval/GridWorlds.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace sensorplan::eval {

const char* toString(ObstacleKind kind) {
    switch (kind) {
        case ObstacleKind::CutEdges:
            return "cut-edges";
        case ObstacleKind::BlockedClusters:
            return "blocked-clusters";
        case ObstacleKind::CutWalls:
            return "cut-walls";
    }
    return "?";
}

namespace {

void checkSpec(const GridWorldSpec& s) {
    const auto bad = [](const std::string& field, double value) {
        throw std::invalid_argument("GridWorldSpec." + field + " = " + std::to_string(value) + " is out of range");
    };
    if (s.width < 2) bad("width", s.width);
    if (s.height < 2) bad("height", s.height);
    if (!(s.maxClosedFraction >= 0.0 && s.maxClosedFraction <= 1.0)) bad("maxClosedFraction", s.maxClosedFraction);
    if (s.minClusterSide < 1) bad("minClusterSide", s.minClusterSide);
    if (s.maxClusterSide < s.minClusterSide) bad("maxClusterSide", s.maxClusterSide);
    if (s.minWallLength < 1) bad("minWallLength", s.minWallLength);
    if (s.maxWallLength < s.minWallLength) bad("maxWallLength", s.maxWallLength);
}

/// Every edge of the full grid, each once, lower id first.
std::vector<std::pair<VertexId, VertexId>> gridEdges(const GridGraph& g) {
    std::vector<std::pair<VertexId, VertexId>> edges;
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            if (x + 1 < g.width()) edges.emplace_back(g.id(x, y), g.id(x + 1, y));
            if (y + 1 < g.height()) edges.emplace_back(g.id(x, y), g.id(x, y + 1));
        }
    return edges;
}

std::size_t closedEdges(const GridGraph& g, const std::vector<std::pair<VertexId, VertexId>>& edges) {
    std::size_t closed = 0;
    for (const auto& [u, v] : edges)
        if (!g.passable(u, v)) ++closed;
    return closed;
}

VertexId randomFreeCell(const GridGraph& g, Rng& rng) {
    std::vector<VertexId> free;
    for (VertexId v = 0; v < g.idBound(); ++v)
        if (!g.blocked(v)) free.push_back(v);
    if (free.empty()) return kNoVertex;
    return free[rng.below(free.size())];
}

}  // namespace

GridWorld randomGridWorld(const GridWorldSpec& spec, Rng& rng) {
    checkSpec(spec);
    GridWorld world{GridGraph(spec.width, spec.height)};
    GridGraph& g = world.grid;
    auto edges = gridEdges(g);
    world.targetFraction = rng.uniform(0.0, spec.maxClosedFraction);
    const auto target =
        static_cast<std::size_t>(std::llround(world.targetFraction * static_cast<double>(edges.size())));
    if (spec.obstacles == ObstacleKind::CutEdges) {
        // A partial Fisher-Yates shuffle picks `target` distinct edges.
        for (std::size_t i = 0; i < target; ++i) {
            const std::size_t j = i + static_cast<std::size_t>(rng.below(edges.size() - i));
            std::swap(edges[i], edges[j]);
            g.cutEdge(edges[i].first, edges[i].second);
        }
        world.obstacleCount = target;
    } else if (spec.obstacles == ObstacleKind::CutWalls) {
        // A horizontal wall lies between rows y and y + 1 and cuts the vertical edges of columns
        // x0 .. x0 + L - 1; a vertical one lies between columns x and x + 1 likewise.
        while (g.cutEdgeCount() < target) {
            const bool horizontal = rng.below(2) == 0;
            const int along = horizontal ? spec.width : spec.height, across = horizontal ? spec.height : spec.width;
            const int length = std::min(rng.between(spec.minWallLength, spec.maxWallLength), along);
            const int start = rng.between(0, along - length), line = rng.between(0, across - 2);
            for (int k = start; k < start + length; ++k)
                if (horizontal)
                    g.cutEdge(g.id(k, line), g.id(k, line + 1));
                else
                    g.cutEdge(g.id(line, k), g.id(line + 1, k));
            ++world.obstacleCount;
        }
    } else {
        std::size_t closed = 0;
        while (closed < target) {
            const int w = std::min(rng.between(spec.minClusterSide, spec.maxClusterSide), spec.width);
            const int h = std::min(rng.between(spec.minClusterSide, spec.maxClusterSide), spec.height);
            const int x0 = rng.between(0, spec.width - w), y0 = rng.between(0, spec.height - h);
            for (int y = y0; y < y0 + h; ++y)
                for (int x = x0; x < x0 + w; ++x) g.setBlocked(g.id(x, y));
            ++world.obstacleCount;
            closed = closedEdges(g, edges);
        }
    }
    world.closedEdgeCount = closedEdges(g, edges);
    return world;
}

std::vector<char> reachableCells(const GridGraph& grid, VertexId start) {
    if (start >= grid.idBound() || grid.blocked(start)) return std::vector<char>(grid.idBound(), 0);
    return grid.reachableFrom(start);
}

GridFindProblem randomFindProblem(const GridWorldSpec& spec, Rng& rng) {
    constexpr std::size_t kMaxDraws = 100000;
    for (std::size_t rejected = 0; rejected < kMaxDraws; ++rejected) {
        GridWorld world = randomGridWorld(spec, rng);
        const VertexId start = randomFreeCell(world.grid, rng);
        const VertexId goal = randomFreeCell(world.grid, rng);
        if (start == kNoVertex || start == goal || !reachableCells(world.grid, start)[goal]) continue;
        return GridFindProblem{std::move(world), start, goal, rejected};
    }
    throw std::runtime_error("randomFindProblem: no problem with a reachable goal in " + std::to_string(kMaxDraws) +
                             " draws");
}

GridCoverProblem randomCoverProblem(const GridWorldSpec& spec, Rng& rng) {
    for (;;) {
        GridWorld world = randomGridWorld(spec, rng);
        const VertexId start = randomFreeCell(world.grid, rng);
        if (start != kNoVertex) return GridCoverProblem{std::move(world), start};
    }
}

}  // namespace sensorplan::eval
