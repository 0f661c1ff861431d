// P-DFS on directed knowledge (Knowledge(graph, true)): motions valid one way only, as a
// forward-only car's, so no tree edge can be driven back. It backs up to its trunk over edges
// verified in the direction travelled, or starts again at its root; every move it makes is one the
// sensor allowed that way, and its "unreachable" holds on the directed graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/GoalSet.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan {
namespace {

/// A 5 x 5 lattice whose motions go one way: +x anywhere, +y only in the column x = 0 (when
/// @p climb). Every motion tried is recorded.
class OneWaySensor final : public Sensor {
  public:
    OneWaySensor(const JointLattice& lattice, bool climb) : lattice_(lattice), climb_(climb) {}
    bool allowed(VertexId from, VertexId to) const {
        const std::vector<int> a = lattice_.indices(from), b = lattice_.indices(to);
        const int dx = b[0] - a[0], dy = b[1] - a[1];
        return (dx == 1 && dy == 0) || (climb_ && dx == 0 && dy == 1 && a[0] == 0);
    }
    bool tryMove(VertexId from, VertexId to) override {
        ++tries;
        return allowed(from, to);
    }
    int tries = 0;

  private:
    const JointLattice& lattice_;
    bool climb_;
};

/// The 5 x 5 lattice and its one-way sensor.
struct OneWay {
    explicit OneWay(bool climb) : sensor(lattice, climb) {}
    JointLattice lattice{{JointLimits{0, 4}, JointLimits{0, 4}}, 5};
    OneWaySensor sensor;
};

/// @p algorithm on @p problem, over directed knowledge of @p w's lattice.
SearchResult directedRun(Algorithm algorithm, OneWay& w, Problem problem) {
    Knowledge knowledge(w.lattice, true);
    SearchOptions options;
    options.knowledge = &knowledge;
    return runSearch(algorithm, w.lattice, w.sensor, std::move(problem), options);
}

/// P-DFS from (0, 0) to @p goal.
SearchResult directedPdfs(OneWay& w, VertexId goal) {
    GoalSet goals;
    goals.addGroup({goal});
    return directedRun(Algorithm::Pdfs, w, Problem::findGoal(w.lattice.id({0, 0}), goals));
}

/// Every move of @p r's trajectory is one @p sensor allows in the direction driven.
void expectDrivenOneWay(const OneWay& w, const SearchResult& r) {
    for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i)
        EXPECT_TRUE(w.sensor.allowed(r.trajectory[i], r.trajectory[i + 1]))
            << w.lattice.describe(r.trajectory[i]) << " -> " << w.lattice.describe(r.trajectory[i + 1]);
}

GTEST_TEST(DirectedPdfs, BacksUpWithoutSteppingBackAlongItsTree) {
    // From (0, 0) to (4, 4): the marks lead along y = 0 first, into dead ends none of whose tree
    // edges can be driven back; the one way is up the column x = 0, then along y = 4.
    OneWay w(true);
    const SearchResult r = directedPdfs(w, w.lattice.id({4, 4}));
    ASSERT_TRUE(r.reached);
    EXPECT_FALSE(r.unreachable);
    EXPECT_EQ(r.trajectory.front(), w.lattice.id({0, 0}));  // the last run from the root
    EXPECT_EQ(r.trajectory.back(), w.lattice.id({4, 4}));
    expectDrivenOneWay(w, r);
    EXPECT_GT(r.failedMoves, 0u);  // it did drive into the dead ends
}

GTEST_TEST(DirectedPdfs, UnreachableOnTheDirectedGraph) {
    // No climbing: (0, 4) cannot be reached from (0, 0) (every path needs +y). P-DFS ends, saying so.
    OneWay w(false);
    const SearchResult r = directedPdfs(w, w.lattice.id({0, 4}));
    EXPECT_FALSE(r.reached);
    EXPECT_TRUE(r.unreachable);
    EXPECT_FALSE(r.stopped);
    expectDrivenOneWay(w, r);
    // Each motion is tried once per direction at most: 5 x 5 vertices, at most 4 directions each.
    EXPECT_LE(w.sensor.tries, 5 * 5 * 4);
}

GTEST_TEST(DirectedPdfs, ForgettingCoverKeepsItsTrajectoryFromTheStart) {
    // Cover-goal, PDFS-FORGET: from (0, 0) up the column to the goal (0, 2), where it forgets its
    // tree (its root is now (0, 2)); the next goal, (3, 4), lies up the column too, but the marks
    // lead along y = 2 first, into dead ends it cannot drive back from. Expect the trajectory still
    // to start at (0, 0), every move allowed the way driven, both goals in it.
    OneWay w(true);
    const JointLattice& lattice = w.lattice;
    GoalSet groups;
    groups.addGroup({lattice.id({0, 2})});
    groups.addGroup({lattice.id({3, 4})});
    const SearchResult r = directedRun(Algorithm::PdfsForget, w, Problem::coverGoal(lattice.id({0, 0}), groups));
    EXPECT_EQ(r.goalsReached, 2u);
    EXPECT_FALSE(r.unreachable);
    ASSERT_FALSE(r.trajectory.empty());
    EXPECT_EQ(r.trajectory.front(), lattice.id({0, 0}));
    EXPECT_NE(std::find(r.trajectory.begin(), r.trajectory.end(), lattice.id({0, 2})), r.trajectory.end());
    EXPECT_EQ(r.trajectory.back(), lattice.id({3, 4}));
    expectDrivenOneWay(w, r);
    EXPECT_GT(r.failedMoves, 0u);  // it did drive into the dead ends
}

}  // namespace
}  // namespace sensorplan
