// Knowledge keeps edge status as bits per vertex and direction: random operation sequences are
// compared step by step with a plain reference (a std::map of edges, maps of visits and tree
// sources) on grids, shuffled neighbour orders and joint lattices (continuous joints of 2 and 3
// steps, dense and hashed ids, and a degree above what the bits hold).
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/graph/ShuffledGraph.h"
#include "sensorplan/search/Knowledge.h"

namespace sensorplan {
namespace {

using Edge = std::pair<VertexId, VertexId>;
Edge key(VertexId u, VertexId v) {
    return {std::min(u, v), std::max(u, v)};
}

/// What Knowledge must behave like.
struct Reference {
    std::map<Edge, EdgeStatus> edges;
    std::map<VertexId, std::uint32_t> visits;
    std::map<VertexId, VertexId> source;
    std::vector<VertexId> trunk;

    EdgeStatus edge(VertexId u, VertexId v) const {
        const auto it = edges.find(key(u, v));
        return it == edges.end() ? EdgeStatus::Unknown : it->second;
    }
    void setEdge(VertexId u, VertexId v, EdgeStatus s) {
        if (s == EdgeStatus::Unknown)
            edges.erase(key(u, v));
        else
            edges[key(u, v)] = s;
    }
    std::uint64_t closedCount() const {
        std::uint64_t n = 0;
        for (const auto& [e, s] : edges) n += s == EdgeStatus::Closed;
        return n;
    }
};

/// Checks everything Knowledge says about @p probes and the edge set as a whole.
void expectAgrees(const Knowledge& k, const Reference& ref, const std::vector<VertexId>& probes, bool allEdges) {
    const Graph& g = k.graph();
    ASSERT_EQ(k.closedEdgeCount(), ref.closedCount());
    ASSERT_EQ(k.knownEdgeCount(), ref.edges.size());
    ASSERT_EQ(k.visitedCount(), ref.visits.size());
    ASSERT_EQ(k.trunkCopy(), ref.trunk);
    if (!ref.trunk.empty()) {
        ASSERT_EQ(k.trunkTop(), ref.trunk.back());
    }
    std::vector<VertexId> nbrs, live, want;
    for (VertexId v : probes) {
        g.neighbors(v, nbrs);
        want.clear();
        for (VertexId w : nbrs) {
            ASSERT_EQ(k.edge(v, w), ref.edge(v, w)) << g.describe(v) << " - " << g.describe(w);
            ASSERT_EQ(k.edge(w, v), ref.edge(v, w));
            if (ref.edge(v, w) != EdgeStatus::Closed) want.push_back(w);
        }
        k.liveNeighbors(v, live);
        ASSERT_EQ(live, want) << "live neighbours of " << g.describe(v);
        const auto vi = ref.visits.find(v);
        ASSERT_EQ(k.visitCount(v), vi == ref.visits.end() ? 0u : vi->second);
        ASSERT_EQ(k.visited(v), vi != ref.visits.end());
        const auto si = ref.source.find(v);
        ASSERT_EQ(k.inTree(v), si != ref.source.end());
        ASSERT_EQ(k.source(v), si == ref.source.end() ? kNoVertex : si->second);
    }
    if (!allEdges) return;
    std::map<Edge, EdgeStatus> seen;
    k.forEachKnownEdge([&](VertexId u, VertexId v, EdgeStatus s) {
        ASSERT_LT(u, v);
        ASSERT_TRUE(seen.emplace(Edge{u, v}, s).second) << "edge reported twice: " << u << " - " << v;
    });
    ASSERT_EQ(seen, ref.edges);
}

/// Random sequences of setEdge (mostly between neighbours, some between arbitrary vertices),
/// visit, treeEnter, treeBackstep, resetTree and forgetVisits along a random walk, checked after
/// every operation against the reference.
void randomOperations(const Graph& g, VertexId start, std::uint64_t seed, int operations) {
    Knowledge k(g);
    Reference ref;
    std::mt19937_64 rng(seed);
    std::vector<VertexId> nbrs, probes{start};
    VertexId at = start;
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    auto resetTree = [&](VertexId root) {
        k.resetTree(root);
        ref.source.clear();
        ref.source[root] = root;
        ref.trunk = {root};
    };
    resetTree(start);
    for (int op = 0; op < operations; ++op) {
        g.neighbors(at, nbrs);
        const std::size_t what = pick(100);
        if (what < 55 && !nbrs.empty()) {
            const VertexId w = nbrs[pick(nbrs.size())];
            const std::size_t s = pick(10);
            const EdgeStatus status = s < 5 ? EdgeStatus::Open : s < 9 ? EdgeStatus::Closed : EdgeStatus::Unknown;
            if (pick(2))
                k.setEdge(at, w, status);
            else
                k.setEdge(w, at, status);
            ref.setEdge(at, w, status);
            probes.push_back(w);
        } else if (what < 58) {
            // Not necessarily neighbours: such pairs have no direction and must still be kept.
            const VertexId w = probes[pick(probes.size())];
            if (w == at) continue;
            const EdgeStatus status = pick(2) ? EdgeStatus::Open : EdgeStatus::Closed;
            k.setEdge(at, w, status);
            ref.setEdge(at, w, status);
        } else if (what < 88 && !nbrs.empty()) {
            // A move: visit the neighbour, and let it enter the tree when it is not in it yet.
            const VertexId w = nbrs[pick(nbrs.size())];
            k.visit(w);
            ++ref.visits[w];
            if (!ref.source.count(w)) {
                k.treeEnter(w, at);
                ref.source[w] = at;
                ref.trunk.push_back(w);
            } else {
                EXPECT_THROW(k.treeEnter(w, at), std::logic_error);
            }
            at = w;
            probes.push_back(w);
        } else if (what < 94 && ref.trunk.size() > 1) {
            ref.trunk.pop_back();
            ASSERT_EQ(k.treeBackstep(), ref.trunk.back());
            at = ref.trunk.back();
        } else if (what < 97) {
            resetTree(at);
        } else {
            k.forgetVisits();
            ref.visits.clear();
            ref.source.clear();
            ref.trunk.clear();
            resetTree(at);
        }
        if (probes.size() > 64) probes.erase(probes.begin(), probes.begin() + 32);
        // The touched vertices near the walk are probed after every operation, the whole edge set
        // (forEachKnownEdge) after one in 32 and at the end.
        ASSERT_NO_FATAL_FAILURE(
            expectAgrees(k, ref, {probes.end() - std::min<std::size_t>(8, probes.size()), probes.end()}, op % 32 == 0));
    }
    ASSERT_NO_FATAL_FAILURE(expectAgrees(k, ref, probes, true));
    EXPECT_GT(k.bytes(), 0u);
}

GTEST_TEST(Knowledge, AgreesWithAReferenceOnAGrid) {
    GridGraph g(12, 9);
    randomOperations(g, g.id(5, 4), 1, 3000);
}

GTEST_TEST(Knowledge, AgreesWithAReferenceOnAGridOfManyEdgeBlocks) {
    // Rows of 130 ids: every vertical edge joins two of the 64-id blocks whose records a grid
    // reads only once some edge status was written there (forEachLiveNeighbor's filter).
    GridGraph g(130, 70);
    randomOperations(g, g.id(64, 35), 3, 3000);
}

GTEST_TEST(Knowledge, AgreesWithAReferenceUnderAShuffledNeighbourOrder) {
    // ShuffledGraph permutes each vertex's neighbours differently: the two ends of an edge see
    // it in different directions.
    auto base = std::make_shared<GridGraph>(10, 10);
    ShuffledGraph g(base, 42);
    randomOperations(g, base->id(3, 3), 2, 3000);
}

GTEST_TEST(Knowledge, AgreesWithAReferenceOnALatticeWithContinuousJointsOfTwoAndThreeSteps) {
    // Continuous joints of 2 steps list one neighbour (+1 and -1 are the same vertex), of 3 steps
    // two that are each other's -1 and +1; a bounded joint of 5 steps has ends with one neighbour.
    JointLattice g({JointLimits::unlimited(), JointLimits::unlimited(), JointLimits::bounded(-1.0, 1.0)}, {2, 3, 5});
    ASSERT_LE(g.idBound(), VertexMap<int>::kDenseLimit);
    randomOperations(g, 0, 3, 3000);
    ShuffledGraph shuffled(std::make_shared<JointLattice>(g), 7);
    randomOperations(shuffled, 7, 4, 2000);
}

GTEST_TEST(Knowledge, AgreesWithAReferenceOnAHugeLatticeStoredHashed) {
    // 2 x 3 x 64^4 ids (more than the dense limit): the records live in the hashed VertexMap.
    std::vector<JointLimits> limits(6, JointLimits::unlimited());
    limits[5] = JointLimits::bounded(-2.0, 2.0);
    JointLattice g(limits, {2, 3, 64, 64, 64, 64});
    ASSERT_GT(g.idBound(), VertexMap<int>::kDenseLimit);
    randomOperations(g, g.idBound() / 2 + 5, 5, 3000);
}

GTEST_TEST(Knowledge, DirectionsBeyondTheRecordFallBackToTheOverflowMap) {
    // 9 continuous joints of 3 steps: 18 neighbours per vertex, more than kMaxDirections; the
    // edges past direction 15 on an end are kept by the other end or in the overflow map.
    JointLattice g(std::vector<JointLimits>(9, JointLimits::unlimited()), 3);
    std::vector<VertexId> nbrs;
    g.neighbors(0, nbrs);
    ASSERT_GT(nbrs.size(), Knowledge::kMaxDirections);
    randomOperations(g, 0, 6, 3000);
    ShuffledGraph shuffled(std::make_shared<JointLattice>(g), 9);
    randomOperations(shuffled, 100, 7, 2000);
}

GTEST_TEST(Knowledge, TreeEnterFromAVertexThatIsNoNeighbourIsRefused) {
    GridGraph g(4, 4);
    Knowledge k(g);
    k.resetTree(g.id(0, 0));
    try {
        k.treeEnter(g.id(2, 2), g.id(0, 0));
        FAIL() << "treeEnter accepted a source that is not a neighbour";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(g.describe(g.id(0, 0))), std::string::npos) << e.what();
    }
    EXPECT_FALSE(k.inTree(g.id(2, 2)));
}

GTEST_TEST(Knowledge, EdgesSurviveForgettingVisitsAndBytesGrowWithTouchedVerticesOnly) {
    // A hashed lattice of 2^36 ids: the knowledge of a few hundred vertices takes a few kB.
    JointLattice g(std::vector<JointLimits>(6, JointLimits::unlimited()), 64);
    Knowledge k(g);
    const std::size_t empty = k.bytes();
    std::vector<VertexId> nbrs;
    VertexId at = 12345;
    for (int i = 0; i < 500; ++i) {
        g.neighbors(at, nbrs);
        k.setEdge(at, nbrs[0], EdgeStatus::Closed);
        k.setEdge(at, nbrs[1], EdgeStatus::Open);
        k.visit(at);
        at = nbrs[1];
    }
    const std::uint64_t closed = k.closedEdgeCount(), known = k.knownEdgeCount();
    EXPECT_GT(closed, 0u);
    EXPECT_LT(k.bytes() - empty, 200u * 1000);  // ~1000 records, a few tens of bytes each
    k.forgetVisits();
    EXPECT_EQ(k.visitedCount(), 0u);
    EXPECT_FALSE(k.visited(12345));
    EXPECT_EQ(k.closedEdgeCount(), closed);
    EXPECT_EQ(k.knownEdgeCount(), known);
    g.neighbors(12345, nbrs);
    EXPECT_EQ(k.edge(nbrs[0], 12345), EdgeStatus::Closed);
}

}  // namespace
}  // namespace sensorplan
