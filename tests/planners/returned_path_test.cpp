// The path a sensor-based planner returns (straight runs merged into one segment, states at turns
// only; the executed path keeps every state) and why its solve() stopped (stop_reason).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <thread>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/DStarLite.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"
#include "sensorplan/planners/PathMerging.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// [-1, 1]^2 (or SE2 / Dubins over it) with a wall at x = 0 below y = 0.6, from (-0.8, 0) to (0.8, 0).
std::shared_ptr<og::SimpleSetup> wallSetup(const ob::StateSpacePtr& space) {
    auto ss = std::make_shared<og::SimpleSetup>(space);
    auto mapping = std::make_shared<JointSpaceMapping>(space);
    ss->setStateValidityChecker([mapping](const ob::State* s) {
        const Eigen::VectorXd q = mapping->toVector(s);
        return !(std::abs(q[0]) < 0.05 && q[1] < 0.6);
    });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
    ob::ScopedState<> start(space), goal(space);
    start = std::vector<double>(space->getDimension(), 0.0);
    goal = std::vector<double>(space->getDimension(), 0.0);
    start[0] = -0.8;
    goal[0] = 0.8;
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

ob::StateSpacePtr plane() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-1.0, 1.0);
    return space;
}

template <class Space>
ob::StateSpacePtr planarSe2() {
    auto space = std::make_shared<Space>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1.0);
    bounds.setHigh(1.0);
    space->setBounds(bounds);
    return space;
}

/// True when @p dense's states are, in order, the states of @p merged's segments at the fractions
/// of their lengths (each merged segment interpolated visits exactly the dense states it replaced).
::testing::AssertionResult expandsTo(const ob::SpaceInformationPtr& si, og::PathGeometric& merged,
                                     og::PathGeometric& dense) {
    const auto& m = merged.getStates();
    const auto& d = dense.getStates();
    if (m.empty() || si->distance(m.front(), d.front()) > 1e-12) return ::testing::AssertionFailure() << "start";
    ob::State* between = si->allocState();
    std::size_t k = 0;  // the dense state at the start of segment i
    for (std::size_t i = 0; i + 1 < m.size(); ++i) {
        const double length = si->distance(m[i], m[i + 1]);
        double along = 0.0;
        do {
            if (k + 1 >= d.size()) return ::testing::AssertionFailure() << "dense path ends inside segment " << i;
            along += si->distance(d[k], d[k + 1]);
            ++k;
            si->getStateSpace()->interpolate(m[i], m[i + 1], along / length, between);
            if (si->distance(between, d[k]) > 1e-9)
                return ::testing::AssertionFailure() << "segment " << i << " misses dense state " << k;
        } while (si->distance(d[k], m[i + 1]) > 1e-12);
    }
    si->freeState(between);
    if (k + 1 != d.size()) return ::testing::AssertionFailure() << "dense states left after the merged path";
    return ::testing::AssertionSuccess();
}

/// Number of interior states of @p path where the direction (in joint coordinates) does not change.
int straightInteriorStates(const ob::SpaceInformationPtr& si, og::PathGeometric& path) {
    const JointSpaceMapping mapping(si->getStateSpace());
    int straight = 0;
    for (std::size_t i = 1; i + 1 < path.getStateCount(); ++i) {
        Eigen::VectorXd a = mapping.toVector(path.getState(i)) - mapping.toVector(path.getState(i - 1));
        Eigen::VectorXd b = mapping.toVector(path.getState(i + 1)) - mapping.toVector(path.getState(i));
        if ((a.normalized() - b.normalized()).norm() < 1e-9) ++straight;
    }
    return straight;
}

