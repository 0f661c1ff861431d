#pragma once
/// @file What the robot has learnt: edge status, visits and the P-DFS visited tree (ch. 5.2, 5.5).
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/graph/GridGeometry.h"
#include "sensorplan/graph/GridGraph.h"  // (not needed here; kept for the files that rely on it)
#include "sensorplan/search/IdVector.h"
#include "sensorplan/search/VertexMap.h"

namespace sensorplan {

/// Status of an edge (thesis ch. 5.2): unknown (never tried), open (traversed), closed (failed).
enum class EdgeStatus : std::uint8_t { Unknown, Open, Closed };

/// The robot's knowledge of a graph, kept apart from its topology so the same agents run on any
/// Graph. Besides edge status and visit counts it holds the P-DFS visited tree: each tree vertex's
/// source neighbour and the chronological trunk (root ... current; the chain of sources down
/// from the current vertex, stored only when some vertex entered from off the trunk). The tree can be forgotten
/// (fig. 7-21) while visit counts and closed edges are kept.
///
/// Storage: one 12-byte record per touched vertex in a VertexMap (dense on small graphs, hashed on
/// implicit lattices), 4 bytes on a grid (GridRecord): its visit count, its tree source as a
/// direction, and the status of its edges as 2 bits per direction, a direction being the index of the neighbour in
/// graph().neighbors(u) order (fixed per vertex, ShuffledGraph's permutation included). An edge's
/// status is kept on both endpoints, so liveNeighbors(v) reads one record. Directions from
/// kMaxDirections on (graphs of higher degree: a JointLattice of more than 8 joints) and pairs
/// that are not neighbours keep their status in an overflow hash map instead: slower, still exact.
class Knowledge {
  public:
    /// Directions per vertex whose edge status lives in the vertex's record.
    static constexpr std::size_t kMaxDirections = 16;

    explicit Knowledge(const Graph& graph);
    /// With @p directed, every edge u-v has two statuses, one per direction of travel: setEdge(u,
    /// v, ...) and edge(u, v) name the direction u -> v only, kept in u's record (a motion that
    /// succeeds one way may fail the other: a car that drives forward only, DubinsStateSpace).
    /// liveNeighbors(v) then lists the w with v -> w not closed, forEachLiveInNeighbor(w) the v
    /// with v -> w not closed, and forEachKnownEdge() reports every known direction. Undirected
    /// (the default) is the thesis's knowledge, and stays byte for byte what it was.
    Knowledge(const Graph& graph, bool directed);

    const Graph& graph() const { return graph_; }
    bool directed() const { return directed_; }

    EdgeStatus edge(VertexId u, VertexId v) const;
    void setEdge(VertexId u, VertexId v, EdgeStatus status);
    bool closed(VertexId u, VertexId v) const { return edge(u, v) == EdgeStatus::Closed; }
    std::uint64_t closedEdgeCount() const { return closedCount_; }

    /// Neighbours of @p v over edges that are not closed (thesis: "neighbour"), in graph order.
    void liveNeighbors(VertexId v, std::vector<VertexId>& out) const;
    /// Calls @p fn(w) for every neighbour liveNeighbors(v, ...) lists, in the same order. On a
    /// graph with a gridGeometry() (GridGraph: the suite's and the CLI's grids) through
    /// GridGeometry::forEachNeighbor and the record's edge bits, inline, with no virtual call and no
    /// list; on any other graph through liveNeighbors() into @p buffer (scratch space, not to be
    /// touched by @p fn). Why: the breadth-first sweeps of ScratchMarker and of CheckedMarker's
    /// reference visit every vertex per recomputation, and listing neighbours was most of their time.
    template <class Fn>
    void forEachLiveNeighbor(VertexId v, std::vector<VertexId>& buffer, Fn&& fn) const {
        if (grid_ == nullptr) {
            liveNeighbors(v, buffer);
            for (VertexId w : buffer) fn(w);
            return;
        }
        // Direction d of the record is the d-th neighbour listed; closed when its 2-bit field
        // holds EdgeStatus::Closed.
        const std::uint32_t edges =
            closedCount_ == 0 || !mayHaveEdges(v) ? 0 : gridRecords_.get(v) & GridRecord::kEdges;
        unsigned field = 0;
        grid_->forEachNeighbor(v, [&](VertexId w) {
            if (((edges >> field) & 3u) != static_cast<std::uint32_t>(EdgeStatus::Closed)) fn(w);
            field += 2;
        });
    }

    /// Calls @p fn(u) for every neighbour u of @p w whose edge u -> w is not closed: the vertices
    /// a mark of @p w propagates to (a marker's sweep from the goals). Undirected knowledge: the
    /// same as forEachLiveNeighbor(); directed: each u's own record (a look-up per neighbour).
    template <class Fn>
    void forEachLiveInNeighbor(VertexId w, std::vector<VertexId>& buffer, Fn&& fn) const {
        if (!directed_) {
            forEachLiveNeighbor(w, buffer, std::forward<Fn>(fn));
            return;
        }
        graph_.neighbors(w, buffer);
        for (VertexId u : buffer)
            if (closedCount_ == 0 || edge(u, w) != EdgeStatus::Closed) fn(u);
    }

