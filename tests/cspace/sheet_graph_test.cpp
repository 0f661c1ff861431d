// TaskGrid and the thesis's IK-sheet graphs of 2- and 3-link planar arms (ch. 4.3-4.5).
// Expected counts are computed here independently from the task grid, the inequalities of
// eqs. 4.4 / 4.5 and the thesis's IK formulas, not through SheetGraph's own code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/cspace/TaskGrid.h"
#include "sensorplan/search/GoalSet.h"

namespace sensorplan {
namespace {

const double kLimit = 2 * kPi / 3;

// ---------------------------------------------------------------- TaskGrid

GTEST_TEST(TaskGrid, CentresAndCells) {
    const TaskGrid g(4, 3, Eigen::Vector2d(-1.0, 2.0), 0.5);
    EXPECT_EQ(g.cellCount(), 12u);
    EXPECT_EQ(g.index(3, 2), 11u);
    EXPECT_EQ(g.x(11), 3);
    EXPECT_EQ(g.y(11), 2);
    EXPECT_LT((g.center(g.index(0, 0)) - Eigen::Vector2d(-0.75, 2.25)).norm(), 1e-15);
    EXPECT_LT((g.center(3, 2) - Eigen::Vector2d(0.75, 3.25)).norm(), 1e-15);
    for (std::size_t c = 0; c < g.cellCount(); ++c) EXPECT_EQ(g.cellOf(g.center(c)), c);
    EXPECT_EQ(g.cellOf(Eigen::Vector2d(-1.0, 2.0)), 0u);            // lower-left corner belongs to cell 0
    EXPECT_FALSE(g.cellOf(Eigen::Vector2d(1.0, 2.5)).has_value());  // right edge is outside
    EXPECT_FALSE(g.cellOf(Eigen::Vector2d(0.0, 1.99)).has_value());
    EXPECT_FALSE(g.cellOf(Eigen::Vector2d(std::nan(""), 2.5)).has_value());
    const TaskGrid c = TaskGrid::centredOn(Eigen::Vector2d(1.0, 1.0), 20, 20, 1.0);
    EXPECT_LT((c.origin() - Eigen::Vector2d(-9.0, -9.0)).norm(), 1e-15);
}

GTEST_TEST(TaskGrid, NeighbourOrder) {
    const TaskGrid g(3, 3, Eigen::Vector2d::Zero(), 1.0);
    std::vector<std::size_t> n;
    g.neighbors(g.index(1, 1), n);
    EXPECT_EQ(n, (std::vector<std::size_t>{g.index(2, 1), g.index(1, 2), g.index(0, 1), g.index(1, 0)}));
    g.neighbors(g.index(0, 0), n);
    EXPECT_EQ(n, (std::vector<std::size_t>{g.index(1, 0), g.index(0, 1)}));
}

GTEST_TEST(TaskGrid, BadParametersThrowWithValue) {
    auto message = [](auto f) {
        try {
            f();
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message([] { TaskGrid(0, 3, Eigen::Vector2d::Zero(), 1.0); }).find("0 x 3"), std::string::npos);
    EXPECT_NE(message([] { TaskGrid(3, 3, Eigen::Vector2d::Zero(), -0.5); }).find("-0.5"), std::string::npos);
    EXPECT_NE(message([] { TaskGrid(3, 3, Eigen::Vector2d::Zero(), std::nan("")); }).find("nan"), std::string::npos);
    EXPECT_THROW(TaskGrid(100000, 100000, Eigen::Vector2d::Zero(), 1.0), std::invalid_argument);
    EXPECT_THROW(TaskGrid(3, 3, Eigen::Vector2d(INFINITY, 0.0), 1.0), std::invalid_argument);
}

// ---------------------------------------------------------------- independent reference

struct Reference {
    bool exists = false;
    Eigen::VectorXd q;
};

// Thesis eqs. 4.2-4.3 (with cos theta1 = ((a1 + a2 c2) x + a2 s2 y) / r^2) at a point relative to
// the base; limits as a symmetric bound per joint (infinity = continuous).
Reference twoLinkReference(double a1, double a2, double bound1, double bound2, const Eigen::Vector2d& g, Elbow elbow) {
    Reference out;
    const double r2 = g.squaredNorm();
    const double c2 = (r2 - a1 * a1 - a2 * a2) / (2 * a1 * a2);
    if (c2 < -1.0 || c2 > 1.0) return out;
    const double t2 = (elbow == Elbow::Up ? -1.0 : 1.0) * std::acos(c2);
    const double s1 = ((a1 + a2 * std::cos(t2)) * g.y() - a2 * std::sin(t2) * g.x()) / r2;
    const double k1 = ((a1 + a2 * std::cos(t2)) * g.x() + a2 * std::sin(t2) * g.y()) / r2;
    const double t1 = std::atan2(s1, k1);
    if (std::abs(t1) > bound1 || std::abs(t2) > bound2) return out;
    out.exists = true;
    out.q = Eigen::Vector2d(t1, t2);
    return out;
}

void expectWellFormed(const SheetGraph& g) {
    std::vector<VertexId> n, m;
    std::set<std::pair<VertexId, VertexId>> edges;
    for (VertexId v = 0; v < *g.vertexCount(); ++v) {
        g.neighbors(v, n);
        EXPECT_EQ(std::set<VertexId>(n.begin(), n.end()).size(), n.size()) << "duplicate neighbour of " << v;
        int stage = 0;  // 0 same sheet, 1 cross, 2 phi: the documented order
        for (VertexId w : n) {
            ASSERT_TRUE(g.isVertex(w));
            EXPECT_NE(w, v);
            g.neighbors(w, m);
            EXPECT_NE(std::find(m.begin(), m.end(), v), m.end()) << g.describe(v) << " -> " << g.describe(w);
            edges.insert({std::min(v, w), std::max(v, w)});
            int kind;
            if (g.sheet(w) == g.sheet(v)) {
                kind = 0;
                const int dx = std::abs(g.grid().x(g.cell(v)) - g.grid().x(g.cell(w)));
                const int dy = std::abs(g.grid().y(g.cell(v)) - g.grid().y(g.cell(w)));
                EXPECT_EQ(dx + dy, 1);
            } else if (g.phiIndex(w) == g.phiIndex(v)) {
                kind = 1;
                EXPECT_EQ(g.cell(w), g.cell(v));
                EXPECT_NE(g.elbow(w), g.elbow(v));
            } else {
                kind = 2;
                EXPECT_EQ(g.cell(w), g.cell(v));
                EXPECT_EQ(g.elbow(w), g.elbow(v));
                const int d = (g.phiIndex(w) - g.phiIndex(v) + g.phiCount()) % g.phiCount();
                EXPECT_TRUE(d == 1 || d == g.phiCount() - 1);
            }
            EXPECT_GE(kind, stage);
            stage = kind;
        }
    }
    EXPECT_EQ(edges.size(), g.edgeCount());
    EXPECT_EQ(g.edgeCount(), g.sheetEdgeCount() + g.crossEdgeCount() + g.phiEdgeCount());
}

void expectVerticesSolveIk(const SheetGraph& g) {
    for (VertexId v = 0; v < *g.vertexCount(); ++v) {
        const Eigen::VectorXd q = g.configuration(v);
        EXPECT_TRUE(g.arm().withinLimits(q)) << g.describe(v);
        EXPECT_LT((g.arm().endEffector(q) - g.point(v)).norm(), 1e-9) << g.describe(v);
        EXPECT_EQ(q[1] <= 0.0, g.elbow(v) == Elbow::Up);
        if (g.arm().dof() == 3) {
            EXPECT_NEAR(wrapAngle(q.sum() - g.phi(v)), 0.0, 1e-9);
        }
        EXPECT_EQ(g.vertexAt(g.cell(v), g.phiIndex(v), g.elbow(v)), v);
    }
}

// ---------------------------------------------------------------- two links

// The thesis's ch. 7.4.6 arm: links 5 and 5, joint limits [-2pi/3, 2pi/3], base in the centre
// of a 20 x 20 task grid (cell size 1). Vertices, same-sheet edges and eq. 4.4 cross edges are
// counted from the reference IK; with limits there are no eq. 4.5 edges.
GTEST_TEST(SheetGraph, TwoLinkThesisArmMatchesIndependentCounts) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 20, 20, 1.0);
    const PlanarArm arm({5.0, 5.0}, {JointLimits::bounded(-kLimit, kLimit), JointLimits::bounded(-kLimit, kLimit)});
    const SheetGraph g(grid, arm);
    std::uint64_t vertices = 0, cross = 0, sheet = 0;
    for (std::size_t c = 0; c < grid.cellCount(); ++c) {
        const Eigen::Vector2d p = grid.center(c);
        bool both = true;
        for (Elbow e : {Elbow::Up, Elbow::Down}) {
            const Reference ref = twoLinkReference(5, 5, kLimit, kLimit, p, e);
            both = both && ref.exists;
            vertices += ref.exists;
            const VertexId v = g.vertexAt(c, 0, e);
            ASSERT_EQ(v != kNoVertex, ref.exists) << grid.describe(c) << " " << toString(e);
            if (ref.exists) {
                EXPECT_LT((g.configuration(v) - ref.q).norm(), 1e-9);
            }
            // Same-sheet edges to the east and north neighbours (each pair once).
            for (auto [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
                const int nx = grid.x(c) + dx, ny = grid.y(c) + dy;
                if (!grid.inside(nx, ny)) continue;
                sheet += ref.exists && twoLinkReference(5, 5, kLimit, kLimit, grid.center(nx, ny), e).exists;
            }
        }
        const double r = p.norm();
        cross += both && r <= 10.0 && r >= 8.0;
    }
    EXPECT_EQ(*g.vertexCount(), vertices);
    EXPECT_EQ(g.crossEdgeCount(), cross);
    EXPECT_EQ(g.outerCrossEdgeCount(), cross);
    EXPECT_EQ(g.innerCrossEdgeCount(), 0u);
    EXPECT_FALSE(g.innerEdgesEnabled());
    EXPECT_EQ(g.sheetEdgeCount(), sheet);
    EXPECT_EQ(g.droppedEdgeCount(), 0u);
    EXPECT_GT(cross, 20u);
    EXPECT_EQ(g.sheetCount(), 2);
    ASSERT_NO_FATAL_FAILURE(expectWellFormed(g));
    expectVerticesSolveIk(g);
}

// Links 5 and 3, no joint limits, base off the grid's centre: both elbows exist for 2 <= r <= 8;
// eq. 4.4 holds for 6.4 <= r <= 8, eq. 4.5 for 2 <= r <= 3.
GTEST_TEST(SheetGraph, TwoLinkUnlimitedHasInnerEdges) {
    const Eigen::Vector2d base(0.3, -0.2);
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 18, 18, 1.0);
    const PlanarArm arm({5.0, 3.0}, {}, base);
    const SheetGraph g(grid, arm);
    std::uint64_t vertices = 0, outer = 0, inner = 0, sheet = 0;
    auto in = [&](const Eigen::Vector2d& p) {
        const double r = (p - base).norm();
        return r >= 2.0 && r <= 8.0;
    };
    for (std::size_t c = 0; c < grid.cellCount(); ++c) {
        const Eigen::Vector2d p = grid.center(c);
        const double r = (p - base).norm();
        vertices += in(p) ? 2 : 0;
        outer += in(p) && r >= 6.4;
        inner += in(p) && r <= 3.0;
        if (grid.x(c) + 1 < grid.width()) sheet += 2 * (in(p) && in(grid.center(grid.x(c) + 1, grid.y(c))));
        if (grid.y(c) + 1 < grid.height()) sheet += 2 * (in(p) && in(grid.center(grid.x(c), grid.y(c) + 1)));
    }
    EXPECT_EQ(*g.vertexCount(), vertices);
    EXPECT_TRUE(g.innerEdgesEnabled());
    EXPECT_EQ(g.outerCrossEdgeCount(), outer);
    EXPECT_EQ(g.innerCrossEdgeCount(), inner);
    EXPECT_EQ(g.crossEdgeCount(), outer + inner);
    EXPECT_GT(inner, 0u);
    // Continuous joints: no edge is dropped, and the sheet is continuous through theta1 = +-pi
    // because edge motions are wrapped -- some kept edge has a raw theta1 jump of nearly 2 pi.
    EXPECT_EQ(g.sheetEdgeCount(), sheet);
    EXPECT_EQ(g.droppedEdgeCount(), 0u);
    bool wrapEdge = false;
    std::vector<VertexId> n;
    for (VertexId v = 0; v < vertices; ++v) {
        g.neighbors(v, n);
        for (VertexId w : n) {
            if (g.sheet(w) != g.sheet(v)) continue;
            const Eigen::VectorXd d = jointDifference(arm.limits(), g.configuration(v), g.configuration(w));
            EXPECT_LT(d.cwiseAbs().maxCoeff(), kPi / 2) << g.describe(v) << " -> " << g.describe(w);
            wrapEdge = wrapEdge || std::abs(g.configuration(v)[0] - g.configuration(w)[0]) > kPi;
        }
    }
    EXPECT_TRUE(wrapEdge);
    ASSERT_NO_FATAL_FAILURE(expectWellFormed(g));
    expectVerticesSolveIk(g);
    // Never: the same graph without eq. 4.5 edges.
    SheetGraphOptions never;
    never.innerEdges = InnerCrossEdges::Never;
    EXPECT_EQ(SheetGraph(grid, arm, never).crossEdgeCount(), outer);
}

// Stops at -pi and pi (a full turn but not continuous): the jump of theta1 across the negative x
// axis cannot be travelled the short way, so those same-sheet edges are dropped -- the sheet is
// cut there -- and no kept edge moves a joint by more than pi.
GTEST_TEST(SheetGraph, TwoLinkBoundedFullTurnCutsTheSheet) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 18, 18, 1.0);
    const JointLimits stops = JointLimits::bounded(-kPi, kPi);
    const PlanarArm arm({5.0, 3.0}, {stops, stops});
    const SheetGraph g(grid, arm);
    const SheetGraph unlimited(grid, PlanarArm({5.0, 3.0}));
    EXPECT_EQ(*g.vertexCount(), *unlimited.vertexCount());
    EXPECT_GT(g.droppedEdgeCount(), 0u);
    EXPECT_EQ(g.sheetEdgeCount() + g.droppedEdgeCount(), unlimited.sheetEdgeCount());
    std::vector<VertexId> n;
    for (VertexId v = 0; v < *g.vertexCount(); ++v) {
        g.neighbors(v, n);
        for (VertexId w : n) {
            if (g.sheet(w) == g.sheet(v)) {
                EXPECT_LE((g.configuration(v) - g.configuration(w)).cwiseAbs().maxCoeff(), kPi);
            }
        }
    }
    ASSERT_NO_FATAL_FAILURE(expectWellFormed(g));
}

