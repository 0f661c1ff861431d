#include "sensorplan/planners/SceneSetup.h"

#include <algorithm>
#include <stdexcept>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

bool isActive(const Scene& scene, int joint) {
    const auto& a = scene.activeJoints();
    return std::find(a.begin(), a.end(), joint) != a.end();
}

}  // namespace

OmplScene makeOmplScene(const Scene& scene, ProblemKind kind) {
    const int dof = scene.dof();
    const Eigen::VectorXd& start = scene.start();
    bool anyContinuous = false;
    for (int j = 0; j < dof; ++j)
        anyContinuous |= scene.limits()[static_cast<std::size_t>(j)].continuous && isActive(scene, j);

    // A joint the scene's graph holds fixed keeps a sliver of range at its start value, so OMPL's
    // samplers leave it where our planners leave it.
    auto range = [&](int j) {
        const JointLimits& l = scene.limits()[static_cast<std::size_t>(j)];
        if (isActive(scene, j)) return std::make_pair(l.lo, l.hi);
        return std::make_pair(start[j], start[j] + 1e-9);
    };
    ob::StateSpacePtr space;
    if (!anyContinuous) {
        auto rv = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
        ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
        for (int j = 0; j < dof; ++j) std::tie(bounds.low[j], bounds.high[j]) = range(j);
        rv->setBounds(bounds);
        space = rv;
    } else {
        auto compound = std::make_shared<ob::CompoundStateSpace>();
        for (int j = 0; j < dof; ++j) {
            if (scene.limits()[static_cast<std::size_t>(j)].continuous && isActive(scene, j)) {
                compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
            } else {
                auto rv = std::make_shared<ob::RealVectorStateSpace>(1);
                const auto [lo, hi] = range(j);
                rv->setBounds(lo, hi);
                compound->addSubspace(rv, 1.0);
            }
        }
        space = compound;
    }
    // The registry's KPIECE1 brings its own projection; this one serves any other projection user.
    space->registerDefaultProjection(makeJointProjection(space));

    OmplScene out;
    out.setup = std::make_shared<og::SimpleSetup>(space);
    auto si = out.setup->getSpaceInformation();
    out.checker = std::make_shared<ArmValidityChecker>(si, scene.sharedWorld());
    out.setup->setStateValidityChecker(out.checker);
    si->setStateValidityCheckingResolution(std::min(1.0, scene.resolution() / space->getMaximumExtent()));
    // Motions are CollisionWorld::motionFree at the scene's resolution, as ArmSensor senses them.
    out.motions = std::make_shared<ArmMotionValidator>(si, scene.sharedWorld(), scene.resolution());
    si->setMotionValidator(out.motions);

    const JointSpaceMapping mapping(space);
    ob::ScopedState<> s(space);
    mapping.fromVector(start, s.get());
    out.setup->setStartState(s);
    if (kind == ProblemKind::CoverGoal) {
        out.setup->setGoal(std::make_shared<CoverageGoal>(
            si, [&scene](const Eigen::VectorXd& q) { return scene.taskCell(q); }, scene.taskGrid().cellCount()));
    } else if (!scene.hasGoal()) {
        throw std::logic_error("makeOmplScene: a find-goal problem of " + scene.path() +
                               ", which has no goal (check Scene::hasGoal() first)");
    } else if (scene.goal().kind == SceneGoal::Kind::Joints) {
        ob::ScopedState<> g(space);
        mapping.fromVector(scene.goal().joints, g.get());
        out.setup->setGoalState(g);
    } else {
        // The goal vertices are those within the goal's tolerances (position and tool orientation):
        // every OMPL planner gets the same set the sensor-based ones search for.
        const SceneGoal& goal = scene.goal();
        const Eigen::Vector3d point = goal.positionTolerance || goal.orientation
                                          ? goal.position
                                          : Eigen::Vector3d(goal.point.x(), goal.point.y(), 0.0);
        out.setup->setGoal(std::make_shared<TaskSpaceGoal>(si, point, scene.goalConfigurations()));
    }
    return out;
}

const std::vector<std::string>& plannerNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const PlannerEntry& e : plannerRegistry())
            if (e.findGoal) n.push_back(e.name);
        return n;
    }();
    return names;
}

bool isSensorBasedPlanner(const std::string& name) {
    const PlannerEntry* e = findPlanner(name);
    return e && e->sensorBased();
}

ob::PlannerPtr makePlanner(const std::string& name, const OmplScene& problem, const Scene& scene) {
    ob::PlannerPtr planner = allocatePlanner(name, problem.setup->getSpaceInformation());  // ompl::Exception if unknown
    if (auto p = std::dynamic_pointer_cast<SensorBasedPlanner>(planner)) {
        // The start and goal states connect to their nearest vertex only, as the scene loader connects
        // the start (Scene::startVertex()) and as the CLI's direct runs take the goal vertices, so that
        // `benchmark` and `plan` run the same search from the same vertex.
        p->setConnectCandidates(1);
        p->setGraph(
            std::shared_ptr<const Graph>(&scene.graph(), [](const Graph*) {}),
            [&scene](VertexId v) { return scene.configuration(v); },
            [&scene](const Eigen::VectorXd& q) { return scene.nearestVertex(q); }, scene.dof());
    }
    return planner;
}

}  // namespace sensorplan