    /// Records that the robot occupies @p v (again).
    void visit(VertexId v);
    bool visited(VertexId v) const { return load(v).visits > 0; }
    std::uint32_t visitCount(VertexId v) const { return load(v).visits; }
    /// Distinct vertices visited so far.
    std::uint64_t visitedCount() const { return visitedCount_; }
    /// Forgets visits and the visited tree but keeps every edge's status: what a new query on the
    /// same graph starts from (the world is static, so open and closed edges stay true).
    void forgetVisits();

    /// Calls @p fn(u, v, status) once per edge whose status is known, with u < v (directed
    /// knowledge: once per known direction u -> v, u either end). Order: by the
    /// record of u in storage order (vertex id order on a dense graph, table order on a hashed
    /// one), then by direction in graph().neighbors(u) order; then the overflow edges. The order is
    /// deterministic for a given sequence of operations, not sorted.
    template <class Fn>
    void forEachKnownEdge(Fn&& fn) const {
        forEachKnownEdgeImpl(std::function<void(VertexId, VertexId, EdgeStatus)>(std::forward<Fn>(fn)));
    }
    std::uint64_t knownEdgeCount() const { return knownCount_; }
    /// A shortest path from @p from to @p to through edges known open (breadth-first over them),
    /// both ends included; empty when the known-open edges do not connect them.
    std::vector<VertexId> shortestOpenPath(VertexId from, VertexId to) const;

    // --- the visited tree of P-DFS / DFS (chronological back-stepping)
    /// Starts a new tree rooted at @p root, forgetting the old one.
    void resetTree(VertexId root);
    /// True when @p v belongs to the current tree (is "visited" for P-DFS marking).
    bool inTree(VertexId v) const { return load(v).tree != kNotInTree; }
    /// @p v enters the tree from @p from (its source neighbour, or @p v itself for a root) and
    /// becomes the top of the trunk.
    /// @throws std::invalid_argument when @p from is neither @p v nor a neighbour of @p v
    void treeEnter(VertexId v, VertexId from);
    /// Pops the top of the trunk (a chronological back-step); @return the new top.
    VertexId treeBackstep();
    /// The source of @p v in the tree (@p v itself for the root), kNoVertex outside the tree.
    VertexId source(VertexId v) const;
    /// Entries of the trunk (root ... top); 0 before the first resetTree().
    std::size_t trunkSize() const { return trunkSize_; }
    /// The top of the trunk (the last vertex entered and not stepped back from). @pre trunkSize() > 0
    VertexId trunkTop() const { return trunkTop_; }
    /// Trunk entry @p i - 1, given that entry @p i is @p at (a walk down the trunk from its top
    /// costs a record read per entry). @pre 0 < i < trunkSize() and @p at is entry @p i
    VertexId trunkBelow(std::size_t i, VertexId at) const { return trunkChained_ ? source(at) : trunk_[i - 1]; }
    /// The whole trunk, root first (a copy: for tests and checks).
    std::vector<VertexId> trunkCopy() const;

    /// Bytes held by the knowledge: the record table, the overflow map (estimated per node), the
    /// trunk and the list of tree members.
    std::size_t bytes() const;

  private:
    /// All zero = an untouched vertex (VertexMap stores it for free).
    struct Record {
        std::uint32_t visits = 0;
        std::uint32_t edges = 0;  // 2 bits per direction: EdgeStatus
        std::uint32_t tree = 0;   // kNotInTree, kTreeRoot, or kTreeRoot + 1 + direction of the source
    };
    static constexpr std::uint32_t kNotInTree = 0;
    static constexpr std::uint32_t kTreeRoot = 1;

    /// A grid's Record in 32 bits (degree 4: 8 bits of edges, a tree field of 0..5): edges in bits
    /// 0-7, tree in 8-10, visits in 11-31; a count past kMaxVisits is kept in visitOverflow_.
    /// Why: 12 bytes per cell were the largest table of a coverage run at 4096^2.
    struct GridRecord {
        static constexpr std::uint32_t kEdges = 0xFFu;
        static constexpr unsigned kTreeShift = 8;
        static constexpr unsigned kVisitShift = 11;
        static constexpr std::uint32_t kMaxVisits = (std::uint32_t{1} << (32 - kVisitShift)) - 1;
    };
    Record load(VertexId v) const {
        if (grid_ == nullptr) return recordWritten(v) ? records_.get(v) : Record{};
        const std::uint32_t g = gridRecords_.get(v);
        Record r;
        r.edges = g & GridRecord::kEdges;
        r.tree = (g >> GridRecord::kTreeShift) & 7u;
        r.visits = g >> GridRecord::kVisitShift;
        if (r.visits == GridRecord::kMaxVisits) r.visits = visitOverflow_.at(v);
        return r;
    }
    void store(VertexId v, const Record& r);
    /// Calls @p fn(v, record) for every stored record (VertexMap::forEach order).
    void forEachRecord(const std::function<void(VertexId, const Record&)>& fn) const;