// ---------------------------------------------------------------- three links

// Links 4, 3, 2 with no limits on a 20 x 20 grid around the base: for phi_k = k pi/4 the wrist
// point G_k = P - 2 (cos phi_k, sin phi_k) must lie in 1 <= |G| <= 7 for both elbows to exist;
// eq. 4.4 on G: 5.6 <= |G| <= 7; eq. 4.5 on G: 1 <= |G| <= 1.5; phi edges join (k, e) and
// (k + 1 mod 8, e) where both exist.
GTEST_TEST(SheetGraph, ThreeLinkMatchesIndependentCounts) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 20, 20, 1.0);
    const PlanarArm arm({4.0, 3.0, 2.0});
    const SheetGraph g(grid, arm);
    ASSERT_EQ(g.sheetCount(), 16);
    auto wristRadius = [&](std::size_t c, int k) {
        const double phi = k * kPi / 4;
        return (grid.center(c) - 2.0 * Eigen::Vector2d(std::cos(phi), std::sin(phi))).norm();
    };
    auto in = [&](std::size_t c, int k) { return wristRadius(c, k) >= 1.0 && wristRadius(c, k) <= 7.0; };
    std::uint64_t vertices = 0, outer = 0, inner = 0, phiEdges = 0, sheet = 0;
    for (std::size_t c = 0; c < grid.cellCount(); ++c)
        for (int k = 0; k < 8; ++k) {
            const double rg = wristRadius(c, k);
            vertices += in(c, k) ? 2 : 0;
            outer += in(c, k) && rg >= 5.6;
            inner += in(c, k) && rg <= 1.5;
            phiEdges += 2 * (in(c, k) && in(c, (k + 1) % 8));
            if (grid.x(c) + 1 < grid.width()) sheet += 2 * (in(c, k) && in(c + 1, k));
            if (grid.y(c) + 1 < grid.height()) sheet += 2 * (in(c, k) && in(c + grid.width(), k));
            for (Elbow e : {Elbow::Up, Elbow::Down}) EXPECT_EQ(g.vertexAt(c, k, e) != kNoVertex, in(c, k));
        }
    EXPECT_EQ(*g.vertexCount(), vertices);
    EXPECT_EQ(g.outerCrossEdgeCount(), outer);
    EXPECT_EQ(g.innerCrossEdgeCount(), inner);
    EXPECT_EQ(g.crossEdgeCount(), outer + inner);  // the rings do not overlap for these links
    EXPECT_EQ(g.phiEdgeCount(), phiEdges);
    EXPECT_EQ(g.sheetEdgeCount(), sheet);
    EXPECT_EQ(g.droppedEdgeCount(), 0u);
    EXPECT_GT(inner, 0u);
    EXPECT_GT(outer, 0u);
    ASSERT_NO_FATAL_FAILURE(expectWellFormed(g));
    expectVerticesSolveIk(g);
}

