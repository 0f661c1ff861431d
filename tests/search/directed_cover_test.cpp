// Cover-goal on directed knowledge (Knowledge(graph, true)): motions valid one way only, as a
// forward-only car's. A covering path cannot start again, so an agent that drives into a vertex
// with no way on starts again at the start with what it learnt, cutting its path back to its last
// visit there; the goals it reached after that are no longer on the path. Checked here: every goal
// counted as reached is on the path, every move is allowed the way driven, and "unreachable" is
// claimed only when every goal the path misses is unreachable from the start on the directed graph
// (a breadth-first search over the sensor's one-way motions).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/GoalSet.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan {
namespace {

/// A one-way sensor on a lattice: @p allowed(from, to) says which motions are valid that way.
class OneWaySensor final : public Sensor {
  public:
    explicit OneWaySensor(std::function<bool(VertexId, VertexId)> allowed) : allowed_(std::move(allowed)) {}
    bool allowed(VertexId from, VertexId to) const { return allowed_(from, to); }
    bool tryMove(VertexId from, VertexId to) override { return allowed_(from, to); }

  private:
    std::function<bool(VertexId, VertexId)> allowed_;
};

const JointLattice& lattice5() {
    static const JointLattice lattice({JointLimits{0, 4}, JointLimits{0, 4}}, 5);
    return lattice;
}

/// +x anywhere; +y only in the column x = 0 and only below y = @p climbTo: rows above it cannot
/// be reached from (0, 0), and a car that leaves the column never comes back to a row below.
OneWaySensor climbingSensor(int climbTo) {
    return OneWaySensor([climbTo](VertexId from, VertexId to) {
        const std::vector<int> a = lattice5().indices(from), b = lattice5().indices(to);
        const int dx = b[0] - a[0], dy = b[1] - a[1];
        return (dx == 1 && dy == 0) || (dx == 0 && dy == 1 && a[0] == 0 && a[1] < climbTo);
    });
}

/// @p algorithm covering @p groups from @p start over directed knowledge.
SearchResult directedCover(Algorithm algorithm, Sensor& sensor, VertexId start, const GoalSet& groups) {
    Knowledge knowledge(lattice5(), true);
    SearchOptions options;
    options.knowledge = &knowledge;
    return runSearch(algorithm, lattice5(), sensor, Problem::coverGoal(start, groups), options);
}

/// The vertices reachable from @p start over the motions @p sensor allows, the way they go.
std::set<VertexId> reachable(const OneWaySensor& sensor, VertexId start) {
    std::vector<VertexId> queue{start}, around;
    std::set<VertexId> seen{start};
    for (std::size_t i = 0; i < queue.size(); ++i) {
        lattice5().neighbors(queue[i], around);
        for (VertexId w : around)
            if (sensor.allowed(queue[i], w) && seen.insert(w).second) queue.push_back(w);
    }
    return seen;
}

/// The checks every covering run must pass: the path starts at @p start, each move is allowed the
/// way driven, the goals counted as reached are the groups on the path, and a claim of
/// "unreachable" leaves no group off the path that the oracle reaches. @return whether the path
/// covers every group the oracle reaches.
bool expectHonestCover(const OneWaySensor& sensor, VertexId start, const GoalSet& groups, const SearchResult& r,
                       const std::string& who) {
    if (r.trajectory.empty()) {
        ADD_FAILURE() << who << ": no trajectory";
        return false;
    }
    EXPECT_EQ(r.trajectory.front(), start) << who;
    for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i)
        EXPECT_TRUE(sensor.allowed(r.trajectory[i], r.trajectory[i + 1]))
            << who << ": " << lattice5().describe(r.trajectory[i]) << " -> "
            << lattice5().describe(r.trajectory[i + 1]);
    std::set<std::size_t> onPath;
    for (VertexId v : r.trajectory)
        if (groups.groupOf(v) != GoalSet::npos && groups.groupOf(v) != groups.groupOf(start))
            onPath.insert(groups.groupOf(v));
    EXPECT_EQ(r.goalsReached, onPath.size()) << who << ": goals counted as reached that the path does not cover";
    bool all = true;
    for (VertexId v : reachable(sensor, start))
        if (groups.groupOf(v) != GoalSet::npos && groups.groupOf(v) != groups.groupOf(start) &&
            onPath.count(groups.groupOf(v)) == 0) {
            all = false;
            EXPECT_FALSE(r.unreachable) << who << ": claimed unreachable, but " << lattice5().describe(v)
                                        << " is reached from the start";
        }
    return all;
}

