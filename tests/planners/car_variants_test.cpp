// Car spaces (Dubins, Reeds-Shepp) at default settings over start and goal headings on and off the
// lattice's axes and several turning radii, in an open room with one box: OSP and P-DFS (directed on
// a forward-only car) solve every one, and both the path they return and the one they executed are
// valid in the direction travelled.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct Variant {
    bool dubins;
    double radius, startYaw, goalYaw;
};

std::string name(const Variant& v) {
    return std::string(v.dubins ? "Dubins" : "ReedsShepp") + " r=" + std::to_string(v.radius) + " start yaw " +
           std::to_string(v.startYaw) + " goal yaw " + std::to_string(v.goalYaw);
}

std::shared_ptr<og::SimpleSetup> room(const Variant& v) {
    ob::StateSpacePtr space = v.dubins ? ob::StateSpacePtr(std::make_shared<ob::DubinsStateSpace>(v.radius))
                                       : std::make_shared<ob::ReedsSheppStateSpace>(v.radius);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(12 * v.radius);
    space->as<ob::SE2StateSpace>()->setBounds(bounds);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    const ob::SpaceInformation* si = ss->getSpaceInformation().get();
    const double r = v.radius;
    ss->setStateValidityChecker([si, r](const ob::State* s) {
        const auto* q = s->as<ob::SE2StateSpace::StateType>();
        const double x = q->getX() / r, y = q->getY() / r;
        return si->satisfiesBounds(s) && !(x > 5 && x < 7 && y > 3 && y < 9);  // one box in the middle
    });
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(3 * r, 6 * r);
    start->setYaw(v.startYaw);
    goal->setXY(9 * r, 6 * r);
    goal->setYaw(v.goalYaw);
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

/// @p path passes check() and checkMotion() segment by segment in the direction travelled.
void expectValidAsTravelled(const ob::SpaceInformationPtr& si, const og::PathGeometric& path, const std::string& who) {
    EXPECT_TRUE(path.check()) << who;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_TRUE(si->checkMotion(path.getState(i), path.getState(i + 1))) << who << " segment " << i;
}

TEST(CarVariants, OspAndPdfsSolveAndEveryPathIsValidAsTravelled) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (const bool dubins : {true, false})
        for (const double radius : {0.5, 1.0, 2.0})
            for (const double startYaw : {0.0, 0.3, M_PI / 4, -2.0})
                for (const double goalYaw : {0.0, -0.99 * M_PI, 1.2}) {
                    const Variant v{dubins, radius, startYaw, goalYaw};
                    for (const bool osp : {true, false}) {
                        double length[2] = {0, 0};  // known_shortest's, executed's
                        for (const int executed : {0, 1}) {
                            auto ss = room(v);
                            auto si = ss->getSpaceInformation();
                            ob::PlannerPtr p =
                                osp ? ob::PlannerPtr(std::make_shared<OSP>(si)) : std::make_shared<PDFS>(si);
                            p->params().setParam("solution", executed ? "executed" : "known_shortest");
                            ss->setPlanner(p);
                            const std::string who = name(v) + " " + p->getName() + (executed ? " executed" : "");
                            const ob::PlannerStatus status = ss->solve(10.0);
                            EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << who;
                            if (status != ob::PlannerStatus::EXACT_SOLUTION) break;
                            expectValidAsTravelled(si, ss->getSolutionPath(), who);
                            length[executed] = ss->getSolutionPath().length();
                        }
                        // The path returned runs through the vertices driven, by the shortest route
                        // verified there (QueryOutput.h, verifiedShortestPath()).
                        EXPECT_LE(length[0], length[1] + 1e-9) << name(v) << (osp ? " OSP" : " PDFS");
                    }
                }
}

}  // namespace
}  // namespace sensorplan