// The same arm with limits [-2pi/3, 2pi/3] on links 1 and 2 and [-pi/2, pi/2] on link 3: each
// (cell, phi, elbow) vertex exists exactly when the reference IK on G gives angles inside them.
GTEST_TEST(SheetGraph, ThreeLinkLimitedVertices) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 20, 20, 1.0);
    const JointLimits l = JointLimits::bounded(-kLimit, kLimit);
    const PlanarArm arm({4.0, 3.0, 2.0}, {l, l, JointLimits::bounded(-kPi / 2, kPi / 2)});
    const SheetGraph g(grid, arm);
    std::uint64_t vertices = 0;
    for (std::size_t c = 0; c < grid.cellCount(); ++c)
        for (int k = 0; k < 8; ++k)
            for (Elbow e : {Elbow::Up, Elbow::Down}) {
                const double phi = k * kPi / 4;
                const Eigen::Vector2d gp = grid.center(c) - 2.0 * Eigen::Vector2d(std::cos(phi), std::sin(phi));
                const Reference ref = twoLinkReference(4, 3, kLimit, kLimit, gp, e);
                const bool exists = ref.exists && std::abs(wrapAngle(phi - ref.q.sum())) <= kPi / 2;
                vertices += exists;
                EXPECT_EQ(g.vertexAt(c, k, e) != kNoVertex, exists) << grid.describe(c) << " " << k;
            }
    EXPECT_EQ(*g.vertexCount(), vertices);
    EXPECT_FALSE(g.innerEdgesEnabled());
    EXPECT_EQ(g.innerCrossEdgeCount(), 0u);
    ASSERT_NO_FATAL_FAILURE(expectWellFormed(g));
    expectVerticesSolveIk(g);
}

