// steps_per_joint = 0 on a car's space (Dubins, Reeds-Shepp): the lattice follows the turning
// radius (LatticeSizing.h: kCarSpacing, kCarHeadings), not a tiny move measured with the car's
// distance (which asked for 4096 x 4096 x 33 values). SE2 keeps the rule of every other space.
#include <gtest/gtest.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "sensorplan/planners/LatticeSizing.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// OMPL's GeometricCarPlanning "easy" problem on @p space: 18 x 18, a wall at 5 <= x <= 13 open
/// for 8.5 < y < 9.5, start (1, 1, 0), goal (17, 17, -0.99 pi).
std::shared_ptr<og::SimpleSetup> carDemo(const std::shared_ptr<ob::SE2StateSpace>& space) {
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(18);
    space->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    const ob::SpaceInformation* si = ss->getSpaceInformation().get();
    ss->setStateValidityChecker([si](const ob::State* s) {
        const auto* q = s->as<ob::SE2StateSpace::StateType>();
        const double x = q->getX(), y = q->getY();
        return si->satisfiesBounds(s) && (x < 5 || x > 13 || (y > 8.5 && y < 9.5));
    });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(1, 1);
    start->setYaw(0);
    goal->setXY(17, 17);
    goal->setYaw(-0.99 * M_PI);
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

std::vector<int> defaultSteps(const std::shared_ptr<og::SimpleSetup>& ss) {
    auto p = std::make_shared<OSP>(ss->getSpaceInformation());
    p->setProblemDefinition(ss->getProblemDefinition());
    p->setup();
    return p->latticeSteps();
}

TEST(CarLattice, FollowsTheTurningRadius) {
    // Radius 1 on 18 x 18: a step of 1 in x and y (19 values), quarter turns.
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::DubinsStateSpace>(1.0))), (std::vector<int>{19, 19, 4}));
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::ReedsSheppStateSpace>(1.0))), (std::vector<int>{19, 19, 4}));
    // Radius 2: steps of 2 (10 values); radius 10: the fewest values (kMinCarSteps).
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::DubinsStateSpace>(2.0))), (std::vector<int>{10, 10, 4}));
    EXPECT_EQ(defaultSteps(carDemo(std::make_shared<ob::ReedsSheppStateSpace>(10.0))),
              (std::vector<int>{kMinCarSteps, kMinCarSteps, kCarHeadings}));
}

TEST(CarLattice, Se2KeepsTheResolutionRule) {
    // SE2's distance is locally proportional: the validity resolution sets its steps, finer than a car's.
    const std::vector<int> steps = defaultSteps(carDemo(std::make_shared<ob::SE2StateSpace>()));
    ASSERT_EQ(steps.size(), 3u);
    EXPECT_GT(steps[0], 19);
    EXPECT_GT(steps[2], kCarHeadings);
}

TEST(CarLattice, ReedsSheppDemoSolvedAtDefaultSettings) {
    for (int which = 0; which < 2; ++which) {
        auto ss = carDemo(std::make_shared<ob::ReedsSheppStateSpace>(1.0));
        auto si = ss->getSpaceInformation();
        ob::PlannerPtr p = which == 0 ? ob::PlannerPtr(std::make_shared<OSP>(si)) : std::make_shared<PDFS>(si);
        ss->setPlanner(p);
        ASSERT_EQ(ss->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << p->getName();
        const og::PathGeometric& path = ss->getSolutionPath();
        EXPECT_TRUE(path.check()) << p->getName();
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << p->getName() << " segment " << i;
        // The passage is 1 wide: the path goes through it, not around the 18 x 18 box's border.
        EXPECT_LT(path.length(), 80.0) << p->getName();
    }
}

}  // namespace
}  // namespace sensorplan
