// A program that uses only sensorplan::planners (OMPL, Eigen, Boost; no FCL, assimp or yaml-cpp):
// a point robot in the unit-free square [0,10]^2 must get around a box that blocks the straight
// line, in a plain OMPL SimpleSetup. sensorplan::OSP and PDFS (the latter through the planner
// registry) build their own lattice over the space and learn the box only by the moves that fail.
// Exit 0 only when both find an exact solution whose path PathGeometric::check() accepts.
#include <iostream>
#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <sensorplan/planners/OSP.h>
#include <sensorplan/planners/PlannerRegistry.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The box [4,6] x [1,9]: start and goal are on either side of it.
bool outsideBox(const ob::State* state) {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    const double x = s->values[0], y = s->values[1];
    return !(x >= 4.0 && x <= 6.0 && y >= 1.0 && y <= 9.0);
}

bool solveWith(const ob::PlannerPtr& planner, og::SimpleSetup& ss) {
    ss.clear();
    ss.setPlanner(planner);
    const ob::PlannerStatus status = ss.solve(10.0);
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    const bool valid = exact && ss.getSolutionPath().check();
    std::cout << planner->getName() << ": " << status.asString();
    if (exact)
        std::cout << ", path of " << ss.getSolutionPath().getStateCount() << " states, length "
                  << ss.getSolutionPath().length() << (valid ? ", valid" : ", INVALID");
    std::cout << '\n';
    return valid;
}

}  // namespace

int main() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(outsideBox);
    ss.getSpaceInformation()->setStateValidityCheckingResolution(0.005);
    ob::ScopedState<> start(space), goal(space);
    start[0] = 1.0;
    start[1] = 5.0;
    goal[0] = 9.0;
    goal[1] = 5.0;
    ss.setStartAndGoalStates(start, goal);

    auto osp = std::make_shared<sensorplan::OSP>(ss.getSpaceInformation());
    osp->setStepsPerJoint(21);  // a lattice vertex every 0.5
    const bool ospOk = solveWith(osp, ss);
    std::cout << "  OSP: " << osp->lastResult().moves << " moves, " << osp->lastResult().failedMoves << " failed\n";

    const ob::PlannerPtr pdfs = sensorplan::allocatePlanner("pdfs", ss.getSpaceInformation());
    std::static_pointer_cast<sensorplan::SensorBasedPlanner>(pdfs)->setStepsPerJoint(21);
    const bool pdfsOk = solveWith(pdfs, ss);

    return ospOk && pdfsOk ? 0 : 1;
}
