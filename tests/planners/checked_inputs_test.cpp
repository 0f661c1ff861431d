// Vectors crossing the planners' API are checked against the space: a short or long joint vector, a
// goal outside the bounds, a NaN start or goal, a problem definition of another SpaceInformation, a
// user graph whose configurations have another length, a cover goal of absurdly many cells. Each is
// a specific PlannerStatus or an ompl::Exception naming the sizes; nothing throws out of solve().
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// An empty square [-1, 1]^2 with start (-0.8, 0) and goal (@p gx, @p gy).
std::shared_ptr<og::SimpleSetup> square(double gx = 0.8, double gy = 0.0) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-1.0, 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });
    ob::ScopedState<> start(space), goal(space);
    start[0] = -0.8;
    start[1] = 0.0;
    goal[0] = gx;
    goal[1] = gy;
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

template <class P>
ob::PlannerStatus solveWith(og::SimpleSetup& ss) {
    auto p = std::make_shared<P>(ss.getSpaceInformation());
    p->setStepsPerJoint(11);
    ss.setPlanner(p);
    return ss.solve(1.0);
}

std::string exceptionText(const std::function<void()>& f) {
    try {
        f();
    } catch (const ompl::Exception& e) {
        return e.what();
    }
    return "";
}

class CheckedInputs : public ::testing::Test {
  protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
};

// Setup: a 2-joint space's mapping given joint vectors of 1 and 3 values. Expect an ompl::Exception
// naming both sizes, never a read past the vector or a silent truncation.
TEST_F(CheckedInputs, AJointVectorOfTheWrongLengthIsRefusedNamingBothSizes) {
    auto ss = square();
    const JointSpaceMapping mapping(ss->getStateSpace());
    ob::ScopedState<> s(ss->getStateSpace());
    for (int n : {1, 3}) {
        const std::string what = exceptionText([&] { mapping.fromVector(Eigen::VectorXd::Zero(n), s.get()); });
        EXPECT_NE(what.find(std::to_string(n) + " values"), std::string::npos) << what;
        EXPECT_NE(what.find("2 joints"), std::string::npos) << what;
    }
}

// Setup: a TaskSpaceGoal for the 2-joint space given a 5-joint solution, and one with a NaN.
// Expect an ompl::Exception naming the sizes, and one naming the value that is not finite.
TEST_F(CheckedInputs, ATaskSpaceGoalOfAnotherArmOrWithNaNIsRefused) {
    auto ss = square();
    const std::string wrong = exceptionText(
        [&] { TaskSpaceGoal(ss->getSpaceInformation(), Eigen::Vector3d::Zero(), {Eigen::VectorXd::Zero(5)}); });
    EXPECT_NE(wrong.find("5 joint values"), std::string::npos) << wrong;
    EXPECT_NE(wrong.find("2 joints"), std::string::npos) << wrong;
    const std::string nan = exceptionText([&] {
        TaskSpaceGoal(ss->getSpaceInformation(), Eigen::Vector3d::Zero(),
                      {Eigen::Vector2d(0.1, std::numeric_limits<double>::quiet_NaN())});
    });
    EXPECT_NE(nan.find("not finite"), std::string::npos) << nan;
}

// Setup: OSP and PDFS with a goal at (1.5, 0), outside [-1, 1]^2, and with a goal of NaN; then a
// start of NaN and one outside the bounds. Expect INVALID_GOAL and INVALID_START, no path, no
// exception, and no claim that the goal is unreachable.
TEST_F(CheckedInputs, StartsAndGoalsOutsideTheBoundsOrNotFiniteGetTheirStatus) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [gx, gy] : {std::pair<double, double>{1.5, 0.0}, {nan, 0.0}}) {
        auto ss = square(gx, gy);
        EXPECT_EQ(solveWith<OSP>(*ss), ob::PlannerStatus::INVALID_GOAL) << gx;
        EXPECT_FALSE(ss->haveSolutionPath());
        auto p = std::dynamic_pointer_cast<SensorBasedPlanner>(ss->getPlanner());
        EXPECT_FALSE(p->lastResult().unreachable) << "an invalid goal is no proof";
        EXPECT_EQ(solveWith<PDFS>(*ss), ob::PlannerStatus::INVALID_GOAL) << gx;
    }
    for (double sx : {nan, -1.5}) {
        auto ss = square();
        ob::ScopedState<> start(ss->getStateSpace());
        start[0] = sx;
        start[1] = 0.0;
        ss->setStartState(start);
        EXPECT_EQ(solveWith<OSP>(*ss), ob::PlannerStatus::INVALID_START) << sx;
        EXPECT_EQ(solveWith<PDFS>(*ss), ob::PlannerStatus::INVALID_START) << sx;
    }
}

