// JointLattice: implicit mixed-radix ids, clamping at bounds, wrapping on continuous joints.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/cspace/TaskGrid.h"
#include "sensorplan/kinematics/PlanarArm.h"
#include "sensorplan/search/GoalSet.h"

namespace sensorplan {
namespace {

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

// Joint 0 bounded [0, 1] in 3 steps (0, 0.5, 1), joint 1 bounded [-2, 1] in 4 steps:
// id = i0 + 3 i1.
GTEST_TEST(JointLattice, BoundedJointsClamp) {
    const JointLattice l({JointLimits::bounded(0.0, 1.0), JointLimits::bounded(-2.0, 1.0)}, {3, 4});
    EXPECT_EQ(l.idBound(), 12u);
    EXPECT_EQ(l.vertexCount(), 12u);
    std::vector<VertexId> n;
    l.neighbors(l.id({1, 1}), n);  // interior: +0, -0, +1, -1
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({2, 1}), l.id({0, 1}), l.id({1, 2}), l.id({1, 0})}));
    l.neighbors(l.id({0, 0}), n);  // corner: only the + neighbours
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({1, 0}), l.id({0, 1})}));
    l.neighbors(l.id({2, 3}), n);  // opposite corner: only the - neighbours
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({1, 3}), l.id({2, 2})}));
    EXPECT_EQ(l.id({2, 3}), 11u);
    EXPECT_DOUBLE_EQ(l.value(0, 1), 0.5);
    EXPECT_DOUBLE_EQ(l.value(1, 3), 1.0);
    EXPECT_DOUBLE_EQ(l.spacing(1), 1.0);
    const Eigen::VectorXd q = l.configuration(l.id({2, 1}));
    EXPECT_DOUBLE_EQ(q[0], 1.0);
    EXPECT_DOUBLE_EQ(q[1], -1.0);
    EXPECT_EQ(l.describe(l.id({2, 1})), "[2, 1]");
}

// A continuous joint of 4 steps from lo = 0: values 0, pi/2, pi, 3pi/2 (2 pi is not repeated);
// index 3 and index 0 are neighbours.
GTEST_TEST(JointLattice, ContinuousJointsWrap) {
    const JointLattice l({JointLimits::unlimited(0.0), JointLimits::bounded(0.0, 1.0)}, {4, 2});
    EXPECT_NEAR(l.value(0, 3), 3 * kPi / 2, 1e-15);
    std::vector<VertexId> n;
    l.neighbors(l.id({3, 0}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({0, 0}), l.id({2, 0}), l.id({3, 1})}));
    l.neighbors(l.id({0, 1}), n);
    EXPECT_EQ(n, (std::vector<VertexId>{l.id({1, 1}), l.id({3, 1}), l.id({0, 0})}));
    // The wrap edge is a short motion.
    const Eigen::VectorXd d = jointDifference(l.limits(), l.configuration(l.id({3, 0})), l.configuration(l.id({0, 0})));
    EXPECT_NEAR(d[0], kPi / 2, 1e-12);
    // Two steps on a continuous joint: +1 and -1 are the same vertex, listed once.
    const JointLattice two({JointLimits::unlimited()}, {2});
    two.neighbors(0, n);
    EXPECT_EQ(n, (std::vector<VertexId>{1}));
    two.neighbors(1, n);
    EXPECT_EQ(n, (std::vector<VertexId>{0}));
}

// Every vertex of a mixed lattice: neighbours are symmetric, distinct, one lattice step away;
// ids, indices, configurations and nearest() round-trip.
GTEST_TEST(JointLattice, SymmetryAndRoundTrips) {
    const JointLattice l({JointLimits::unlimited(), JointLimits::bounded(-1.0, 2.0), JointLimits::unlimited(1.0),
                          JointLimits::bounded(0.0, 0.3)},
                         {5, 3, 2, 4});
    std::vector<VertexId> all, n, m;
    l.vertices(all);
    ASSERT_EQ(all.size(), 120u);
    for (VertexId v : all) {
        EXPECT_EQ(l.id(l.indices(v)), v);
        EXPECT_EQ(l.nearest(l.configuration(v)), v);
        l.neighbors(v, n);
        EXPECT_EQ(std::set<VertexId>(n.begin(), n.end()).size(), n.size());
        for (VertexId w : n) {
            ASSERT_TRUE(l.isVertex(w));
            l.neighbors(w, m);
            EXPECT_NE(std::find(m.begin(), m.end(), v), m.end()) << l.describe(v) << " " << l.describe(w);
            const Eigen::VectorXd d = jointDifference(l.limits(), l.configuration(v), l.configuration(w));
            int moved = 0;
            for (int j = 0; j < l.dof(); ++j)
                if (std::abs(d[j]) > 1e-12) {
                    ++moved;
                    EXPECT_NEAR(std::abs(d[j]), l.spacing(j), 1e-12);
                }
            EXPECT_EQ(moved, 1);
        }
        // 2 (wrapping, 5 steps) + 1 or 2 + 1 (wrapping, 2 steps) + 1 or 2
        EXPECT_GE(n.size(), 5u);
        EXPECT_LE(n.size(), 7u);
    }
}