class ReturnedPathTest : public ::testing::Test {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(ReturnedPathTest, StraightRunsAreMergedAndExpandToTheExecutedStates) {
    for (const char* solution : {"executed", "known_shortest"}) {
        auto ss = wallSetup(plane());
        auto p = std::make_shared<OSP>(ss->getSpaceInformation());
        p->setStepsPerJoint(41);
        ASSERT_TRUE(p->params().setParam("solution", solution));
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        og::PathGeometric& path = ss->getSolutionPath();
        const auto si = ss->getSpaceInformation();
        EXPECT_TRUE(path.check()) << solution;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1)));
        EXPECT_EQ(straightInteriorStates(si, path), 0) << solution << ": states at turns only";
        ASSERT_TRUE(p->executedPath());
        og::PathGeometric& executed = *p->executedPath();
        EXPECT_LT(path.getStateCount() * 3, executed.getStateCount()) << "most lattice steps go straight";
        if (std::string(solution) == "executed") {
            EXPECT_TRUE(expandsTo(si, path, executed));
            EXPECT_NEAR(path.length(), executed.length(), 1e-9);
        }
        ob::PlannerData data(si);
        p->getPlannerData(data);
        EXPECT_EQ(data.properties["executed_states INTEGER"], std::to_string(executed.getStateCount()));
        // The merged segments were checked again (there are some: far fewer states than executed).
        EXPECT_GT(std::stoull(data.properties["merge_checks INTEGER"]), 0u) << solution;
    }
}

TEST_F(ReturnedPathTest, Se2MergesAndDubinsKeepsEveryVertex) {
    for (bool dubins : {false, true}) {
        auto ss = wallSetup(dubins ? planarSe2<ob::DubinsStateSpace>() : planarSe2<ob::SE2StateSpace>());
        auto p = std::make_shared<PDFS>(ss->getSpaceInformation());
        p->setStepsPerJoint(21);
        ASSERT_TRUE(p->params().setParam("solution", "executed"));
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
        og::PathGeometric& path = ss->getSolutionPath();
        EXPECT_TRUE(path.check());
        if (dubins) {
            EXPECT_EQ(path.getStateCount(), p->executedPath()->getStateCount()) << "Dubins curves are never merged";
        } else {
            EXPECT_LT(path.getStateCount(), p->executedPath()->getStateCount());
            EXPECT_TRUE(expandsTo(ss->getSpaceInformation(), path, *p->executedPath()));
        }
    }
}

TEST_F(ReturnedPathTest, So2RunsMergeThroughTheWrapButNotPastAHalfTurn) {
    auto space = std::make_shared<ob::SO2StateSpace>();
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    const JointSpaceMapping mapping(space);
    og::PathGeometric dense(si);
    ob::State* s = si->allocState();
    // 2.5, 3.0, -2.78 (3.5 wrapped), ..., 1 rad steps: 0.5 rad each, through the wrap at pi
    for (int i = 0; i < 9; ++i) {
        s->as<ob::SO2StateSpace::StateType>()->value = 2.5 + 0.5 * i;
        space->enforceBounds(s);
        dense.append(s);
    }
    si->freeState(s);
    const og::PathGeometricPtr merged = mergeStraightRuns(si, mapping, dense);
    // 4 rad in all: a half turn is more than one segment may go, so at least two segments.
    EXPECT_GE(merged->getStateCount(), 3u);
    EXPECT_LT(merged->getStateCount(), dense.getStateCount());
    EXPECT_TRUE(expandsTo(si, *merged, dense));
    for (std::size_t i = 0; i + 1 < merged->getStateCount(); ++i)
        EXPECT_LT(si->distance(merged->getState(i), merged->getState(i + 1)), 3.1416);
}

TEST_F(ReturnedPathTest, AReversalIsNeverMerged) {
    auto si = std::make_shared<ob::SpaceInformation>(plane());
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    og::PathGeometric dense(si);
    ob::ScopedState<> q(si);
    for (double x : {0.0, 0.1, 0.2, 0.1, 0.0}) {
        q[0] = x;
        q[1] = 0.0;
        dense.append(q.get());
    }
    const og::PathGeometricPtr merged = mergeStraightRuns(si, JointSpaceMapping(si->getStateSpace()), dense);
    ASSERT_EQ(merged->getStateCount(), 3u);  // 0 -> 0.2 -> 0
    EXPECT_NEAR(merged->getState(1)->as<ob::RealVectorStateSpace::StateType>()->values[0], 0.2, 1e-12);
    EXPECT_TRUE(expandsTo(si, *merged, dense));
}

