// PDFS-FORGET and cover-goal on a forward-only car (Dubins), in the car tests' room
// (common/CarRoom.h): PDFS-FORGET solves the find-goal problems as P-DFS does, and a covering path
// starts at the start, is valid as travelled, and covers the cells P-DFS covers.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <ompl/util/Console.h>

#include "common/CarRoom.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
using testing::carRoom;
using testing::expectValidAsTravelled;

// Setup: the car tests' Dubins find-goal problems (car_variants_test.cpp: three radii, start and
// goal headings on and off the axes) for PDFS-FORGET. Expect each solved (it forgets its tree only
// at a goal of a cover-goal problem, so it is P-DFS here), the path valid as travelled.
TEST(CarForget, PdfsForgetSolvesTheDubinsFindGoalProblems) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const double radius : {0.5, 1.0, 2.0})
        for (const double startYaw : {0.0, 0.3, M_PI / 4, -2.0})
            for (const double goalYaw : {0.0, -0.99 * M_PI, 1.2}) {
                auto ss = carRoom(true, radius, startYaw, goalYaw);
                auto si = ss->getSpaceInformation();
                ss->setPlanner(findPlanner("PDFS-FORGET")->allocate(si));
                const std::string who = "r=" + std::to_string(radius) + " start yaw " + std::to_string(startYaw) +
                                        " goal yaw " + std::to_string(goalYaw);
                ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << who;
                expectValidAsTravelled(si, ss->getSolutionPath(), who);
            }
}

// Setup: the room (r = 1, start heading 0, facing the box) to be covered: a 3 x 3 grid of cells
// over it, for OSP, P-DFS and PDFS-FORGET. OSP and PDFS-FORGET drive into a vertex facing the box
// (no forward motion leaves it) after one cell, and go on from the latest vertex of their path
// with a way on (AgentRun::goesOnPastDeadEnd()). Expect every covering path to start at the start
// state and be valid as travelled, none to claim the cells left unreachable, and all 9 covered
// (car_cover_test.cpp holds more rooms, against an oracle).
TEST(CarForget, DubinsCoveringPathsStartAtTheStartAndProveNothingFromADeadEnd) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    constexpr int kCells = 3;
    for (const char* name : {"OSP", "PDFS", "PDFS-FORGET"}) {
        auto ss = carRoom(true, 1.0, 0.0);
        auto si = ss->getSpaceInformation();
        const auto cell = [](const Eigen::VectorXd& q) -> std::optional<std::size_t> {
            const int cx = static_cast<int>(q[0] / (12.0 / kCells)), cy = static_cast<int>(q[1] / (12.0 / kCells));
            if (cx < 0 || cy < 0 || cx >= kCells || cy >= kCells) return std::nullopt;
            return static_cast<std::size_t>(cy * kCells + cx);
        };
        ss->setGoal(std::make_shared<CoverageGoal>(si, cell, kCells * kCells));
        ob::PlannerPtr planner = findPlanner(name)->allocate(si);
        ss->setPlanner(planner);
        ASSERT_EQ(ss->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION) << name;
        const auto& path = ss->getSolutionPath();
        ASSERT_GE(path.getStateCount(), 2u) << name;
        EXPECT_TRUE(si->equalStates(path.getState(0), ss->getProblemDefinition()->getStartState(0))) << name;
        expectValidAsTravelled(si, path, name);
        const auto& p = dynamic_cast<const SensorBasedPlanner&>(*planner);
        EXPECT_FALSE(p.provedUnreachable()) << name << ": " << p.coveredCells() << " cells covered";
        EXPECT_EQ(p.coveredCells(), std::uint64_t{kCells * kCells}) << name;
    }
}

}  // namespace
}  // namespace sensorplan
