// Car spaces (Dubins, Reeds-Shepp) at default settings over start and goal headings on and off the
// lattice's axes and several turning radii, in an open room with one box: OSP and P-DFS (directed on
// a forward-only car) solve every one, and both the path they return and the one they executed are
// valid in the direction travelled.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include <ompl/util/Console.h>

#include "common/CarRoom.h"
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
    return testing::carRoom(v.dubins, v.radius, v.startYaw, v.goalYaw);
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
                            testing::expectValidAsTravelled(si, ss->getSolutionPath(), who);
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