GTEST_TEST(SheetGraph, FewPhiSamples) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 8, 8, 1.0);
    SheetGraphOptions two;
    two.phiSamples = 2;  // phi + 1 and phi - 1 are the same sheet: one phi neighbour
    const SheetGraph g(grid, PlanarArm({4.0, 3.0, 2.0}), two);
    EXPECT_EQ(g.sheetCount(), 4);
    ASSERT_NO_FATAL_FAILURE(expectWellFormed(g));
    SheetGraphOptions one;
    one.phiSamples = 1;
    EXPECT_EQ(SheetGraph(grid, PlanarArm({4.0, 3.0, 2.0}), one).phiEdgeCount(), 0u);
}

// ---------------------------------------------------------------- goals, snapping, describe

GTEST_TEST(SheetGraph, GoalGroupsByTaskCell) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 20, 20, 1.0);
    const SheetGraph g(grid, PlanarArm({4.0, 3.0, 2.0}));
    std::size_t covered = 0, members = 0;
    for (std::size_t c = 0; c < grid.cellCount(); ++c) {
        const std::vector<VertexId> group = g.group(c);
        for (VertexId v : group) EXPECT_EQ(g.cell(v), c);
        covered += !group.empty();
        members += group.size();
        EXPECT_LE(group.size(), 16u);
    }
    EXPECT_EQ(members, *g.vertexCount());
    GoalSet cover = GoalSet::fromGroups(g.taskGroups().groups());
    EXPECT_EQ(cover.groupCount(), covered);
    // A cell with all 16 solutions (r = |(3.5, 0.5)|, every G inside 1..7): reaching one
    // vertex retires the other 15.
    const std::size_t full = *grid.cellOf(Eigen::Vector2d(3.5, 0.5));
    ASSERT_EQ(g.group(full).size(), 16u);
    GoalSet find = GoalSet::fromGroups({g.group(full)});
    EXPECT_EQ(find.groupCount(), 1u);
    EXPECT_EQ(find.retire(g.group(full)[5]).size(), 16u);
    EXPECT_FALSE(find.anyActive());
    // The corner cell is out of reach (|(9.5, 9.5)| > 9): no group at all.
    EXPECT_TRUE(g.group(grid.index(19, 19)).empty());
    EXPECT_EQ(GoalSet::fromGroups({g.group(grid.index(19, 19))}).groupCount(), 0u);
    EXPECT_THROW(g.group(grid.cellCount()), std::out_of_range);
    EXPECT_THROW(g.taskGroups().group(grid.cellCount()), std::out_of_range);
}