// Setup: OSP on one SimpleSetup's SpaceInformation, solving a problem definition made on another
// (same space). Expect ABORT, not a solve on states of the wrong SpaceInformation.
TEST_F(CheckedInputs, AProblemDefinitionOfAnotherSpaceInformationIsRefused) {
    auto a = square(), b = square();
    auto p = std::make_shared<OSP>(a->getSpaceInformation());
    p->setStepsPerJoint(11);
    p->setProblemDefinition(b->getProblemDefinition());
    p->setup();
    EXPECT_EQ(p->solve(1.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(p->stopReason(), StopReason::BadInput);
}

// Setup: a user graph (a 2-joint lattice) whose configuration map returns 1 value per vertex, set
// on a 2-joint space; then one that returns 2 values for vertex 0 and 1 for every other vertex.
// Expect the first refused by setup() naming the sizes; the second to end solve() with ABORT, no
// exception out of it.
TEST_F(CheckedInputs, AUserGraphWhoseConfigurationsHaveAnotherLengthIsRefused) {
    auto lattice = std::make_shared<JointLattice>(
        std::vector<JointLimits>{JointLimits::bounded(-1, 1), JointLimits::bounded(-1, 1)}, 11);
    auto nearest = [lattice](const Eigen::VectorXd& q) { return lattice->nearest(q); };
    {
        auto ss = square();
        auto p = std::make_shared<OSP>(ss->getSpaceInformation());
        p->setGraph(
            lattice, [lattice](VertexId v) { return Eigen::VectorXd(lattice->configuration(v).head(1)); }, nearest, 2);
        ss->setPlanner(p);
        const std::string what = exceptionText([&] { ss->setup(); });
        EXPECT_NE(what.find("1 values"), std::string::npos) << what;
        EXPECT_NE(what.find("2 joints"), std::string::npos) << what;
    }
    {
        auto ss = square();
        auto p = std::make_shared<OSP>(ss->getSpaceInformation());
        p->setGraph(
            lattice,
            [lattice](VertexId v) {
                const Eigen::VectorXd q = lattice->configuration(v);
                return v == 0 ? q : Eigen::VectorXd(q.head(1));
            },
            nearest, 2);
        ss->setPlanner(p);
        ob::PlannerStatus status;
        EXPECT_NO_THROW(status = ss->solve(1.0));
        EXPECT_EQ(status, ob::PlannerStatus::ABORT);
    }
}

// Setup: a CoverageGoal of 2^40 cells. Expect an ompl::Exception naming the count and the limit,
// before anything is allocated.
TEST_F(CheckedInputs, ACoverGoalOfMoreCellsThanTheLimitIsRefusedUpFront) {
    auto ss = square();
    const std::size_t cells = std::size_t{1} << 40;
    const std::string what = exceptionText([&] {
        CoverageGoal(
            ss->getSpaceInformation(), [](const Eigen::VectorXd&) { return std::optional<std::size_t>(0); }, cells);
    });
    EXPECT_NE(what.find(std::to_string(cells)), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(CoverageGoal::kMaxCells)), std::string::npos) << what;
}

}  // namespace
}  // namespace sensorplan