GTEST_TEST(JointLattice, NearestClampsAndWraps) {
    const JointLattice l({JointLimits::bounded(0.0, 1.0), JointLimits::unlimited(0.0)}, {11, 8});
    EXPECT_EQ(l.indices(l.nearest(Eigen::Vector2d(5.0, 0.0))), (std::vector<int>{10, 0}));
    EXPECT_EQ(l.indices(l.nearest(Eigen::Vector2d(-5.0, 0.0))), (std::vector<int>{0, 0}));
    EXPECT_EQ(l.indices(l.nearest(Eigen::Vector2d(0.26, -0.01))), (std::vector<int>{3, 0}));
    EXPECT_EQ(l.indices(l.nearest(Eigen::Vector2d(0.0, kTwoPi - 0.01))), (std::vector<int>{0, 0}));
    EXPECT_EQ(l.indices(l.nearest(Eigen::Vector2d(0.0, -kPi / 4 + 0.1))), (std::vector<int>{0, 7}));
    EXPECT_EQ(l.indices(l.nearest(Eigen::Vector2d(0.0, 5 * kTwoPi + kPi / 2))), (std::vector<int>{0, 2}));
    EXPECT_THROW(l.nearest(Eigen::Vector3d::Zero()), std::invalid_argument);
    EXPECT_THROW(l.nearest(Eigen::Vector2d(std::nan(""), 0.0)), std::invalid_argument);
    EXPECT_THROW(l.id({11, 0}), std::invalid_argument);
    EXPECT_THROW(l.id({0}), std::invalid_argument);
}

// A 6-DOF lattice of 32 steps per joint has 2^30 ids: built without per-vertex storage, not
// enumerable, and answers neighbours of any vertex.
GTEST_TEST(JointLattice, SixDofLatticeIsImplicit) {
    std::vector<JointLimits> limits(6, JointLimits::bounded(-kPi, kPi));
    limits[5] = JointLimits::unlimited();
    const JointLattice l(limits, 32);
    EXPECT_EQ(l.idBound(), std::uint64_t{1} << 30);
    EXPECT_FALSE(l.vertexCount().has_value());
    std::vector<VertexId> out;
    EXPECT_THROW(l.vertices(out), std::logic_error);
    const std::vector<int> idx{31, 0, 5, 17, 31, 31};
    const VertexId v = l.id(idx);
    EXPECT_EQ(v, 31u + 32u * (0 + 32u * (5 + 32u * (17 + 32u * (31 + 32u * 31)))));
    EXPECT_EQ(l.indices(v), idx);
    l.neighbors(v, out);
    const std::uint64_t s1 = 32, s2 = s1 * 32, s3 = s2 * 32, s4 = s3 * 32, s5 = s4 * 32;
    // joint 0 at its top: only -; joint 1 at its bottom: only +; joints 2, 3 both; joint 4 at its
    // top: only -; joint 5 continuous at 31: + wraps to 0, - to 30.
    EXPECT_EQ(out, (std::vector<VertexId>{v - 1, v + s1, v + s2, v - s2, v + s3, v - s3, v - s4, v - 31 * s5, v - s5}));
    EXPECT_TRUE(l.isVertex(v));
    EXPECT_FALSE(l.isVertex(l.idBound()));
}

GTEST_TEST(JointLattice, TooLargeThrows) {
    const std::string m = messageOf([] { JointLattice(std::vector<JointLimits>(7, JointLimits::unlimited()), 1024); });
    EXPECT_NE(m.find("lattice too large"), std::string::npos) << m;
    EXPECT_NE(m.find("1024 x 1024"), std::string::npos) << m;
    // 4^31 = 2^62 is refused, 4^30 = 2^60 accepted (and not enumerable).
    EXPECT_THROW(JointLattice(std::vector<JointLimits>(31, JointLimits::unlimited()), 4), std::invalid_argument);
    const JointLattice big(std::vector<JointLimits>(30, JointLimits::unlimited()), 4);
    EXPECT_EQ(big.idBound(), std::uint64_t{1} << 60);
    EXPECT_FALSE(big.vertexCount().has_value());
}

