#include "sensorplan/search/Knowledge.h"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <string>

namespace sensorplan {
namespace {

/// Scratch neighbour lists for the const lookups (thread_local: a Knowledge may be read from
/// several threads, each with its own buffers).
std::vector<VertexId>& scratch(int which) {
    thread_local std::vector<VertexId> buffers[2];
    return buffers[which];
}

std::size_t firstIndex(const std::vector<VertexId>& nbrs, VertexId w) {
    for (std::size_t i = 0; i < nbrs.size(); ++i)
        if (nbrs[i] == w) return i;
    return nbrs.size();
}

EdgeStatus statusAt(std::uint32_t edges, std::size_t direction) {
    return static_cast<EdgeStatus>((edges >> (2 * direction)) & 3u);
}

constexpr std::uint32_t kClosedBits = 0xAAAAAAAAu;  // the high bit of every 2-bit field (Closed = 2)
static_assert(static_cast<unsigned>(EdgeStatus::Closed) == 2 && static_cast<unsigned>(EdgeStatus::Open) == 1,
              "the record's 2-bit edge fields hold EdgeStatus values");

}  // namespace

// A grid's ids, order and bound, declared by the graph itself (Graph::gridGeometry()).
Knowledge::Knowledge(const Graph& graph) : Knowledge(graph, false) {}

Knowledge::Knowledge(const Graph& graph, bool directed)
    : graph_(graph),
      directed_(directed),
      grid_(graph.gridGeometry()),
      records_(grid_ != nullptr ? VertexMap<Record>(0, Record{}) : VertexMap<Record>(graph, Record{})),
      gridRecords_(grid_ != nullptr ? VertexMap<std::uint32_t>(graph, 0) : VertexMap<std::uint32_t>(0, 0)) {
    if (grid_ != nullptr) {
        edgeBlocks_.assign(static_cast<std::size_t>(graph.idBound() / kEdgeBlock / 64 + 1), 0);
    } else if (records_.dense()) {
        recordBlocks_.assign(static_cast<std::size_t>(graph.idBound() / kRecordBlock / 64 + 1), 0);
    }
}

void Knowledge::store(VertexId v, const Record& r) {
    if (grid_ == nullptr) {
        if (!recordBlocks_.empty()) {
            const std::uint64_t b = v / kRecordBlock;
            recordBlocks_[static_cast<std::size_t>(b / 64)] |= std::uint64_t{1} << (b % 64);
        }
        records_.set(v, r);
        return;
    }
    std::uint32_t visits = r.visits;
    if (visits >= GridRecord::kMaxVisits) {
        visitOverflow_[v] = visits;
        visits = GridRecord::kMaxVisits;
    } else if (!visitOverflow_.empty()) {
        visitOverflow_.erase(v);
    }
    gridRecords_.set(v, r.edges | (r.tree << GridRecord::kTreeShift) | (visits << GridRecord::kVisitShift));
}

void Knowledge::forEachRecord(const std::function<void(VertexId, const Record&)>& fn) const {
    if (grid_ == nullptr)
        records_.forEach(fn);
    else
        gridRecords_.forEach([&](VertexId v, std::uint32_t) { fn(v, load(v)); });
}

EdgeStatus Knowledge::edge(VertexId u, VertexId v) const {
    const Record ru = load(u);
    if (ru.edges == 0 && !oneSided_ && overflow_.empty()) return EdgeStatus::Unknown;
    std::vector<VertexId>& nbrs = scratch(0);
    graph_.neighbors(u, nbrs);
    const std::size_t i = firstIndex(nbrs, v);
    if (i < nbrs.size() && i < kMaxDirections) return statusAt(ru.edges, i);  // u keeps every such edge
    return edgePastRecord(u, v);
}

EdgeStatus Knowledge::edgePastRecord(VertexId u, VertexId v) const {
    if (directed_) {  // u -> v past u's record
        const auto it = overflow_.find({u, v});
        return it == overflow_.end() ? EdgeStatus::Unknown : it->second;
    }
    if (oneSided_) {
        // v's record keeps the edge when u is among v's first directions; a v with no edge status
        // at all (most of them) need not list its neighbours to say so: had setEdge() found the
        // edge in v's directions, it kept it there and not in overflow_.
        const std::uint32_t vEdges = load(v).edges;
        if (vEdges != 0) {
            std::vector<VertexId>& nbrs = scratch(1);
            graph_.neighbors(v, nbrs);
            const std::size_t j = firstIndex(nbrs, u);
            if (j < nbrs.size() && j < kMaxDirections) return statusAt(vEdges, j);
        }
    }
    if (overflow_.empty()) return EdgeStatus::Unknown;
    const auto it = overflow_.find({std::min(u, v), std::max(u, v)});
    return it == overflow_.end() ? EdgeStatus::Unknown : it->second;
}

bool Knowledge::setSide(VertexId u, VertexId v, EdgeStatus status) {
    std::vector<VertexId>& nbrs = scratch(1);
    graph_.neighbors(u, nbrs);
    Record r = load(u);
    bool found = false;
    for (std::size_t i = 0; i < nbrs.size() && i < kMaxDirections; ++i)
        if (nbrs[i] == v) {
            r.edges = (r.edges & ~(3u << (2 * i))) | (static_cast<std::uint32_t>(status) << (2 * i));
            found = true;
        }
    if (found) {
        store(u, r);
        if (grid_ != nullptr)
            edgeBlocks_[static_cast<std::size_t>(u / kEdgeBlock / 64)] |= std::uint64_t{1} << (u / kEdgeBlock % 64);
    }
    return found;
}

void Knowledge::setEdge(VertexId u, VertexId v, EdgeStatus status) {
    const EdgeStatus old = edge(u, v);
    if (old == status) return;
    const bool atU = setSide(u, v, status);
    const bool atV = u == v || directed_ ? atU : setSide(v, u, status);  // directed: u -> v, in u's record
    if (!atU && !atV) {
        const std::pair<VertexId, VertexId> key =
            directed_ ? std::pair{u, v} : std::pair{std::min(u, v), std::max(u, v)};
        if (status == EdgeStatus::Unknown)
            overflow_.erase(key);
        else
            overflow_[key] = status;
    } else if (atU != atV) {
        oneSided_ = true;
    }
    if (old == EdgeStatus::Unknown) ++knownCount_;
    if (status == EdgeStatus::Unknown) --knownCount_;
    if (old == EdgeStatus::Closed) --closedCount_;
    if (status == EdgeStatus::Closed) ++closedCount_;
}

void Knowledge::liveNeighbors(VertexId v, std::vector<VertexId>& out) const {
    if (grid_ != nullptr) {  // a plain grid: the same list, without the virtual call and the filter pass
        out.clear();
        forEachLiveNeighbor(v, out, [&out](VertexId w) { out.push_back(w); });
        return;
    }
    graph_.neighbors(v, out);
    if (closedCount_ == 0) return;
    const std::uint32_t edges = load(v).edges;
    // Directions past the record's are looked up edge by edge (high-degree graphs only).
    const bool beyond = out.size() > kMaxDirections && (oneSided_ || !overflow_.empty());
    if ((edges & kClosedBits) == 0 && !beyond) return;
    // Past the record a direction's status is v's neighbour's record or the overflow map; v's own
    // record holds it only when the neighbour is listed again among the first directions. Decided
    // before the list is compacted (that overwrites the earlier entries), without listing v's
    // neighbours again as edge() would: on a 15-joint lattice that was a neighbour list per direction.
    thread_local std::vector<char> closedPast;
    if (beyond) {
        closedPast.assign(out.size() - kMaxDirections, 0);
        for (std::size_t i = kMaxDirections; i < out.size(); ++i) {
            const std::size_t first = firstIndex(out, out[i]);
            const EdgeStatus status = first < kMaxDirections ? statusAt(edges, first) : edgePastRecord(v, out[i]);
            closedPast[i - kMaxDirections] = status == EdgeStatus::Closed;
        }
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const bool isClosed = i < kMaxDirections ? statusAt(edges, i) == EdgeStatus::Closed
                                                 : beyond && closedPast[i - kMaxDirections] != 0;
        if (!isClosed) out[k++] = out[i];
    }
    out.resize(k);
}

void Knowledge::forEachKnownEdgeImpl(const std::function<void(VertexId, VertexId, EdgeStatus)>& fn) const {
    std::vector<VertexId> nbrs, other;
    forEachRecord([&](VertexId u, const Record& r) {
        if (r.edges == 0) return;
        graph_.neighbors(u, nbrs);
        for (std::size_t i = 0; i < nbrs.size() && i < kMaxDirections; ++i) {
            const EdgeStatus status = statusAt(r.edges, i);
            const VertexId w = nbrs[i];
            if (status == EdgeStatus::Unknown || w == u || firstIndex(nbrs, w) != i) continue;
            if (u < w || directed_) {
                fn(u, w, status);  // from the lower end, at its first direction to the other
            } else if (oneSided_) {
                // Reported here only when the lower end keeps no record of it.
                graph_.neighbors(w, other);
                const std::size_t j = firstIndex(other, u);
                if (j >= other.size() || j >= kMaxDirections) fn(w, u, status);
            }
        }
    });
    for (const auto& [key, status] : overflow_) fn(key.first, key.second, status);
}

void Knowledge::visit(VertexId v) {
    Record r = load(v);
    if (r.visits == 0) ++visitedCount_;
    ++r.visits;
    store(v, r);
}

void Knowledge::forgetTree() {
    if (treeSwept_) {
        if (grid_ == nullptr)
            records_.updateEach([](Record& r) { r.tree = kNotInTree; });
        else
            gridRecords_.updateEach([](std::uint32_t& g) { g &= ~(std::uint32_t{7} << GridRecord::kTreeShift); });
    } else {
        for (VertexId v : treeMembers_) {
            Record r = load(v);
            r.tree = kNotInTree;
            store(v, r);
        }
    }
    treeMembers_.clear();
    treeSwept_ = false;
    clearTrunk();
}

void Knowledge::forgetVisits() {
    // Nothing visited and no tree (a planner's first query hands over fresh knowledge): no sweep of
    // the record table, which on a dense one faulted in every page (9% of OSP's solve on an SE2
    // lattice of 55,000 ids, bench/se2_defaults).
    if (visitedCount_ == 0 && trunkSize_ == 0 && treeMembers_.empty() && !treeSwept_) return;
    records_.updateEach([](Record& r) {
        r.visits = 0;
        r.tree = kNotInTree;
    });
    gridRecords_.updateEach([](std::uint32_t& g) { g &= GridRecord::kEdges; });
    visitOverflow_.clear();
    visitedCount_ = 0;
    treeMembers_.clear();
    treeSwept_ = false;
    clearTrunk();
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
    forgetTree();
    treeEnter(root, root);
}

void Knowledge::treeEnter(VertexId v, VertexId from) {
    Record r = load(v);
    if (r.tree != kNotInTree) throw std::logic_error("Knowledge::treeEnter: vertex already in the tree");
    if (from == v) {
        r.tree = kTreeRoot;
    } else {
        std::vector<VertexId>& nbrs = scratch(0);
        graph_.neighbors(v, nbrs);
        const std::size_t i = firstIndex(nbrs, from);
        if (i == nbrs.size())
            throw std::invalid_argument("Knowledge::treeEnter: " + graph_.describe(from) + " is not a neighbour of " +
                                        graph_.describe(v));
        r.tree = kTreeRoot + 1 + static_cast<std::uint32_t>(i);
    }
    store(v, r);
    if (!treeSwept_) {
        // A sweep of the table costs a pass over its records; past 1/16 of them the list would cost more.
        const std::size_t tableRecords =
            grid_ != nullptr ? gridRecords_.bytes() / sizeof(std::uint32_t) : records_.bytes() / sizeof(Record);
        if (treeMembers_.size() >= 4096 && treeMembers_.size() > tableRecords / 16) {
            treeSwept_ = true;
            treeMembers_.clear();
        } else {
            treeMembers_.push_back(v);
        }
    }
    if (trunkChained_ && trunkSize_ > 0 && from != trunkTop_) {
        // Off the trunk: the chain of sources is no longer the trunk, so it is written out.
        std::vector<VertexId> chain = trunkCopy();
        for (VertexId w : chain) trunk_.push_back(w);
        trunkChained_ = false;
    }
    if (!trunkChained_) trunk_.push_back(v);
    trunkTop_ = v;
    ++trunkSize_;
}

VertexId Knowledge::treeBackstep() {
    if (trunkSize_ < 2) throw std::logic_error("Knowledge::treeBackstep: at the root");
    trunkTop_ = trunkBelow(trunkSize_ - 1, trunkTop_);
    if (!trunkChained_) trunk_.pop_back();
    --trunkSize_;
    return trunkTop_;
}

std::vector<VertexId> Knowledge::trunkCopy() const {
    std::vector<VertexId> out(trunkSize_);
    VertexId at = trunkTop_;
    for (std::size_t i = trunkSize_; i-- > 0;) {
        out[i] = at;
        if (i > 0) at = trunkBelow(i, at);
    }
    return out;
}

void Knowledge::clearTrunk() {
    trunk_.clear();
    trunkChained_ = true;
    trunkTop_ = kNoVertex;
    trunkSize_ = 0;
}

VertexId Knowledge::source(VertexId v) const {
    const std::uint32_t tree = load(v).tree;
    if (tree == kNotInTree) return kNoVertex;
    if (tree == kTreeRoot) return v;
    std::vector<VertexId>& nbrs = scratch(0);
    graph_.neighbors(v, nbrs);
    return nbrs[tree - kTreeRoot - 1];
}

std::size_t Knowledge::bytes() const {
    // An unordered_map node: next pointer, key, value and cached hash, rounded up by malloc.
    constexpr std::size_t kNodeBytes = 48;
    return records_.bytes() + gridRecords_.bytes() + (overflow_.size() + visitOverflow_.size()) * kNodeBytes +
           (overflow_.bucket_count() + visitOverflow_.bucket_count()) * sizeof(void*) + trunk_.bytes() +
           treeMembers_.bytes();
}

}  // namespace sensorplan
