// Effective resistance on circuits whose answer is known, and against an independent dense solve.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "sensorplan/eval/EffectiveResistance.h"
#include "sensorplan/eval/GridWorlds.h"
#include "sensorplan/eval/Random.h"

namespace sensorplan::eval {
namespace {

const ResistanceSolver kSolvers[] = {ResistanceSolver::SimplicialLDLT, ResistanceSolver::ConjugateGradient};

ResistorNetwork path(std::size_t k) {
    ResistorNetwork n;
    n.nodeCount = k + 1;
    for (std::size_t i = 0; i < k; ++i) n.resistors.emplace_back(i, i + 1);
    return n;
}

// A chain of k unit resistors in series has resistance k.
TEST(EffectiveResistance, PathOfKResistorsIsK) {
    for (ResistanceSolver solver : kSolvers)
        for (std::size_t k : {1u, 2u, 5u, 17u, 100u})
            EXPECT_NEAR(effectiveResistance(path(k), 0, {k}, solver), static_cast<double>(k), 1e-8) << k;
}

// Two disjoint paths of lengths a and b between s and t are resistors a and b in parallel: ab / (a + b).
TEST(EffectiveResistance, TwoParallelPaths) {
    for (ResistanceSolver solver : kSolvers) {
        ResistorNetwork n;
        // s = 0, t = 1; path of 3 through 2, 3; path of 6 through 4..8.
        n.nodeCount = 9;
        n.resistors = {{0, 2}, {2, 3}, {3, 1}, {0, 4}, {4, 5}, {5, 6}, {6, 7}, {7, 8}, {8, 1}};
        EXPECT_NEAR(effectiveResistance(n, 0, {1}, solver), 3.0 * 6.0 / 9.0, 1e-9);
    }
}

// A resistor listed twice is two in parallel; a star to three grounds is three in parallel.
TEST(EffectiveResistance, ParallelDuplicatesAndSeveralGrounds) {
    ResistorNetwork twice;
    twice.nodeCount = 2;
    twice.resistors = {{0, 1}, {1, 0}};
    EXPECT_NEAR(effectiveResistance(twice, 0, {1}), 0.5, 1e-12);
    ResistorNetwork star;
    star.nodeCount = 4;
    star.resistors = {{0, 1}, {0, 2}, {0, 3}};
    EXPECT_NEAR(effectiveResistance(star, 0, {1, 2, 3}), 1.0 / 3.0, 1e-12);
    // The grounded nodes are one node: the path 1 - 0 - 2 with 1 and 2 grounded is two parallel resistors.
    EXPECT_NEAR(effectiveResistance(path(2), 1, {0, 2}), 0.5, 1e-12);
}

TEST(EffectiveResistance, GroundedSourceAndDisconnectedGround) {
    EXPECT_EQ(effectiveResistance(path(3), 2, {2}), 0.0);
    ResistorNetwork split = path(2);  // 0 - 1 - 2, and 3 alone
    split.nodeCount = 4;
    EXPECT_EQ(effectiveResistance(split, 0, {3}), std::numeric_limits<double>::infinity());
    // Self-loops carry no current.
    split.resistors.emplace_back(1, 1);
    EXPECT_NEAR(effectiveResistance(split, 0, {2}), 2.0, 1e-12);
}

TEST(EffectiveResistance, BadInputThrows) {
    EXPECT_THROW(effectiveResistance(path(3), 4, {0}), std::invalid_argument);
    EXPECT_THROW(effectiveResistance(path(3), 0, {9}), std::invalid_argument);
    EXPECT_THROW(effectiveResistance(path(3), 0, {}), std::invalid_argument);
    ResistorNetwork bad = path(2);
    bad.resistors.emplace_back(0, 7);
    EXPECT_THROW(effectiveResistance(bad, 0, {2}), std::invalid_argument);
    try {
        effectiveResistance(path(3), 4, {0});
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("source 4"), std::string::npos) << e.what();
    }
}

/// Dense reference: R_st = (e_s - e_t)^T (L + J / n)^{-1} (e_s - e_t) for a connected graph
/// (L + J/n is invertible there and agrees with the pseudo-inverse on vectors summing to 0).
double denseResistance(const ResistorNetwork& net, std::size_t s, std::size_t t) {
    const auto n = static_cast<Eigen::Index>(net.nodeCount);
    Eigen::MatrixXd L = Eigen::MatrixXd::Constant(n, n, 1.0 / static_cast<double>(n));
    for (const auto& [a, b] : net.resistors) {
        L(a, a) += 1;
        L(b, b) += 1;
        L(a, b) -= 1;
        L(b, a) -= 1;
    }
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    d(static_cast<Eigen::Index>(s)) = 1;
    d(static_cast<Eigen::Index>(t)) = -1;
    return d.dot(L.partialPivLu().solve(d));
}

TEST(EffectiveResistance, GridAgainstDenseSolve) {
    int checked = 0;
    for (std::uint64_t trial = 0; checked < 6 && trial < 100; ++trial) {
        Rng rng = Rng::forTrial(7, "resistance-test", trial);
        GridWorldSpec spec;
        spec.width = 7;
        spec.height = 6;
        spec.maxClosedFraction = 0.25;
        const GridWorld world = randomGridWorld(spec, rng);
        const std::vector<char> reach = reachableCells(world.grid, 0);
        if (std::count(reach.begin(), reach.end(), 1) != 42) continue;  // the dense reference needs a connected graph
        const VertexId t = 1 + rng.below(41);
        const ResistorNetwork actual = gridNetwork(world.grid, GridEdges::Actual);
        const double dense = denseResistance(actual, 0, t);
        for (ResistanceSolver solver : kSolvers) EXPECT_NEAR(effectiveResistance(actual, 0, {t}, solver), dense, 1e-8);
        const ResistorNetwork optimistic = gridNetwork(world.grid, GridEdges::Assumed);
        EXPECT_NEAR(effectiveResistance(optimistic, 0, {t}), denseResistance(optimistic, 0, t), 1e-8);
        ++checked;
    }
    EXPECT_EQ(checked, 6);
}

TEST(FeasiblePathDensity, OneWithoutObstaclesZeroWhenCutOffAndInBetween) {
    GridGraph open(5, 5);
    EXPECT_NEAR(feasiblePathDensity(open, open.id(0, 0), {open.id(4, 4)}), 1.0, 1e-12);
    GridGraph walled(5, 5);
    for (int y = 0; y < 5; ++y) walled.cutEdge(walled.id(2, y), walled.id(3, y));
    EXPECT_EQ(feasiblePathDensity(walled, walled.id(0, 0), {walled.id(4, 4)}), 0.0);
    GridGraph some(5, 5);
    some.cutEdge(some.id(0, 0), some.id(1, 0));
    const double d = feasiblePathDensity(some, some.id(0, 0), {some.id(4, 4)});
    EXPECT_GT(d, 0.0);
    EXPECT_LT(d, 1.0);
    // The only way out of the corner is one edge: R_act = R_opt with that edge doubled in series.
    EXPECT_NEAR(feasiblePathDensity(some, some.id(0, 0), {some.id(4, 4)}, ResistanceSolver::ConjugateGradient), d,
                1e-8);
}

}  // namespace
}  // namespace sensorplan::eval
