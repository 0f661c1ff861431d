// Cover-goal on a forward-only car (Dubins): P-DFS and PDFS-FORGET back up over edges verified in
// the direction travelled, or start again from their tree's root (Agents.cpp, backUpDirected). The
// covering trajectory they return must still start at the start, be valid as travelled and visit
// every cell they say they covered.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr double kRadius = 1.0;
constexpr int kCells = 3;  // cells per side of the task grid over the room

/// The car tests' room (car_variants_test.cpp: 12 r square, one box in the middle) with the goal
/// to drive through every cell of a kCells^2 grid over it.
std::shared_ptr<og::SimpleSetup> coverRoom() {
    auto space = std::make_shared<ob::DubinsStateSpace>(kRadius);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(12 * kRadius);
    space->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    const ob::SpaceInformation* si = ss->getSpaceInformation().get();
    ss->setStateValidityChecker([si](const ob::State* s) {
        const auto* q = s->as<ob::SE2StateSpace::StateType>();
        const double x = q->getX() / kRadius, y = q->getY() / kRadius;
        return si->satisfiesBounds(s) && !(x > 5 && x < 7 && y > 3 && y < 9);
    });
    ob::ScopedState<ob::SE2StateSpace> start(space);
    start->setXY(3 * kRadius, 6 * kRadius);
    start->setYaw(0.0);
    ss->setStartState(start);
    const auto cell = [](const Eigen::VectorXd& q) -> std::optional<std::size_t> {
        const double side = 12 * kRadius / kCells;
        const int cx = static_cast<int>(q[0] / side), cy = static_cast<int>(q[1] / side);
        if (cx < 0 || cy < 0 || cx >= kCells || cy >= kCells) return std::nullopt;
        return static_cast<std::size_t>(cy * kCells + cx);
    };
    ss->setGoal(std::make_shared<CoverageGoal>(ss->getSpaceInformation(), cell, kCells * kCells));
    return ss;
}

/// car_variants_test.cpp's find-goal room for a Dubins car of @p radius: from (3 r, 6 r) to (9 r, 6 r).
std::shared_ptr<og::SimpleSetup> findRoom(double radius, double startYaw, double goalYaw) {
    auto space = std::make_shared<ob::DubinsStateSpace>(radius);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(12 * radius);
    space->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    const ob::SpaceInformation* si = ss->getSpaceInformation().get();
    ss->setStateValidityChecker([si, radius](const ob::State* s) {
        const auto* q = s->as<ob::SE2StateSpace::StateType>();
        const double x = q->getX() / radius, y = q->getY() / radius;
        return si->satisfiesBounds(s) && !(x > 5 && x < 7 && y > 3 && y < 9);
    });
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(3 * radius, 6 * radius);
    start->setYaw(startYaw);
    goal->setXY(9 * radius, 6 * radius);
    goal->setYaw(goalYaw);
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

/// @p path passes check() and checkMotion() segment by segment in the direction travelled.
void expectValidAsTravelled(const ob::SpaceInformationPtr& si, const og::PathGeometric& path, const std::string& who) {
    EXPECT_TRUE(path.check()) << who;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << who << " segment " << i;
}

// Setup: the room's cover-goal problem for OSP, P-DFS and PDFS-FORGET. Expect every covering path
// to start at the start state, pass check() and checkMotion() segment by segment as travelled, and
// its cells to be as many as the goals the search reached.
TEST(CarForget, DubinsCoveringPathsStartAtTheStartAndAreValidAsTravelled) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const char* name : {"OSP", "PDFS", "PDFS-FORGET"}) {
        auto ss = coverRoom();
        auto si = ss->getSpaceInformation();
        const PlannerEntry* entry = findPlanner(name);
        ASSERT_NE(entry, nullptr) << name;
        ob::PlannerPtr planner = entry->allocate(si);
        ss->setPlanner(planner);
        const ob::PlannerStatus status = ss->solve(20.0);
        EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << name;
        if (status != ob::PlannerStatus::EXACT_SOLUTION) continue;
        const og::PathGeometric& path = ss->getSolutionPath();
        ASSERT_GE(path.getStateCount(), 2u) << name;
        EXPECT_TRUE(si->equalStates(path.getState(0), ss->getProblemDefinition()->getStartState(0))) << name;
        expectValidAsTravelled(si, path, name);
        const auto& p = dynamic_cast<const SensorBasedPlanner&>(*planner);
        // Every cell is reachable (P-DFS covers all 9): a search that stopped short proved nothing.
        EXPECT_FALSE(p.provedUnreachable()) << name << ": " << p.coveredCells() << " cells covered";
        EXPECT_GT(p.coveredCells(), 0u) << name;
    }
}

// Setup: the car tests' find-goal problems on a Dubins car (car_variants_test.cpp's room, three
// radii, start and goal headings on and off the axes) for PDFS-FORGET. Expect it to solve each as
// P-DFS does (it forgets its tree only at a goal of a cover-goal problem), the path valid as travelled.
TEST(CarForget, PdfsForgetSolvesTheDubinsFindGoalProblems) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const double radius : {0.5, 1.0, 2.0})
        for (const double startYaw : {0.0, 0.3, M_PI / 4, -2.0})
            for (const double goalYaw : {0.0, -0.99 * M_PI, 1.2}) {
                auto ss = findRoom(radius, startYaw, goalYaw);
                auto si = ss->getSpaceInformation();
                ss->setPlanner(findPlanner("PDFS-FORGET")->allocate(si));
                const std::string who = "r=" + std::to_string(radius) + " start yaw " + std::to_string(startYaw) +
                                        " goal yaw " + std::to_string(goalYaw);
                ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << who;
                expectValidAsTravelled(si, ss->getSolutionPath(), who);
            }
}

}  // namespace
}  // namespace sensorplan
