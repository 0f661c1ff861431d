// Example (a): plans with sensorplan::OSP in an ordinary OMPL SimpleSetup, and exits 0 only if
// the plan succeeds. examples/downstream builds this same file against an installed package.
//
// The thesis's 2-link arm (links 5 and 5, joints within +-2pi/3) with capsule links must get past
// a box that blocks the direct swing; OSP searches the arm's IK sheet graph (ch. 4.3) and learns
// the box only by the motions that fail.
#include <cmath>
#include <iostream>
#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <sensorplan/collision/CollisionWorld.h>
#include <sensorplan/cspace/SheetGraph.h>
#include <sensorplan/planners/ArmValidityChecker.h>
#include <sensorplan/planners/Goals.h>
#include <sensorplan/planners/OSP.h>

int main() {
    namespace ob = ompl::base;
    namespace og = ompl::geometric;
    using namespace sensorplan;

    const double limit = 2.0 * M_PI / 3.0;
    const PlanarArm arm({5.0, 5.0}, {JointLimits::bounded(-limit, limit), JointLimits::bounded(-limit, limit)});

    // The world: one box standing across the plane of the arm.
    auto world = std::make_shared<CollisionWorld>();
    ArmCollisionModel model(2, 2, [arm](const Eigen::VectorXd& q) { return arm.linkFrames(q); });
    model.addCapsuleBetween(0, 0.2, Eigen::Vector3d::Zero(), Eigen::Vector3d(5, 0, 0), "link1");
    model.addCapsuleBetween(1, 0.2, Eigen::Vector3d::Zero(), Eigen::Vector3d(5, 0, 0), "link2");
    world->setArm(std::move(model));
    Eigen::Isometry3d boxPose = Eigen::Isometry3d::Identity();
    boxPose.translation() = Eigen::Vector3d(7.0, 4.0, 0);
    world->addBox(Eigen::Vector3d(1.0, 1.0, 2.0), boxPose, "box");

    // OMPL: a 2-D joint space, our checker, start and a task-space goal (both elbow solutions).
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-limit, limit);
    og::SimpleSetup ss(space);
    auto si = ss.getSpaceInformation();
    ss.setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, world));
    si->setStateValidityCheckingResolution(0.005);
    ob::ScopedState<> start(space);
    start[0] = 0.0;
    start[1] = 0.3;
    ss.setStartState(start);
    const Eigen::Vector2d target(1.5, 7.5);
    std::vector<Eigen::VectorXd> solutions;
    for (const auto& s : arm.inverse(target)) solutions.push_back(s.q);
    ss.setGoal(std::make_shared<TaskSpaceGoal>(si, Eigen::Vector3d(target.x(), target.y(), 0), solutions));

    auto planner = std::make_shared<OSP>(si);
    planner->setGraph(std::make_shared<SheetGraph>(TaskGrid::centredOn(Eigen::Vector2d::Zero(), 20, 20, 1.0), arm));
    ss.setPlanner(planner);
    const ob::PlannerStatus status = ss.solve(10.0);
    std::cout << "OSP: " << status.asString() << ", " << planner->lastResult().moves << " moves, "
              << planner->lastResult().failedMoves << " failed, " << planner->motionChecks() << " motion checks\n";
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.getSolutionPath().check()) return 1;
    std::cout << "path of " << ss.getSolutionPath().getStateCount() << " states, valid\n";
    return 0;
}