namespace sensorplan {
namespace {

/// An empty cube [0, 1]^@p dof, start at the origin, goal at the far corner.
std::shared_ptr<og::SimpleSetup> cube(unsigned dof) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
    space->setBounds(0.0, 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([](const ob::State*) { return true; });
    ob::ScopedState<> start(space), goal(space);
    for (unsigned i = 0; i < dof; ++i) {
        start[i] = 0.0;
        goal[i] = 1.0;
    }
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

// Setup: steps_per_joint 4096 on 6 joints (4.7e21 ids, more than a lattice can number). Expect
// solve() to return ABORT (nothing thrown out of SimpleSetup::solve, which calls setup()), the
// planner's state cleared, and a solve with fewer steps afterwards to work.
GTEST_TEST(CallerSizes, StepsWhoseIdsOverflowAreAbortNotAThrow) {
    auto ss = cube(6);
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    p->setStepsPerJoint(SensorBasedPlanner::kMaxSteps);
    ss->setPlanner(p);
    ob::PlannerStatus status = ob::PlannerStatus::UNKNOWN;
    EXPECT_NO_THROW(status = ss->solve(1.0));
    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
    EXPECT_EQ(p->stopReason(), StopReason::LatticeTooLarge);
    EXPECT_EQ(p->graph(), nullptr);
    p->setStepsPerJoint(3);
    ss->clear();
    EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
}

// Setup: steps_per_joint 4096 on 3 joints (6.9e10 ids: they fit, but the incremental marking's
// wavefront around the goal marks vertices by the million) with memory_budget 2 MiB and a 30 s time
// budget. Expect ABORT (the budget stops the search, not the clock: TIMEOUT otherwise),
// exceededMemoryBudget() true; the
// parameter's range is checked; a budget large enough for a small lattice does not stop it.
GTEST_TEST(CallerSizes, TheMemoryBudgetStopsASearchThatOutgrowsIt) {
    auto ss = cube(3);
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    EXPECT_EQ(p->getMemoryBudget(), SensorBasedPlanner::kDefaultMemoryBudgetMiB);
    EXPECT_FALSE(p->params().setParam("memory_budget", "0"));
    EXPECT_FALSE(p->params().setParam("memory_budget", "9999999"));
    EXPECT_TRUE(p->params().setParam("memory_budget", "2"));
    EXPECT_EQ(p->getMemoryBudget(), 2);
    EXPECT_THROW(p->setMemoryBudget(0), ompl::Exception);
    p->setStepsPerJoint(SensorBasedPlanner::kMaxSteps);
    p->setMarking("incremental");  // the thesis's wavefront: marks the ball around the goal
    ss->setPlanner(p);
    const ob::PlannerStatus status = ss->solve(30.0);
    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
    EXPECT_TRUE(p->exceededMemoryBudget());
    EXPECT_EQ(p->stopReason(), StopReason::MemoryBudget);
    p->setStepsPerJoint(9);
    ss->clear();
    EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(p->exceededMemoryBudget());
}

// Setup: 2000 goal states (each costs up to connect_candidates motion checks to connect) and a
// termination condition that has already fired; then the same goals with time to spare. Expect
// TIMEOUT before the goals are connected (the condition is polled between goal states: far fewer
// validity checks than goal states), and a solution afterwards.
GTEST_TEST(CallerSizes, GoalStatesAreConnectedUnderTheTerminationCondition) {
    auto ss = cube(2);
    auto checks = std::make_shared<std::atomic<long>>(0);
    ss->setStateValidityChecker([checks](const ob::State*) {
        ++*checks;
        return true;
    });
    auto si = ss->getSpaceInformation();
    auto goals = std::make_shared<ob::GoalStates>(si);
    ob::ScopedState<> g(si->getStateSpace());
    for (int i = 0; i < 2000; ++i) {
        g[0] = 0.5 + 0.5 * (i % 50) / 50.0;
        g[1] = 0.5 + 0.5 * (i / 50) / 40.0;
        goals->addState(g);
    }
    ss->setGoal(goals);
    auto p = std::make_shared<OSP>(si);
    p->setStepsPerJoint(33);
    ss->setPlanner(p);
    ss->setup();
    *checks = 0;
    EXPECT_EQ(p->solve(ob::PlannerTerminationCondition([] { return true; })), ob::PlannerStatus::TIMEOUT);
    // The start's connection checks a few states; each goal state would have cost at least one more.
    EXPECT_LT(checks->load(), 500);
    EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
}

}  // namespace
}  // namespace sensorplan
