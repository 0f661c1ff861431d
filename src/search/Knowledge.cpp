#include "sensorplan/search/Knowledge.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace sensorplan {

Knowledge::Knowledge(const Graph& graph)
    : graph_(graph), visits_(graph.idBound(), 0u), treeSource_(graph.idBound(), kNoVertex) {}

EdgeStatus Knowledge::edge(VertexId u, VertexId v) const {
    if (u > v) std::swap(u, v);
    auto it = edges_.find({u, v});
    return it == edges_.end() ? EdgeStatus::Unknown : it->second;
}

void Knowledge::setEdge(VertexId u, VertexId v, EdgeStatus status) {
    if (u > v) std::swap(u, v);
    EdgeStatus& s = edges_[{u, v}];
    if (s == EdgeStatus::Closed) --closedCount_;
    s = status;
    if (s == EdgeStatus::Closed) ++closedCount_;
}

void Knowledge::liveNeighbors(VertexId v, std::vector<VertexId>& out) const {
    graph_.neighbors(v, out);
    if (closedCount_ == 0) return;
    std::size_t k = 0;
    for (VertexId w : out)
        if (!closed(v, w)) out[k++] = w;
    out.resize(k);
}

void Knowledge::visit(VertexId v) {
    const std::uint32_t n = visits_.get(v);
    if (n == 0) ++visitedCount_;
    visits_.set(v, n + 1);
}

void Knowledge::forgetVisits() {
    visits_.clear();
    visitedCount_ = 0;
    for (VertexId v : treeMembers_) treeSource_.set(v, kNoVertex);
    treeMembers_.clear();
    trunk_.clear();
}

std::vector<VertexId> Knowledge::shortestOpenPath(VertexId from, VertexId to) const {
    std::unordered_map<VertexId, VertexId> parent{{from, from}};
    std::deque<VertexId> queue{from};
    std::vector<VertexId> nbrs;
    while (!queue.empty() && !parent.count(to)) {
        const VertexId v = queue.front();
        queue.pop_front();
        graph_.neighbors(v, nbrs);
        for (VertexId w : nbrs)
            if (!parent.count(w) && edge(v, w) == EdgeStatus::Open) {
                parent.emplace(w, v);
                queue.push_back(w);
            }
    }
    std::vector<VertexId> path;
    if (!parent.count(to)) return path;
    for (VertexId v = to; v != from; v = parent.at(v)) path.push_back(v);
    path.push_back(from);
    std::reverse(path.begin(), path.end());
    return path;
}

void Knowledge::resetTree(VertexId root) {
    for (VertexId v : treeMembers_) treeSource_.set(v, kNoVertex);
    treeMembers_.clear();
    trunk_.clear();
    treeEnter(root, root);
}

void Knowledge::treeEnter(VertexId v, VertexId from) {
    if (inTree(v)) throw std::logic_error("Knowledge::treeEnter: vertex already in the tree");
    treeSource_.set(v, from);
    treeMembers_.push_back(v);
    trunk_.push_back(v);
}

VertexId Knowledge::treeBackstep() {
    if (trunk_.size() < 2) throw std::logic_error("Knowledge::treeBackstep: at the root");
    trunk_.pop_back();
    return trunk_.back();
}

}  // namespace sensorplan