GTEST_TEST(SheetGraph, NearestVertexSnapsConfigurations) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 20, 20, 1.0);
    const PlanarArm arm({5.0, 3.0});
    const SheetGraph g(grid, arm);
    for (VertexId v = 0; v < *g.vertexCount(); v += 7) {
        const VertexId n = g.nearest(g.configuration(v));
        EXPECT_NEAR(jointDistance(arm.limits(), g.configuration(n), g.configuration(v)), 0.0, 1e-12);
        // A configuration 2 pi away on continuous joints is the same pose.
        Eigen::VectorXd q = g.configuration(v);
        q[0] += kTwoPi;
        EXPECT_NEAR(jointDistance(arm.limits(), g.configuration(g.nearest(q)), g.configuration(v)), 0.0, 1e-12);
    }
    // A start pose between cells snaps to a vertex whose task point is close to its end effector.
    const Eigen::VectorXd start = Eigen::Vector2d(0.4, 0.9);
    const VertexId s = g.nearest(start);
    EXPECT_LT((g.point(s) - arm.endEffector(start)).norm(), 1.5);
    EXPECT_THROW(g.nearest(Eigen::Vector3d::Zero()), std::invalid_argument);
    EXPECT_THROW(g.nearest(Eigen::Vector2d(std::nan(""), 0.0)), std::invalid_argument);
}