    struct PairHash {
        std::size_t operator()(const std::pair<VertexId, VertexId>& p) const {
            return std::hash<std::uint64_t>()(p.first * 0x9E3779B97F4A7C15ULL ^ p.second);
        }
    };

    void forEachKnownEdgeImpl(const std::function<void(VertexId, VertexId, EdgeStatus)>& fn) const;
    /// Writes @p status into @p u's record at every direction below kMaxDirections that leads to
    /// @p v. @return whether there was one.
    bool setSide(VertexId u, VertexId v, EdgeStatus status);
    /// edge(u, v) for a v that u's record does not hold (not among u's first kMaxDirections
    /// neighbours): v's record or the overflow map, without listing u's neighbours.
    EdgeStatus edgePastRecord(VertexId u, VertexId v) const;
    void forgetTree();
    /// Grids only: false when no vertex of @p v's block of kEdgeBlock ids has ever had an edge
    /// status written, so its record need not be read (records read as zero there).
    bool mayHaveEdges(VertexId v) const {
        return (edgeBlocks_[static_cast<std::size_t>(v / kEdgeBlock / 64)] >> (v / kEdgeBlock % 64)) & 1u;
    }
    static constexpr std::uint64_t kEdgeBlock = 64;
    /// A dense record table (not a grid): false when no record of @p v's block of kRecordBlock ids
    /// has ever been stored, so the table need not be read (it reads as zero there).
    bool recordWritten(VertexId v) const {
        if (recordBlocks_.empty()) return true;
        const std::uint64_t b = v / kRecordBlock;
        return (recordBlocks_[static_cast<std::size_t>(b / 64)] >> (b % 64)) & 1u;
    }
    static constexpr std::uint64_t kRecordBlock = 256;  // 3 KiB of records: about a page

    const Graph& graph_;
    bool directed_ = false;               // per-direction status (see the constructor)
    const GridGeometry* grid_ = nullptr;  // graph_.gridGeometry() (forEachLiveNeighbor's inline path)
    // Grids: bit b set once a vertex with id in [kEdgeBlock b, kEdgeBlock (b + 1)) has had an edge
    // status written. Why: reading the record of every vertex a marker's wavefront reaches faulted
    // in the whole record table (12 bytes per cell; on this project's virtual machines a first
    // touch costs about 1 ms per MiB, 16% of OSP focused's plan time at 1024^2), where the known
    // edges lie along the robot's path only.
    std::vector<std::uint64_t> edgeBlocks_;
    // A dense record table (not a grid): bit b set once a record with id in [kRecordBlock b,
    // kRecordBlock (b + 1)) has been stored. Why: a marker reads the record of every neighbour it
    // expands, and each first read of a page never written maps it (a fault, about 10 us here):
    // on an SE2 lattice of 55,488 ids OSP's solve read records on 60 pages and wrote them on 19.
    std::vector<std::uint64_t> recordBlocks_;
    VertexMap<Record> records_;                                  // not a grid (empty on one)
    VertexMap<std::uint32_t> gridRecords_;                       // a grid (empty elsewhere): GridRecord
    std::unordered_map<VertexId, std::uint32_t> visitOverflow_;  // a grid: counts past kMaxVisits
    std::unordered_map<std::pair<VertexId, VertexId>, EdgeStatus, PairHash> overflow_;  // (u < v; directed: u -> v)
    std::uint64_t closedCount_ = 0;
    std::uint64_t knownCount_ = 0;
    std::uint64_t visitedCount_ = 0;
    bool oneSided_ = false;  // some edge is kept in one endpoint's record only (degree > kMaxDirections)
    // The trunk. While every vertex has entered the tree from the top of the trunk (as the agents
    // do), entry k - 1 is the source of entry k, so the top and the size are the whole of it
    // (trunkChained_, trunk_ empty); a vertex entering from elsewhere writes the chain out into
    // trunk_, kept from then until the tree is forgotten. Why: P-DFS's trunk on an open map is
    // the whole map, 4 bytes per cell (of 19.5 for cover-pdfs at 4096^2, issue 25).
    bool trunkChained_ = true;
    VertexId trunkTop_ = kNoVertex;
    std::size_t trunkSize_ = 0;
    IdVector trunk_;
    /// Back to an empty trunk (the tree is forgotten).
    void clearTrunk();
    // To forget a tree without sweeping every record, while it is short against the record table
    // (a list of a whole coverage tree cost 8 bytes per cell): past that, treeSwept_ and a sweep.
    IdVector treeMembers_;
    bool treeSwept_ = false;
};

}  // namespace sensorplan
