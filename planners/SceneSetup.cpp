#include "sensorplan/planners/SceneSetup.h"

#include <algorithm>
#include <cctype>
#include <limits>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "sensorplan/Error.h"
#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

/// KPIECE1's projection: the first two joints (or the only one), cells of a twentieth of their range.
class JointProjection : public ob::ProjectionEvaluator {
  public:
    explicit JointProjection(const ob::StateSpacePtr& space)
        : ob::ProjectionEvaluator(space), mapping_(space), dims_(std::min(2, mapping_.dof())) {}
    unsigned int getDimension() const override { return static_cast<unsigned>(dims_); }
    void defaultCellSizes() override {
        cellSizes_.resize(static_cast<std::size_t>(dims_));
        for (int i = 0; i < dims_; ++i) {
            const auto& l = mapping_.limits()[static_cast<std::size_t>(i)];
            cellSizes_[static_cast<std::size_t>(i)] = std::max(1e-6, (l.hi - l.lo) / 20.0);
        }
    }
    void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
        const Eigen::VectorXd q = mapping_.toVector(state);
        for (int i = 0; i < dims_; ++i) projection[i] = q[i];
    }

  private:
    JointSpaceMapping mapping_;
    int dims_;
};

bool isActive(const Scene& scene, int joint) {
    const auto& a = scene.activeJoints();
    return std::find(a.begin(), a.end(), joint) != a.end();
}

}  // namespace

OmplScene makeOmplScene(const Scene& scene, bool cover) {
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
    space->registerDefaultProjection(std::make_shared<JointProjection>(space));

    OmplScene out;
    out.setup = std::make_shared<og::SimpleSetup>(space);
    auto si = out.setup->getSpaceInformation();
    out.checker = std::make_shared<ArmValidityChecker>(si, scene.sharedWorld());
    out.setup->setStateValidityChecker(out.checker);
    si->setStateValidityCheckingResolution(std::min(1.0, scene.resolution() / space->getMaximumExtent()));

    const JointSpaceMapping mapping(space);
    ob::ScopedState<> s(space);
    mapping.fromVector(start, s.get());
    out.setup->setStartState(s);
    if (cover) {
        out.setup->setGoal(std::make_shared<CoverageGoal>(
            si, [&scene](const Eigen::VectorXd& q) { return scene.taskCell(q); }, scene.taskGrid().cellCount()));
    } else if (!scene.hasGoal()) {
        throw InputError(scene.path() + ": the scene has no goal (field 'goal'), so it cannot be planned to");
    } else if (scene.goal().kind == SceneGoal::Kind::Joints) {
        ob::ScopedState<> g(space);
        mapping.fromVector(scene.goal().joints, g.get());
        out.setup->setGoalState(g);
    } else {
        const Eigen::Vector3d point(scene.goal().point.x(), scene.goal().point.y(), 0.0);
        out.setup->setGoal(std::make_shared<TaskSpaceGoal>(si, point, scene.goalConfigurations()));
    }
    return out;
}

const std::vector<std::string>& plannerNames() {
    static const std::vector<std::string> names{"OSP", "PDFS",    "DFS",     "RRT", "RRTConnect",
                                                "PRM", "LazyPRM", "RRTstar", "EST", "KPIECE1"};
    return names;
}

bool isSensorBasedPlanner(const std::string& name) {
    const std::string n = lower(name);
    return n == "osp" || n == "pdfs" || n == "dfs";
}

ob::PlannerPtr makePlanner(const std::string& name, const OmplScene& problem, const Scene& scene) {
    const auto si = problem.setup->getSpaceInformation();
    const std::string n = lower(name);
    if (isSensorBasedPlanner(n)) {
        std::shared_ptr<SensorBasedPlanner> p;
        if (n == "osp") p = std::make_shared<OSP>(si);
        if (n == "pdfs") p = std::make_shared<PDFS>(si);
        if (n == "dfs") p = std::make_shared<DFS>(si);
        std::function<VertexId(const Eigen::VectorXd&)> nearest;
        if (const JointLattice* lattice = scene.lattice()) {
            const std::vector<int> active = scene.activeJoints();
            nearest = [lattice, active](const Eigen::VectorXd& q) {
                Eigen::VectorXd a(static_cast<Eigen::Index>(active.size()));
                for (std::size_t i = 0; i < active.size(); ++i) a[static_cast<Eigen::Index>(i)] = q[active[i]];
                return lattice->nearest(a);
            };
        } else {
            // Sheet graphs are small (thousands of vertices): the nearest by a plain scan.
            auto configs = std::make_shared<std::vector<Eigen::VectorXd>>();
            for (VertexId v = 0; v < scene.graph().idBound(); ++v) configs->push_back(scene.configuration(v));
            const std::vector<JointLimits> limits = scene.limits();
            nearest = [configs, limits](const Eigen::VectorXd& q) {
                VertexId best = kNoVertex;
                double bestD = std::numeric_limits<double>::infinity();
                for (std::size_t v = 0; v < configs->size(); ++v) {
                    const double d = jointDistance(limits, q, (*configs)[v]);
                    if (d < bestD) bestD = d, best = v;
                }
                return best;
            };
        }
        p->setGraph(
            std::shared_ptr<const Graph>(&scene.graph(), [](const Graph*) {}),
            [&scene](VertexId v) { return scene.configuration(v); }, nearest, scene.dof());
        return p;
    }
    if (n == "rrt") return std::make_shared<og::RRT>(si);
    if (n == "rrtconnect") return std::make_shared<og::RRTConnect>(si);
    if (n == "prm") return std::make_shared<og::PRM>(si);
    if (n == "lazyprm") return std::make_shared<og::LazyPRM>(si);
    if (n == "rrtstar") return std::make_shared<og::RRTstar>(si);
    if (n == "est") return std::make_shared<og::EST>(si);
    if (n == "kpiece1") {
        auto k = std::make_shared<og::KPIECE1>(si);
        k->setProjectionEvaluator(std::make_shared<JointProjection>(si->getStateSpace()));
        return k;
    }
    std::string known;
    for (const auto& k : plannerNames()) known += (known.empty() ? "" : ", ") + k;
    throw InputError("unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace sensorplan
