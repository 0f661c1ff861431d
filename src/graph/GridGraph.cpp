#include "sensorplan/graph/GridGraph.h"

#include <cstdlib>
#include <stdexcept>

#include "sensorplan/core/Checks.h"

namespace sensorplan {

namespace {
/// The size check before the geometry is built from it.
int checkedWidth(int width, int height) {
    checkGridSize("GridGraph", width, height, GridGraph::kMaxCells);
    return width;
}
}  // namespace

GridGeometry::GridGeometry(int width, int height) : width_(width), height_(height) {
    static_assert(kMaxCells <= std::uint64_t{1} << 26, "rowOf() is exact for ids below 2^26");
    unsigned log2Width = 0;  // ceil(log2 width)
    while ((std::uint64_t{1} << log2Width) < static_cast<std::uint64_t>(width)) ++log2Width;
    rowShift_ = 26 + log2Width;
    rowReciprocal_ = ((std::uint64_t{1} << rowShift_) + width - 1) / static_cast<std::uint64_t>(width);
}

GridGraph::GridGraph(int width, int height)
    : width_(checkedWidth(width, height)), height_(height), geometry_(width, height) {
    blocked_.assign(static_cast<std::size_t>(width) * height, 0);
}

void GridGraph::setBlocked(VertexId v, bool blocked) {
    blocked_.at(v) = blocked ? 1 : 0;
}

std::uint64_t GridGraph::edgeKey(VertexId u, VertexId v) {
    if (u > v) std::swap(u, v);
    return (u << 32) ^ v;
}

void GridGraph::cutEdge(VertexId u, VertexId v) {
    const int dx = std::abs(x(u) - x(v)), dy = std::abs(y(u) - y(v));
    if (!isVertex(u) || !isVertex(v) || dx + dy != 1)
        throw std::invalid_argument("GridGraph::cutEdge: " + describe(u) + " and " + describe(v) +
                                    " are not adjacent cells");
    cut_.insert(edgeKey(u, v));
}

bool GridGraph::cut(VertexId u, VertexId v) const {
    return !cut_.empty() && cut_.count(edgeKey(u, v)) != 0;
}

bool GridGraph::passable(VertexId u, VertexId v) const {
    return !blocked(u) && !blocked(v) && !cut(u, v);
}

std::uint64_t GridGraph::distanceLowerBound(VertexId a, VertexId b) const {
    const int dx = x(a) - x(b), dy = y(a) - y(b);
    return static_cast<std::uint64_t>(dx < 0 ? -dx : dx) + static_cast<std::uint64_t>(dy < 0 ? -dy : dy);
}

void GridGraph::neighbors(VertexId v, std::vector<VertexId>& out) const {
    out.clear();
    forEachNeighbor(v, [&out](VertexId w) { out.push_back(w); });
}

void GridGraph::trueNeighbors(VertexId v, std::vector<VertexId>& out) const {
    neighbors(v, out);
    std::size_t k = 0;
    for (VertexId w : out)
        if (passable(v, w)) out[k++] = w;
    out.resize(k);
}

std::vector<char> GridGraph::reachableFrom(VertexId start) const {
    // Level by level, holding one level and the next: a queue of every cell reached cost 8 bytes
    // per cell at the end of a run, when the run's own tables are largest.
    std::vector<char> seen(static_cast<std::size_t>(idBound()), 0);
    std::vector<VertexId> level{start}, next, nbrs;
    seen[static_cast<std::size_t>(start)] = 1;
    while (!level.empty()) {
        next.clear();
        for (VertexId v : level) {
            trueNeighbors(v, nbrs);
            for (VertexId w : nbrs)
                if (!seen[static_cast<std::size_t>(w)]) {
                    seen[static_cast<std::size_t>(w)] = 1;
                    next.push_back(w);
                }
        }
        level.swap(next);
    }
    return seen;
}

void GridGraph::vertices(std::vector<VertexId>& out) const {
    out.resize(idBound());
    for (VertexId v = 0; v < out.size(); ++v) out[v] = v;
}

std::string GridGraph::describe(VertexId v) const {
    return "(" + std::to_string(x(v)) + ", " + std::to_string(y(v)) + ")";
}

}  // namespace sensorplan
