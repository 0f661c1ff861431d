#pragma once
// The car tests' room: a square of 12 r (r the turning radius) with one box in its middle
// (x in (5 r, 7 r), y in (3 r, 9 r)), the start at (3 r, 6 r) west of the box; and the check that a
// car's path is valid in the direction travelled.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

namespace sensorplan::testing {

/// The room for a Dubins (forward-only) or Reeds-Shepp car of @p radius, its start state at
/// (3 r, 6 r) heading @p startYaw; no goal set.
inline std::shared_ptr<ompl::geometric::SimpleSetup> carRoom(bool dubins, double radius, double startYaw) {
    namespace ob = ompl::base;
    ob::StateSpacePtr space = dubins ? ob::StateSpacePtr(std::make_shared<ob::DubinsStateSpace>(radius))
                                     : std::make_shared<ob::ReedsSheppStateSpace>(radius);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(12 * radius);
    space->as<ob::SE2StateSpace>()->setBounds(bounds);
    auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
    const ob::SpaceInformation* si = ss->getSpaceInformation().get();
    ss->setStateValidityChecker([si, radius](const ob::State* s) {
        const auto* q = s->as<ob::SE2StateSpace::StateType>();
        const double x = q->getX() / radius, y = q->getY() / radius;
        return si->satisfiesBounds(s) && !(x > 5 && x < 7 && y > 3 && y < 9);  // one box in the middle
    });
    ob::ScopedState<ob::SE2StateSpace> start(space);
    start->setXY(3 * radius, 6 * radius);
    start->setYaw(startYaw);
    ss->setStartState(start);
    return ss;
}

/// The room with the goal state (9 r, 6 r) heading @p goalYaw, east of the box.
inline std::shared_ptr<ompl::geometric::SimpleSetup> carRoom(bool dubins, double radius, double startYaw,
                                                             double goalYaw) {
    auto ss = carRoom(dubins, radius, startYaw);
    ompl::base::ScopedState<ompl::base::SE2StateSpace> goal(ss->getStateSpace());
    goal->setXY(9 * radius, 6 * radius);
    goal->setYaw(goalYaw);
    ss->setGoalState(goal);
    return ss;
}

/// @p path passes check() and checkMotion() segment by segment in the direction travelled.
inline void expectValidAsTravelled(const ompl::base::SpaceInformationPtr& si,
                                   const ompl::geometric::PathGeometric& path, const std::string& who) {
    EXPECT_TRUE(path.check()) << who;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << who << " segment " << i;
}

}  // namespace sensorplan::testing