const char* const kAgents[] = {"osp", "pdfs", "pdfs-forget"};
Algorithm agentOf(const std::string& name) {
    return name == "osp" ? Algorithm::Osp : name == "pdfs" ? Algorithm::Pdfs : Algorithm::PdfsForget;
}

// Setup: climbing up to y = 2; goals (1, 0), (0, 2) and (4, 4), the last above the climb. The
// marks lead to (1, 0) first, whence the car can only go on along y = 0, into a dead end; it
// starts again at (0, 0), which it never came back to, so (1, 0) is off the path. No path covers
// both (1, 0) and (0, 2). Expect every agent's path to count only the goals it covers and, as one
// of those two is reachable but missed, no claim that what is left is unreachable.
GTEST_TEST(DirectedCover, GoalsReachedAfterTheLastVisitToTheStartAreNotClaimed) {
    const OneWaySensor sensor = climbingSensor(2);
    GoalSet groups;
    for (const auto& g : {std::vector<int>{1, 0}, std::vector<int>{0, 2}, std::vector<int>{4, 4}})
        groups.addGroup({lattice5().id(g)});
    const VertexId start = lattice5().id({0, 0});
    for (const char* name : kAgents) {
        OneWaySensor s = sensor;
        const SearchResult r = directedCover(agentOf(name), s, start, groups);
        expectHonestCover(sensor, start, groups, r, name);
        EXPECT_FALSE(r.unreachable) << name;
        EXPECT_EQ(r.goalsReached, 1u) << name;  // (1, 0) or (0, 2)
    }
}

// Setup: climbing all the way; goals (0, 2) and (3, 4), both on the one path up the column and
// along y = 4; the marks lead along y = 2 first, into dead ends. Expect each agent to cover both
// past the dead ends it drives into (OSP and PDFS-FORGET stopped at the first), nothing left.
GTEST_TEST(DirectedCover, CoversPastDeadEnds) {
    const OneWaySensor sensor = climbingSensor(4);
    GoalSet groups;
    for (const auto& g : {std::vector<int>{0, 2}, std::vector<int>{3, 4}}) groups.addGroup({lattice5().id(g)});
    const VertexId start = lattice5().id({0, 0});
    for (const char* name : kAgents) {
        OneWaySensor s = sensor;
        const SearchResult r = directedCover(agentOf(name), s, start, groups);
        expectHonestCover(sensor, start, groups, r, name);
        EXPECT_EQ(r.goalsReached, 2u) << name;
        EXPECT_FALSE(r.unreachable) << name;
    }
}

// Setup: 60 random one-way worlds on the 5 x 5 lattice (each direction of each edge valid with
// probability 0.7, seeded), every vertex a goal of its own, from (2, 2). Expect every agent's
// covering run to end and pass expectHonestCover(); the claims to be made where a path covers
// every vertex the oracle reaches and some are left (so that the proof is exercised too).
GTEST_TEST(DirectedCover, RandomOneWayWorldsClaimOnlyWhatTheOracleRefutesNot) {
    std::mt19937 rng(38);
    int claimsDue = 0;
    for (int world = 0; world < 60; ++world) {
        std::set<std::pair<VertexId, VertexId>> valid;
        std::vector<VertexId> all, around;
        lattice5().vertices(all);
        for (VertexId v : all) {
            lattice5().neighbors(v, around);
            for (VertexId w : around)
                if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.7) valid.insert({v, w});
        }
        const OneWaySensor sensor([valid](VertexId a, VertexId b) { return valid.count({a, b}) > 0; });
        GoalSet groups;
        for (VertexId v : all) groups.addGroup({v});
        const VertexId start = lattice5().id({2, 2});
        for (const char* name : kAgents) {
            OneWaySensor s = sensor;
            const SearchResult r = directedCover(agentOf(name), s, start, groups);
            const std::string who = std::string(name) + " world " + std::to_string(world);
            const bool everything = expectHonestCover(sensor, start, groups, r, who);
            const bool left = reachable(sensor, start).size() < all.size();
            if (everything && left) {
                EXPECT_TRUE(r.unreachable) << who << ": covered all it can reach, claimed nothing";
                ++claimsDue;
            }
        }
    }
    EXPECT_GT(claimsDue, 0);  // the worlds do leave vertices unreachable
}

}  // namespace
}  // namespace sensorplan
