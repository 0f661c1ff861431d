#pragma once
/// @file What the robot has learnt: edge status, visits and the P-DFS visited tree (ch. 5.2, 5.5).
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/VertexMap.h"

namespace sensorplan {

/// Status of an edge (thesis ch. 5.2): unknown (never tried), open (traversed), closed (failed).
enum class EdgeStatus : std::uint8_t { Unknown, Open, Closed };

/// The robot's knowledge of a graph, kept apart from its topology so the same agents run on any
/// Graph. Besides edge status and visit counts it holds the P-DFS visited tree: each tree vertex's
/// source neighbour and the chronological trunk (root ... current). The tree can be forgotten
/// (fig. 7-21) while visit counts and closed edges are kept.
class Knowledge {
  public:
    explicit Knowledge(const Graph& graph);

    const Graph& graph() const { return graph_; }

    EdgeStatus edge(VertexId u, VertexId v) const;
    void setEdge(VertexId u, VertexId v, EdgeStatus status);
    bool closed(VertexId u, VertexId v) const { return edge(u, v) == EdgeStatus::Closed; }
    std::uint64_t closedEdgeCount() const { return closedCount_; }

    /// Neighbours of @p v over edges that are not closed (thesis: "neighbour"), in graph order.
    void liveNeighbors(VertexId v, std::vector<VertexId>& out) const;

    /// Records that the robot occupies @p v (again).
    void visit(VertexId v);
    bool visited(VertexId v) const { return visits_.get(v) > 0; }
    std::uint32_t visitCount(VertexId v) const { return visits_.get(v); }
    /// Distinct vertices visited so far.
    std::uint64_t visitedCount() const { return visitedCount_; }
    /// Forgets visits and the visited tree but keeps every edge's status: what a new query on the
    /// same graph starts from (the world is static, so open and closed edges stay true).
    void forgetVisits();

    /// Calls @p fn(u, v, status) once per edge whose status is known (u < v).
    template <class Fn>
    void forEachKnownEdge(Fn&& fn) const {
        for (const auto& [key, status] : edges_) fn(key.first, key.second, status);
    }
    std::uint64_t knownEdgeCount() const { return edges_.size(); }
    /// A shortest path from @p from to @p to through edges known open (breadth-first over them),
    /// both ends included; empty when the known-open edges do not connect them.
    std::vector<VertexId> shortestOpenPath(VertexId from, VertexId to) const;

    // --- the visited tree of P-DFS / DFS (chronological back-stepping)
    /// Starts a new tree rooted at @p root, forgetting the old one.
    void resetTree(VertexId root);
    /// True when @p v belongs to the current tree (is "visited" for P-DFS marking).
    bool inTree(VertexId v) const { return treeSource_.get(v) != kNoVertex; }
    /// @p v enters the tree from @p from (its source neighbour) and becomes the top of the trunk.
    void treeEnter(VertexId v, VertexId from);
    /// Pops the top of the trunk (a chronological back-step); @return the new top.
    VertexId treeBackstep();
    VertexId source(VertexId v) const { return treeSource_.get(v); }
    const std::vector<VertexId>& trunk() const { return trunk_; }

  private:
    struct PairHash {
        std::size_t operator()(const std::pair<VertexId, VertexId>& p) const {
            return std::hash<std::uint64_t>()(p.first * 0x9E3779B97F4A7C15ULL ^ p.second);
        }
    };
    const Graph& graph_;
    std::unordered_map<std::pair<VertexId, VertexId>, EdgeStatus, PairHash> edges_;
    std::uint64_t closedCount_ = 0;
    VertexMap<std::uint32_t> visits_;
    std::uint64_t visitedCount_ = 0;
    VertexMap<VertexId> treeSource_;  // kNoVertex = not in tree; the root is its own source
    std::vector<VertexId> trunk_;
    std::vector<VertexId> treeMembers_;  // to forget a tree without sweeping a dense map
};

}  // namespace sensorplan