GTEST_TEST(JointLattice, BadParametersThrowWithValue) {
    EXPECT_NE(messageOf([] { JointLattice({JointLimits::unlimited()}, {1}); }).find("steps is 1"), std::string::npos);
    const std::string m = messageOf([] {
        JointLattice({JointLimits::unlimited(), JointLimits::bounded(0.5, -0.5)}, {4, 4});
    });
    EXPECT_NE(m.find("joint 1"), std::string::npos) << m;
    EXPECT_NE(m.find("0.5"), std::string::npos) << m;
    EXPECT_THROW(JointLattice({JointLimits::bounded(0.5, 0.5)}, {3}), std::invalid_argument);
    EXPECT_THROW(JointLattice({JointLimits::bounded(std::nan(""), 1.0)}, {3}), std::invalid_argument);
    EXPECT_THROW(JointLattice({JointLimits::unlimited()}, std::vector<int>{3, 3}), std::invalid_argument);
    EXPECT_THROW(JointLattice({}, std::vector<int>{}), std::invalid_argument);
}

// Goal groups through a task map: a 2-link arm's lattice (links 1, 1; 24 x 24 steps, both joints
// continuous) mapped by FK onto a 4 x 4 grid over [-2.02, 2.02]^2 (the reach, 2, lies inside).
GTEST_TEST(JointLattice, TaskGroupsFromForwardKinematics) {
    const PlanarArm arm({1.0, 1.0});
    const TaskGrid grid(4, 4, Eigen::Vector2d(-2.02, -2.02), 1.01);
    const JointLattice l(arm.limits(), 24);
    const JointLattice::TaskMap map = [&](const Eigen::VectorXd& q) { return grid.cellOf(arm.endEffector(q)); };
    const std::optional<TaskGroups> task = l.taskGroups(map, grid.cellCount());
    ASSERT_TRUE(task);
    const std::vector<std::vector<VertexId>>& groups = task->groups();
    std::size_t members = 0, nonEmpty = 0;
    for (std::size_t c = 0; c < groups.size(); ++c) {
        for (VertexId v : groups[c]) EXPECT_EQ(grid.cellOf(arm.endEffector(l.configuration(v))), c);
        members += groups[c].size();
        nonEmpty += !groups[c].empty();
    }
    EXPECT_EQ(members, 24u * 24u);  // every pose lands within reach 2, inside the grid
    EXPECT_EQ(task->mappedCellCount(), nonEmpty);
    EXPECT_EQ(GoalSet::fromGroups(groups).groupCount(), nonEmpty);
    for (VertexId v = 0; v < l.idBound(); ++v)
        EXPECT_EQ(task->cellOf(v), grid.cellOf(arm.endEffector(l.configuration(v))));
    EXPECT_FALSE(l.taskGroups(map, grid.cellCount(), [] { return true; }));
    EXPECT_THROW(JointLattice(std::vector<JointLimits>(6, JointLimits::unlimited()), 32).taskGroups(map, 16),
                 std::logic_error);
}

}  // namespace
}  // namespace sensorplan

namespace sensorplan {
namespace {

/// Breadth-first edge distances from @p from over the whole (enumerable) lattice.
std::vector<std::uint64_t> bfsDistances(const Graph& g, VertexId from) {
    std::vector<std::uint64_t> d(static_cast<std::size_t>(g.idBound()), ~std::uint64_t{0});
    std::vector<VertexId> queue{from}, nbrs;
    d[from] = 0;
    for (std::size_t i = 0; i < queue.size(); ++i) {
        g.neighbors(queue[i], nbrs);
        for (VertexId w : nbrs)
            if (d[w] == ~std::uint64_t{0}) {
                d[w] = d[queue[i]] + 1;
                queue.push_back(w);
            }
    }
    return d;
}

// The focused markers' heuristic: exactly the edge distance on a full lattice (so admissible and
// consistent), the short way round on continuous joints, including the 2-step continuous joint
// whose two neighbours coincide.
TEST(JointLatticeDistance, LowerBoundIsTheEdgeDistance) {
    const JointLattice lattice({JointLimits::bounded(-1.0, 1.0), JointLimits::unlimited(), JointLimits::unlimited()},
                               std::vector<int>{4, 5, 2});
    for (VertexId a = 0; a < lattice.idBound(); ++a) {
        const auto d = bfsDistances(lattice, a);
        for (VertexId b = 0; b < lattice.idBound(); ++b)
            ASSERT_EQ(lattice.distanceLowerBound(a, b), d[b]) << lattice.describe(a) << " to " << lattice.describe(b);
    }
}

}  // namespace
}  // namespace sensorplan

