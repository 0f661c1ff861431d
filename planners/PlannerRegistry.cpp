#include "sensorplan/planners/PlannerRegistry.h"

#include <algorithm>
#include <memory>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Exception.h>

#include "sensorplan/core/Text.h"
#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/DStarLite.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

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

template <class P>
ob::PlannerAllocator plain() {
    return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si); };
}

std::vector<PlannerEntry> makeRegistry() {
    // name, agent (ours) or none (OMPL's), find-goal, cover-goal, description, allocator
    std::vector<PlannerEntry> r;
    r.push_back({"OSP", Algorithm::Osp, true, true,
                 "optimistic shortest path: assumes unknown edges open, replans when a move fails (ch. 5.4)",
                 plain<OSP>()});
    r.push_back(
        {"PDFS", Algorithm::Pdfs, true, true,
         "pruned depth-first search: marks through unvisited vertices only, back-steps along its trunk (ch. 5.5)",
         plain<PDFS>()});
    r.push_back({"DFS", Algorithm::Dfs, true, false,
                 "depth-first search without pruning, the baseline of P-DFS (ch. 7.3)", plain<DFS>()});
    r.push_back({"PDFS-FORGET", Algorithm::PdfsForget, false, true,
                 "P-DFS forgetting its tree whenever a goal is found, cover-goal only (ch. 7.4.5, fig. 7-21)",
                 [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
                     return std::make_shared<SensorBasedPlanner>(si, Algorithm::PdfsForget, "PDFS-FORGET");
                 }});
    r.push_back({"DStarLite", Algorithm::DStarLite, true, true,
                 "D* Lite (Koenig & Likhachev 2002): incremental heuristic search, OSP's baseline; ignores marking",
                 plain<DStarLite>()});
    r.push_back({"RRT", std::nullopt, true, false, "OMPL's rapidly-exploring random tree", plain<og::RRT>()});
    r.push_back({"RRTConnect", std::nullopt, true, false, "OMPL's bidirectional RRT", plain<og::RRTConnect>()});
    r.push_back({"PRM", std::nullopt, true, false, "OMPL's probabilistic roadmap", plain<og::PRM>()});
    r.push_back({"LazyPRM", std::nullopt, true, false, "OMPL's roadmap checking edges only on the candidate path",
                 plain<og::LazyPRM>()});
    r.push_back({"RRTstar", std::nullopt, true, false, "OMPL's asymptotically optimal RRT*", plain<og::RRTstar>()});
    r.push_back({"EST", std::nullopt, true, false, "OMPL's expansive space trees", plain<og::EST>()});
    r.push_back({"KPIECE1", std::nullopt, true, false,
                 "OMPL's KPIECE1, projecting onto the first two joints (cells of 1/20 of their range)",
                 [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
                     auto k = std::make_shared<og::KPIECE1>(si);
                     k->setProjectionEvaluator(makeJointProjection(si->getStateSpace()));
                     return k;
                 }});
    return r;
}

}  // namespace

ob::ProjectionEvaluatorPtr makeJointProjection(const ob::StateSpacePtr& space) {
    return std::make_shared<JointProjection>(space);
}

const std::vector<PlannerEntry>& plannerRegistry() {
    static const std::vector<PlannerEntry> registry = makeRegistry();
    return registry;
}

const PlannerEntry* findPlanner(const std::string& name) {
    const std::string n = toLower(name);
    for (const PlannerEntry& e : plannerRegistry())
        if (toLower(e.name) == n) return &e;
    return nullptr;
}

std::string plannerNameList() {
    std::string names;
    for (const PlannerEntry& e : plannerRegistry()) names += (names.empty() ? "" : ", ") + e.name;
    return names;
}

std::string plannerNameList(ProblemKind kind) {
    std::string names;
    for (const PlannerEntry& e : plannerRegistry())
        if (e.accepts(kind)) names += (names.empty() ? "" : ", ") + e.name;
    return names;
}

ob::PlannerPtr allocatePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
    const PlannerEntry* e = findPlanner(name);
    if (!e) throw ompl::Exception("unknown planner '" + name + "' (known: " + plannerNameList() + ")");
    return e->allocate(si);
}

}  // namespace sensorplan