GTEST_TEST(SheetGraph, DescribeAndEnumerate) {
    const TaskGrid grid = TaskGrid::centredOn(Eigen::Vector2d::Zero(), 20, 20, 1.0);
    const SheetGraph two(grid, PlanarArm({5.0, 3.0}));
    const VertexId v = two.vertexAt(grid.index(14, 10), 0, Elbow::Down);
    ASSERT_NE(v, kNoVertex);
    EXPECT_EQ(two.describe(v), "(14, 10) down");
    const SheetGraph three(grid, PlanarArm({4.0, 3.0, 2.0}));
    const VertexId w = three.vertexAt(grid.index(14, 10), 3, Elbow::Up);
    ASSERT_NE(w, kNoVertex);
    EXPECT_EQ(three.describe(w), "(14, 10) phi 3 up");
    std::vector<VertexId> all;
    three.vertices(all);
    ASSERT_EQ(all.size(), *three.vertexCount());
    EXPECT_EQ(three.idBound(), all.size());
    EXPECT_FALSE(three.isVertex(all.size()));
    // Ids are cell-major: cells never decrease along the ids.
    for (std::size_t i = 1; i < all.size(); ++i) EXPECT_LE(three.cell(all[i - 1]), three.cell(all[i]));
}

GTEST_TEST(SheetGraph, EmptyWhenNothingIsReachable) {
    const TaskGrid far(4, 4, Eigen::Vector2d(100.0, 100.0), 1.0);
    const SheetGraph g(far, PlanarArm({1.0, 1.0}));
    EXPECT_EQ(*g.vertexCount(), 0u);
    EXPECT_EQ(g.nearest(Eigen::Vector2d::Zero()), kNoVertex);
    EXPECT_EQ(GoalSet::fromGroups(g.taskGroups().groups()).groupCount(), 0u);
}

GTEST_TEST(SheetGraph, BadParametersThrow) {
    const TaskGrid grid(4, 4, Eigen::Vector2d::Zero(), 1.0);
    EXPECT_THROW(SheetGraph(grid, PlanarArm({1.0, 1.0, 1.0, 1.0})), std::invalid_argument);
    EXPECT_THROW(SheetGraph(grid, PlanarArm({1.0})), std::invalid_argument);
    auto message = [&](SheetGraphOptions o) {
        try {
            SheetGraph(grid, PlanarArm({1.0, 1.0, 1.0}), o);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    SheetGraphOptions o;
    o.phiSamples = 0;
    EXPECT_NE(message(o).find("phiSamples is 0"), std::string::npos);
    o = {};
    o.outerRingFraction = 1.25;
    EXPECT_NE(message(o).find("1.25"), std::string::npos);
    o = {};
    o.innerRingFactor = 0.5;
    EXPECT_NE(message(o).find("0.5"), std::string::npos);
    o = {};
    o.maxJointStep = std::nan("");
    EXPECT_NE(message(o).find("nan"), std::string::npos);
}

}  // namespace
}  // namespace sensorplan