namespace sensorplan {
namespace {

// Setup: a 3-joint lattice of 64^3 = 262,144 vertices and a task map by the first two joints'
// signs (4 cells, some vertices in none); taskGroups on 1, 2 and 3 threads; then a stop asked at
// once, and a map that throws on one vertex. Expect the same groups in the same order every time;
// std::nullopt when stopped; the map's exception out of the call.
GTEST_TEST(JointLatticeTaskGroups, TheSameGroupsOnEveryThreadCount) {
    const JointLattice g(std::vector<JointLimits>(3, JointLimits::bounded(-1, 1)), 64);
    const auto map = [](const Eigen::VectorXd& q) -> std::optional<std::size_t> {
        if (std::abs(q[2]) < 0.1) return std::nullopt;
        return (q[0] > 0 ? 1u : 0u) + (q[1] > 0 ? 2u : 0u);
    };
    const auto serial = g.taskGroups(map, 4);
    ASSERT_TRUE(serial.has_value());
    std::size_t grouped = 0;
    for (const auto& group : serial->groups()) grouped += group.size();
    EXPECT_GT(grouped, 0u);
    EXPECT_LT(grouped, g.idBound());
    for (unsigned threads : {2u, 3u}) {
        const auto parallel = g.taskGroups(map, 4, {}, threads);
        ASSERT_TRUE(parallel.has_value());
        EXPECT_EQ(parallel->groups(), serial->groups()) << threads << " threads";
    }
    EXPECT_FALSE(g.taskGroups(
                      map, 4, [] { return true; }, 2)
                     .has_value());
    const auto throwing = [&](const Eigen::VectorXd& q) -> std::optional<std::size_t> {
        if (q[0] > 0.9 && q[1] > 0.9 && q[2] > 0.9) throw std::runtime_error("map failed");
        return map(q);
    };
    EXPECT_THROW(g.taskGroups(throwing, 4, {}, 2), std::runtime_error);
}

}  // namespace
}  // namespace sensorplan

namespace sensorplan {
namespace {

// Setup: symmetric limits [-1, 1] on 4 steps (spacing 2/3, no value at 0), a continuous joint, a
// joint whose anchor lies outside its limits. Expect anchoring at 0 to give 3 values -2/3, 0, 2/3
// (the spacing kept, the value past the limits dropped), the continuous circle to start at the
// anchor, the out-of-limits joint left as it was, and the anchor to be a vertex.
GTEST_TEST(AnchoredLattice, PutsTheAnchorOnAVertexKeepingTheSpacing) {
    const std::vector<JointLimits> limits = {JointLimits::bounded(-1, 1), JointLimits::unlimited(),
                                             JointLimits::bounded(0, 3)};
    const Eigen::Vector3d q(0.0, 0.4, 5.0);
    const JointLattice plain(limits, {4, 8, 4});
    const JointLattice l = anchoredLattice(limits, {4, 8, 4}, q);
    EXPECT_EQ(l.steps(), (std::vector<int>{3, 8, 4}));
    EXPECT_NEAR(l.value(0, 0), -2.0 / 3.0, 1e-12);
    EXPECT_NEAR(l.value(0, 1), 0.0, 1e-12);
    EXPECT_NEAR(l.value(0, 2), 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(l.spacing(0), plain.spacing(0), 1e-12);
    EXPECT_DOUBLE_EQ(l.value(1, 0), 0.4);
    EXPECT_DOUBLE_EQ(l.value(2, 0), 0.0);  // the anchor 5 is outside [0, 3]: unchanged
    EXPECT_DOUBLE_EQ(l.value(2, 3), 3.0);
    const Eigen::VectorXd v = l.configuration(l.nearest(Eigen::Vector3d(0.0, 0.4, 3.0)));
    EXPECT_NEAR(v[0], 0.0, 1e-12);
    EXPECT_NEAR(v[1], 0.4, 1e-12);
    EXPECT_THROW(anchoredLattice(limits, {4, 8, 4}, Eigen::Vector2d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace sensorplan
