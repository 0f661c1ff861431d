// OMPL 1.5's PathSimplifier on a returned path that turns an SO2 joint up across the wrap
// (+pi to -pi). SO2StateSpace::interpolate gives exactly +pi, outside its own bounds [-pi, pi),
// for the midpoint of two values symmetric about the wrap (a, -a with a > pi / 2), and
// smoothBSpline then hands that state to SO2StateSpace::distance, whose assertion ends the process.
// A lattice anchored at 0 with an odd number of values has such a pair beside the wrap. No death
// test: if the simplifier still ended the process here, the test binary would die and fail.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"
#include "sensorplan/planners/PathMerging.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

double so2(const ob::State* s) {
    return s->as<ob::SO2StateSpace::StateType>()->value;
}

/// One SO2 joint from 0 to -3.0 with [-2.5, -0.5] blocked: the way round is up across the wrap.
/// With 9 values anchored at 0 the lattice has 8 pi / 9 and -8 pi / 9 on either side of it.
std::shared_ptr<og::SimpleSetup> wrapSetup() {
    auto space = std::make_shared<ob::SO2StateSpace>();
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State* s) { return !(so2(s) >= -2.5 && so2(s) <= -0.5); });
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.0;
    goal[0] = -3.0;
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

/// Every state of @p path within the space's bounds, and so is every segment's midpoint as the
/// space interpolates it (what smoothBSpline's subdivide() makes).
void expectInBounds(const og::PathGeometric& path, const std::string& what) {
    const auto& si = path.getSpaceInformation();
    ob::State* middle = si->allocState();
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
        EXPECT_TRUE(si->satisfiesBounds(path.getState(i))) << what << ": state " << i << " = " << so2(path.getState(i));
        if (i + 1 == path.getStateCount()) continue;
        si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), 0.5, middle);
        EXPECT_TRUE(si->satisfiesBounds(middle)) << what << ": the midpoint of segment " << i << " is " << so2(middle);
    }
    si->freeState(middle);
}

template <class Planner>
void simplifiesAcrossTheWrap() {
    auto ss = wrapSetup();
    auto planner = std::make_shared<Planner>(ss->getSpaceInformation());
    ASSERT_TRUE(planner->params().setParam("steps_per_joint", "9"));
    ss->setPlanner(planner);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric returned = ss->getSolutionPath();
    // The case itself: a segment that turns the joint up across the wrap.
    bool crosses = false;
    for (std::size_t i = 0; i + 1 < returned.getStateCount(); ++i)
        crosses = crosses || (so2(returned.getState(i)) > M_PI / 2 && so2(returned.getState(i + 1)) < -M_PI / 2);
    ASSERT_TRUE(crosses) << "the returned path does not cross the wrap: the test tests nothing";
    EXPECT_TRUE(returned.check());
    expectInBounds(returned, "returned");

    const auto si = ss->getSpaceInformation();
    og::PathGeometric smoothed = returned;
    og::PathSimplifier(si).smoothBSpline(smoothed);
    EXPECT_TRUE(smoothed.check());
    expectInBounds(smoothed, "smoothBSpline");

    og::PathGeometric simplified = returned;
    og::PathSimplifier(si, ss->getProblemDefinition()->getGoal()).simplifyMax(simplified);
    EXPECT_TRUE(simplified.check());
    expectInBounds(simplified, "simplifyMax");

    ss->simplifySolution(1.0);
    EXPECT_TRUE(ss->getSolutionPath().check());
    expectInBounds(ss->getSolutionPath(), "simplifySolution");
}

TEST(SO2Wrap, OSPPathSurvivesTheSimplifier) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    simplifiesAcrossTheWrap<OSP>();
}

TEST(SO2Wrap, PDFSPathSurvivesTheSimplifier) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    simplifiesAcrossTheWrap<PDFS>();
}

TEST(SO2Wrap, NudgeKeepsTheAnchorAndTheRangeAndBreaksTheSymmetry) {
    auto space = std::make_shared<ob::SO2StateSpace>();
    ob::ScopedState<> a(space), b(space), m(space);
    for (double anchor : {-M_PI, -2.0, 0.0, 1.0, 3.0}) {
        EXPECT_EQ(offOmplWrap(anchor, anchor), anchor);
        for (int k = 0; k < 64; ++k) {
            const double v = -M_PI + k * (2 * M_PI / 64);
            const double w = offOmplWrap(v, anchor);
            EXPECT_GE(w, -M_PI);
            EXPECT_LT(w, M_PI);
            EXPECT_LE(std::abs(w - v), 1.001 * kWrapNudge);  // to rounding
            EXPECT_EQ(offOmplWrap(v, anchor) > offOmplWrap(v + 1e-3, anchor), false) << "not monotonic";
        }
        // A pair symmetric about the wrap, each nudged: the midpoint up across it is within bounds.
        for (double x : {M_PI / 2 + 0.1, 2.0, 8 * M_PI / 9, M_PI - 1e-6}) {
            a[0] = offOmplWrap(x, anchor);
            b[0] = offOmplWrap(-x, anchor);
            space->interpolate(a.get(), b.get(), 0.5, m.get());
            EXPECT_TRUE(space->satisfiesBounds(m.get())) << "anchor " << anchor << ", +-" << x << ": " << m[0];
        }
    }
}

}  // namespace
}  // namespace sensorplan
