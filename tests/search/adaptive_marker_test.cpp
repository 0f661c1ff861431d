// AdaptiveMarker (MarkingKind::Adaptive, the default): focused marking that hands over to the
// wavefront once a query settles most of what it has touched. Its answers must equal a full BFS's
// read for read before, across and after the switch; the switch must happen where the heuristic
// stops pruning (a goal walled in) and not where it prunes (an open grid); the marks it reports
// must keep counting across the switch; and the name table must know it.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/ScatteredView.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/detail/AdaptiveMarker.h"

namespace sensorplan {
namespace {

std::string show(const std::optional<MarkedNeighbor>& n) {
    return n ? "vertex " + std::to_string(n->vertex) + " mark " + std::to_string(n->mark) : std::string("none");
}

/// Whether makeMarker(MarkingKind::Adaptive, ...) makes a marker of type M.
template <class M>
bool makes(const Knowledge& knowledge, const GoalSet& goals, MarkPolicy policy, const MarkerTuning& rule = {}) {
    return dynamic_cast<M*>(makeMarker(MarkingKind::Adaptive, knowledge, goals, policy, rule).get()) != nullptr;
}

TEST(AdaptiveMarker, IsTheDefaultAndInTheNameTable) {
    EXPECT_EQ(kDefaultMarking, MarkingKind::Adaptive);
    EXPECT_EQ(SearchOptions{}.marking, kDefaultMarking);
    for (MarkingKind kind : kMarkingKinds) {
        EXPECT_EQ(parseMarkingKind(toString(kind)).value, kind);
        EXPECT_EQ(markingKindNamed(toString(kind)), kind);
    }
    EXPECT_EQ(parseMarkingKind("adaptive").value, MarkingKind::Adaptive);
    EXPECT_EQ(markingKindNames(), "incremental, scratch, focused or adaptive");
    EXPECT_FALSE(markingKindNamed("Adaptive").has_value());
    const Parsed<MarkingKind> typo = parseMarkingKind("adaptve");
    EXPECT_FALSE(typo.value.has_value());
    EXPECT_EQ(typo.reason, "unknown marking 'adaptve' (expected incremental, scratch, focused or adaptive)");
    // A graph of more than kWavefrontUpTo vertices gets the adaptive marker; a small one the
    // wavefront from the start, unless the fallback rule is set (as the tests below do).
    GridGraph large(100, 100), small(3, 3);
    ASSERT_GT(large.idBound(), AdaptiveMarker::kWavefrontUpTo);
    Knowledge kl(large), ks(small);
    GoalSet goals;
    goals.addGoal(0);
    EXPECT_TRUE(makes<AdaptiveMarker>(kl, goals, MarkPolicy::AllVertices));
    EXPECT_TRUE(makes<IncrementalMarker>(ks, goals, MarkPolicy::AllVertices));
    // A coverage problem (a goal group per cell) gets the wavefront too, under either policy on a
    // grid and under OSP's elsewhere; P-DFS coverage off a grid (a graph with no grid geometry,
    // as a lattice) starts focused.
    GoalSet cells;
    for (VertexId v = 0; v <= AdaptiveMarker::kWavefrontGroupsOver; ++v) cells.addGoal(v);
    const testing::ScatteredView offGrid(large);
    ASSERT_EQ(offGrid.gridGeometry(), nullptr);
    Knowledge ko(offGrid);
    EXPECT_TRUE(makes<IncrementalMarker>(kl, cells, MarkPolicy::AllVertices));
    EXPECT_TRUE(makes<IncrementalMarker>(kl, cells, MarkPolicy::UnvisitedOnly));
    EXPECT_TRUE(makes<IncrementalMarker>(ko, cells, MarkPolicy::AllVertices));
    EXPECT_TRUE(makes<AdaptiveMarker>(ko, cells, MarkPolicy::UnvisitedOnly));
    MarkerTuning rule;
    rule.adaptiveFallbackFloor = 8;
    EXPECT_TRUE(makes<AdaptiveMarker>(ks, goals, MarkPolicy::AllVertices, rule));
}

TEST(AdaptiveMarker, CoverageOffAGridIsTheWavefrontUnderOspAndHandsOverAtTheCoverFloorUnderPdfs) {
    // Coverage of few cells (ur5-wipe-table: 23 groups, fewer than kWavefrontGroupsOver) off a
    // grid: the wavefront from the start under OSP; under P-DFS the focused marker with the lower
    // floor of coverage. One group (a scene's goal) keeps the find-goal rule, and so does a grid
    // find-goal with a group per goal cell.
    GridGraph large(100, 100);
    const testing::ScatteredView offGrid(large);
    Knowledge kl(large), ko(offGrid);
    GoalSet cells, goal;
    cells.addGoal(0);
    cells.addGoal(1);
    goal.addGroup({0, 1});
    ASSERT_LE(cells.activeGroupCount(), AdaptiveMarker::kWavefrontGroupsOver);
    EXPECT_TRUE(AdaptiveMarker::isCoverage(offGrid, cells));
    EXPECT_FALSE(AdaptiveMarker::isCoverage(offGrid, goal));
    EXPECT_FALSE(AdaptiveMarker::isCoverage(large, cells));
    EXPECT_TRUE(makes<IncrementalMarker>(ko, cells, MarkPolicy::AllVertices));
    EXPECT_TRUE(makes<AdaptiveMarker>(ko, goal, MarkPolicy::AllVertices));
    EXPECT_TRUE(makes<AdaptiveMarker>(kl, cells, MarkPolicy::AllVertices));
    static_assert(AdaptiveMarker::kCoverFallbackFloor < AdaptiveMarker::kFallbackFloor);
    const auto floorOf = [](const Knowledge& k, const GoalSet& g) {
        const std::unique_ptr<Marker> m = makeMarker(MarkingKind::Adaptive, k, g, MarkPolicy::UnvisitedOnly);
        const auto* adaptive = dynamic_cast<const AdaptiveMarker*>(m.get());
        return adaptive ? adaptive->fallbackFloor() : 0;
    };
    EXPECT_EQ(floorOf(ko, cells), AdaptiveMarker::kCoverFallbackFloor);
    EXPECT_EQ(floorOf(ko, goal), AdaptiveMarker::kFallbackFloor);
    EXPECT_EQ(floorOf(kl, cells), AdaptiveMarker::kFallbackFloor);
    // setFallback's 0 keeps the floor the marker chose; a floor given replaces it.
    AdaptiveMarker cover(ko, cells, MarkPolicy::UnvisitedOnly);
    cover.setFallback(0, 5);
    EXPECT_EQ(cover.fallbackFloor(), AdaptiveMarker::kCoverFallbackFloor);
    cover.setFallback(7, 0);
    EXPECT_EQ(cover.fallbackFloor(), 7u);
}

/// A 24 x 24 grid whose goal is walled in, edge by edge, by a ring of closed edges around a 4 x 4
/// box: each closing raises the marks outside, and the last proves the goal unreachable from there.
struct WalledGoal {
    GridGraph grid{24, 24};
    Knowledge knowledge{grid};
    GoalSet goals;
    std::vector<std::pair<VertexId, VertexId>> ring;  // the edges around the goal's 4 x 4 box
    WalledGoal() {
        goals.addGoal(grid.id(20, 20));
        for (int x = 18; x < 22; ++x) {
            ring.push_back({grid.id(x, 17), grid.id(x, 18)});
            ring.push_back({grid.id(x, 21), grid.id(x, 22)});
        }
        for (int y = 18; y < 22; ++y) {
            ring.push_back({grid.id(17, y), grid.id(18, y)});
            ring.push_back({grid.id(21, y), grid.id(22, y)});
        }
    }
};

TEST(AdaptiveMarker, AnswersEqualAFullBfsAcrossTheSwitch) {
    WalledGoal w;
    AdaptiveMarker adaptive(w.knowledge, w.goals, MarkPolicy::AllVertices);
    adaptive.setFallback(8, 1);
    ScratchMarker scratch(w.knowledge, w.goals, MarkPolicy::AllVertices);
    std::vector<VertexId> everyone;
    w.grid.vertices(everyone);
    std::mt19937_64 rng(3);
    std::shuffle(everyone.begin(), everyone.end(), rng);
    const VertexId agent = w.grid.id(1, 1);
    bool switchedMidRing = false;
    for (std::size_t i = 0; i < w.ring.size(); ++i) {
        const auto [u, v] = w.ring[i];
        w.knowledge.setEdge(u, v, EdgeStatus::Closed);
        adaptive.onEdgeClosed(u, v);
        scratch.onEdgeClosed(u, v);
        ASSERT_EQ(show(adaptive.lowestNeighbor(agent)), show(scratch.lowestNeighbor(agent))) << "edge " << i;
        if (adaptive.fellBack() && i + 1 < w.ring.size()) switchedMidRing = true;
        for (std::size_t j = 0; j < everyone.size(); j += 7)
            ASSERT_EQ(show(adaptive.lowestNeighbor(everyone[j])), show(scratch.lowestNeighbor(everyone[j])))
                << "vertex " << everyone[j] << " after edge " << i;
    }
    // Walled in: the last query proves the agent's neighbours unmarkable by settling the box.
    EXPECT_FALSE(scratch.lowestNeighbor(agent).has_value());
    EXPECT_TRUE(adaptive.fellBack());
    EXPECT_TRUE(switchedMidRing) << "the switch should come while the answers still change";
    // After the switch the marker goes on answering (a reset, a retired goal) as the BFS does.
    adaptive.reset();
    scratch.reset();
    for (VertexId x : everyone) ASSERT_EQ(show(adaptive.lowestNeighbor(x)), show(scratch.lowestNeighbor(x)));
}

TEST(AdaptiveMarker, StaysFocusedWhereTheHeuristicPrunes) {
    // An open 200 x 200 grid, the goal in a corner, the agent in the other: one straight corridor
    // of expansions per query, far below the default floor.
    GridGraph grid(200, 200);
    GridSensor sensor(grid);
    GoalSet goals;
    goals.addGoal(grid.id(199, 199));
    SearchOptions o;
    o.marking = MarkingKind::Adaptive;
    const SearchResult adaptive = runOsp(grid, sensor, Problem::findGoal(grid.id(0, 0), goals), o);
    o.marking = MarkingKind::Focused;
    const SearchResult focused = runOsp(grid, sensor, Problem::findGoal(grid.id(0, 0), goals), o);
    ASSERT_TRUE(adaptive.reached);
    EXPECT_EQ(adaptive.trajectory, focused.trajectory);
    EXPECT_EQ(adaptive.marks, focused.marks);  // never switched: the focused marker's marks exactly
    o.marking = MarkingKind::Incremental;
    const SearchResult incremental = runOsp(grid, sensor, Problem::findGoal(grid.id(0, 0), goals), o);
    EXPECT_LT(adaptive.marks * 10, incremental.marks);
}

TEST(AdaptiveMarker, MarksKeepCountingAcrossTheSwitch) {
    // The walled goal as a run: OSP from the far corner with the ring unknown; with a low floor
    // the run switches, and its marks are the focused marker's up to then plus the wavefront's.
    GridGraph grid(24, 24);
    for (int x = 17; x <= 22; ++x) {
        grid.setBlocked(grid.id(x, 17));
        grid.setBlocked(grid.id(x, 22));
    }
    for (int y = 17; y <= 22; ++y) {
        grid.setBlocked(grid.id(17, y));
        grid.setBlocked(grid.id(22, y));
    }
    GoalSet goals;
    goals.addGoal(grid.id(20, 20));
    const Problem problem = Problem::findGoal(grid.id(1, 1), goals);
    SearchOptions o;
    o.checkMarks = true;
    o.logAttempts = true;
    std::vector<SearchResult> runs;
    for (MarkingKind kind :
         {MarkingKind::Scratch, MarkingKind::Focused, MarkingKind::Incremental, MarkingKind::Adaptive}) {
        GridSensor sensor(grid);
        o.marking = kind;
        o.adaptiveFallbackFloor = 16;
        o.adaptiveFallbackPerVertex = 1;
        runs.push_back(runOsp(grid, sensor, problem, o));
    }
    for (const SearchResult& r : runs) {
        EXPECT_TRUE(r.unreachable);
        EXPECT_EQ(r.trajectory, runs[0].trajectory);
        EXPECT_EQ(r.failedMoves, runs[0].failedMoves);
    }
    const SearchResult& adaptive = runs[3];
    EXPECT_NE(adaptive.marks, runs[1].marks) << "switched, so not the focused marker's count";
    EXPECT_GT(adaptive.marks, 0u);
}

TEST(AdaptiveMarker, StaysFocusedOnALatticeTooLargeForTheWavefront) {
    // Past kFocusedOnlyOver vertices (a 16-joint lattice of 8 values: 2^48 ids, no vertexCount())
    // the default is the focused marker for the whole run; at 2^28 (14 joints of 4 values, the
    // largest bundled arm scene's size) it is still the adaptive one, and a set fallback rule
    // (tests) gets the adaptive marker on either.
    const JointLattice huge(std::vector<JointLimits>(16, JointLimits{-1.0, 1.0, true}), 8);
    const JointLattice arm(std::vector<JointLimits>(14, JointLimits{-1.0, 1.0, false}), 4);
    ASSERT_FALSE(huge.vertexCount().has_value());
    ASSERT_EQ(huge.idBound(), std::uint64_t{1} << 48);
    ASSERT_EQ(arm.idBound(), std::uint64_t{1} << 28);
    EXPECT_TRUE(AdaptiveMarker::focusedOnly(huge));
    EXPECT_FALSE(AdaptiveMarker::focusedOnly(arm));
    Knowledge kh(huge), ka(arm);
    GoalSet goals;
    goals.addGoal(0);
    const std::unique_ptr<Marker> onHuge = makeMarker(MarkingKind::Adaptive, kh, goals, MarkPolicy::AllVertices);
    EXPECT_NE(dynamic_cast<FocusedMarker*>(onHuge.get()), nullptr);
    EXPECT_EQ(dynamic_cast<AdaptiveMarker*>(onHuge.get()), nullptr);
    EXPECT_TRUE(makes<AdaptiveMarker>(ka, goals, MarkPolicy::AllVertices));
    MarkerTuning rule;
    rule.adaptiveFallbackFloor = 1;
    EXPECT_TRUE(makes<AdaptiveMarker>(kh, goals, MarkPolicy::AllVertices, rule));
    // It answers: the vertex next to the goal is one step from it.
    std::vector<VertexId> nbrs;
    huge.neighbors(0, nbrs);
    ASSERT_FALSE(nbrs.empty());
    const std::optional<MarkedNeighbor> next = onHuge->lowestNeighbor(nbrs.front());
    ASSERT_TRUE(next.has_value());
    EXPECT_EQ(next->vertex, VertexId{0}) << show(next);
    EXPECT_EQ(next->mark, 0) << show(next);
}

TEST(AdaptiveMarker, SameRunsAsScratchOnLatticesWithAndWithoutTheSwitch) {
    // A 3-joint lattice (scattered ids: the stacked queue) with random closed edges, P-DFS and
    // OSP, cover and find-goal; fallback at the first query (floor and work per vertex 1) and at
    // the defaults (never, on a graph this small).
    const JointLattice lattice(std::vector<JointLimits>(3, JointLimits{-1.0, 1.0, false}), 9);
    std::mt19937_64 rng(11);
    std::bernoulli_distribution closed(0.2);
    std::vector<std::pair<VertexId, VertexId>> cut;
    std::vector<VertexId> nbrs;
    for (VertexId v = 0; v < lattice.idBound(); ++v) {
        lattice.neighbors(v, nbrs);
        for (VertexId w : nbrs)
            if (v < w && closed(rng)) cut.push_back({v, w});
    }
    struct CutSensor : Sensor {
        const std::vector<std::pair<VertexId, VertexId>>* cut;
        bool tryMove(VertexId from, VertexId to) override {
            for (const auto& [a, b] : *cut)
                if ((a == from && b == to) || (a == to && b == from)) return false;
            return true;
        }
    };
    for (Algorithm alg : {Algorithm::Osp, Algorithm::Pdfs}) {
        for (std::uint64_t floor : {std::uint64_t{1}, std::uint64_t{0}}) {
            GoalSet goals;
            goals.addGoal(lattice.idBound() - 1);
            for (const Problem& problem : {Problem::findGoal(0, goals), Problem::coverGoal(lattice, 0)}) {
                SearchOptions o;
                o.logAttempts = true;
                o.checkMarks = true;
                o.checkMarksOneIn = 7;
                o.adaptiveFallbackFloor = floor;
                o.adaptiveFallbackPerVertex = floor;
                CutSensor a, b;
                a.cut = b.cut = &cut;
                o.marking = MarkingKind::Scratch;
                const SearchResult scr = runSearch(alg, lattice, a, problem, o);
                o.marking = MarkingKind::Adaptive;
                const SearchResult ada = runSearch(alg, lattice, b, problem, o);
                ASSERT_EQ(ada.trajectory, scr.trajectory) << toString(alg) << " floor " << floor;
                ASSERT_EQ(ada.failedMoves, scr.failedMoves) << toString(alg) << " floor " << floor;
                ASSERT_EQ(ada.goalsReached, scr.goalsReached);
            }
        }
    }
}

}  // namespace
}  // namespace sensorplan