TEST_F(ReturnedPathTest, AMergedSegmentThatFailsItsMotionCheckIsSplit) {
    // A thin wall at y = 0.15 that the checks of the steps 0 -> 0.1 -> 0.2 -> 0.3 do not sample (as a
    // coarse lattice's checks may miss one); the merged 0 -> 0.3 samples it. Expect the run split
    // until every segment passes checkMotion().
    auto si = std::make_shared<ob::SpaceInformation>(plane());
    si->setStateValidityChecker([](const ob::State* st) {
        const double y = st->as<ob::RealVectorStateSpace::StateType>()->values[1];
        return !(y > 0.14 && y < 0.16);  // a thin wall no 0.1 step samples
    });
    // Motions checked every 0.15 (resolution x the extent 2 sqrt 2): a 0.1 or 0.2 step misses the wall,
    // 0 -> 0.3 samples 0.15.
    si->setStateValidityCheckingResolution(0.15 / std::sqrt(8.0));
    si->setup();
    og::PathGeometric dense(si);
    ob::ScopedState<> q(si);
    for (double y : {0.0, 0.1, 0.2, 0.3}) {
        q[0] = 0.0;
        q[1] = y;
        dense.append(q.get());
    }
    for (std::size_t i = 0; i + 1 < dense.getStateCount(); ++i)
        ASSERT_TRUE(si->checkMotion(dense.getState(i), dense.getState(i + 1))) << "each step passes";
    const og::PathGeometricPtr merged = mergeStraightRuns(si, JointSpaceMapping(si->getStateSpace()), dense);
    EXPECT_TRUE(merged->check());
    EXPECT_GT(merged->getStateCount(), 2u) << "0 -> 0.3 in one segment samples the wall; it was split";
    EXPECT_TRUE(expandsTo(si, *merged, dense));
}

/// wallSetup(plane()) with its goal at (0, 0), in the wall.
std::shared_ptr<og::SimpleSetup> goalInWallSetup() {
    auto ss = wallSetup(plane());
    ob::ScopedState<> goal(ss->getStateSpace());
    goal[0] = 0.0;
    goal[1] = 0.0;
    ss->setGoalState(goal);
    return ss;
}

TEST_F(ReturnedPathTest, StopReasonSaysInvalidGoalAndHasItsNames) {
    auto ss = goalInWallSetup();
    auto p = std::make_shared<DFS>(ss->getSpaceInformation());
    p->setStepsPerJoint(11);
    ss->setPlanner(p);
    EXPECT_EQ(p->stopReason(), StopReason::None);
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_EQ(p->stopReason(), StopReason::InvalidGoal);
    ob::PlannerData data(ss->getSpaceInformation());
    p->getPlannerData(data);
    EXPECT_EQ(data.properties["stop_reason ENUM"], std::to_string(static_cast<int>(StopReason::InvalidGoal)));
    EXPECT_EQ(toString(StopReason::MemoryBudget), "memory_budget");
    EXPECT_EQ(stopReasonEnumLine(),
              "stop_reason|none|solved|proved_unreachable|memory_budget|lattice_too_large|timeout|invalid_start|"
              "invalid_goal|bad_input");
}

TEST_F(ReturnedPathTest, AGoalInCollisionIsSaidAtWarnLevel) {
    // An outside user with OMPL's log at LOG_WARN got INVALID_GOAL and nothing said when the goal
    // state lies in the wall (the reason was an Info line), while a start in collision or a goal out
    // of the bounds are errors that name the cause: the goal's reason is a warning now.
    struct Captured : ompl::msg::OutputHandler {
        void log(const std::string& text, ompl::msg::LogLevel, const char*, int) override { all += text + "\n"; }
        std::string all;
    } captured;
    auto ss = goalInWallSetup();
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    p->setStepsPerJoint(11);
    ss->setPlanner(p);
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::useOutputHandler(&captured);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const ob::PlannerStatus status = ss->solve(1.0);
    ompl::msg::restorePreviousOutputHandler();
    ompl::msg::setLogLevel(level);
    EXPECT_EQ(status, ob::PlannerStatus::INVALID_GOAL);
    EXPECT_NE(captured.all.find("OSP: every goal state (1) is invalid"), std::string::npos) << captured.all;
}

}  // namespace
}  // namespace sensorplan
