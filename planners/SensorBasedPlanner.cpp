#include "sensorplan/planners/SensorBasedPlanner.h"

#include <limits>
#include <set>
#include <stdexcept>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "sensorplan/graph/JointLattice.h"
#include "sensorplan/graph/SheetGraph.h"
#include "sensorplan/graph/ShuffledGraph.h"
#include "sensorplan/planners/Goals.h"

namespace sensorplan {

namespace ob = ompl::base;

namespace {

/// The arm's force sensor, simulated: a trial motion is one OMPL motion check between the
/// states of two vertices.
class MotionSensor : public Sensor {
  public:
    MotionSensor(std::function<ob::State*(VertexId)> stateOf, const ob::SpaceInformationPtr& si,
                 std::atomic<std::uint64_t>& checks)
        : stateOf_(std::move(stateOf)), si_(si), checks_(checks) {}
    bool tryMove(VertexId from, VertexId to) override {
        ++checks_;
        return si_->checkMotion(stateOf_(from), stateOf_(to));
    }

  private:
    std::function<ob::State*(VertexId)> stateOf_;
    ob::SpaceInformationPtr si_;
    std::atomic<std::uint64_t>& checks_;
};

}  // namespace

SensorBasedPlanner::SensorBasedPlanner(const ob::SpaceInformationPtr& si, Algorithm algorithm, const std::string& name)
    : ob::Planner(si, name), algorithm_(algorithm) {
    specs_.recognizedGoal = ob::GOAL_ANY;  // checked in solve(): states, sampleable regions, coverage
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.directed = false;
    specs_.provingSolutionNonExistence = true;
    specs_.canReportIntermediateSolutions = false;
    specs_.multithreaded = false;

    declareParam<int>("steps_per_joint", this, &SensorBasedPlanner::setStepsPerJoint,
                      &SensorBasedPlanner::getStepsPerJoint, "2:1:4096");
    declareParam<std::string>("marking", this, &SensorBasedPlanner::setMarking, &SensorBasedPlanner::getMarking);
    declareParam<std::string>("preference", this, &SensorBasedPlanner::setPreference,
                              &SensorBasedPlanner::getPreference);
    declareParam<unsigned>("seed", this, &SensorBasedPlanner::setSeed, &SensorBasedPlanner::getSeed);
    declareParam<int>("goal_samples", this, &SensorBasedPlanner::setGoalSamples, &SensorBasedPlanner::getGoalSamples,
                      "1:1:100000");

    addPlannerProgressProperty("moves INTEGER", [this] { return std::to_string(progress_.moves.load()); });
    addPlannerProgressProperty("failed_moves INTEGER", [this] { return std::to_string(progress_.failedMoves.load()); });
    addPlannerProgressProperty("marks INTEGER", [this] { return std::to_string(progress_.marks.load()); });
    addPlannerProgressProperty("motion_checks INTEGER", [this] { return std::to_string(motionChecks_.load()); });
}

SensorBasedPlanner::~SensorBasedPlanner() {
    freeStates();
}

void SensorBasedPlanner::setStepsPerJoint(int steps) {
    if (steps < 2)
        throw ompl::Exception(getName() + ": steps_per_joint must be at least 2, got " + std::to_string(steps));
    steps_ = steps;
    setup_ = false;
}

void SensorBasedPlanner::setMarking(const std::string& marking) {
    try {
        marking_ = parseMarkingKind(marking);
    } catch (const std::invalid_argument& e) {
        throw ompl::Exception(getName() + ": " + e.what());
    }
}

void SensorBasedPlanner::setPreference(const std::string& preference) {
    if (preference != "graph" && preference != "random")
        throw ompl::Exception(getName() + ": unknown preference '" + preference + "' (expected graph or random)");
    randomOrder_ = preference == "random";
    setup_ = false;
}

void SensorBasedPlanner::setSeed(unsigned seed) {
    seed_ = seed;
    setup_ = false;
}

void SensorBasedPlanner::setGoalSamples(int samples) {
    if (samples < 1)
        throw ompl::Exception(getName() + ": goal_samples must be positive, got " + std::to_string(samples));
    goalSamples_ = samples;
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const JointLattice> lattice) {
    if (!lattice) throw ompl::Exception(getName() + ": setGraph(nullptr)");
    userGraph_ = GraphAccess{lattice, [lattice](VertexId v) { return lattice->configuration(v); },
                             [lattice](const Eigen::VectorXd& q) { return lattice->nearest(q); }, lattice->dof()};
    setup_ = false;
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const SheetGraph> sheets) {
    if (!sheets) throw ompl::Exception(getName() + ": setGraph(nullptr)");
    userGraph_ = GraphAccess{sheets, [sheets](VertexId v) { return sheets->configuration(v); },
                             [sheets](const Eigen::VectorXd& q) { return sheets->nearest(q); }, sheets->arm().dof()};
    setup_ = false;
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const Graph> graph,
                                  std::function<Eigen::VectorXd(VertexId)> configuration,
                                  std::function<VertexId(const Eigen::VectorXd&)> nearest, int dof) {
    if (!graph || !configuration || !nearest)
        throw ompl::Exception(getName() + ": setGraph needs a graph and both maps");
    userGraph_ = GraphAccess{std::move(graph), std::move(configuration), std::move(nearest), dof};
    setup_ = false;
}

void SensorBasedPlanner::setup() {
    ob::Planner::setup();
    freeStates();
    mapping_ = std::make_unique<JointSpaceMapping>(si_->getStateSpace());
    if (userGraph_) {
        if (userGraph_->dof != mapping_->dof())
            throw ompl::Exception(getName() + ": the graph has " + std::to_string(userGraph_->dof) +
                                  " joints but the state space has " + std::to_string(mapping_->dof()));
        access_ = *userGraph_;
    } else {
        std::shared_ptr<const JointLattice> lattice;
        try {
            lattice = std::make_shared<JointLattice>(mapping_->limits(), steps_);
        } catch (const std::invalid_argument& e) {
            throw ompl::Exception(getName() + ": cannot build the joint lattice: " + e.what());
        }
        access_ = GraphAccess{lattice, [lattice](VertexId v) { return lattice->configuration(v); },
                              [lattice](const Eigen::VectorXd& q) { return lattice->nearest(q); }, lattice->dof()};
    }
    graph_ = randomOrder_ ? std::make_shared<ShuffledGraph>(access_.graph, seed_) : access_.graph;
}

ob::State* SensorBasedPlanner::stateOf(VertexId v) {
    auto it = states_.find(v);
    if (it != states_.end()) return it->second;
    ob::State* s = si_->allocState();
    mapping_->fromVector(access_.configuration(v), s);
    states_.emplace(v, s);
    return s;
}

void SensorBasedPlanner::freeStates() {
    for (auto& kv : states_) si_->freeState(kv.second);
    states_.clear();
}

void SensorBasedPlanner::clear() {
    ob::Planner::clear();
    freeStates();
    result_ = SearchResult{};
    progress_.moves = 0;
    progress_.failedMoves = 0;
    progress_.marks = 0;
    motionChecks_ = 0;
    coveredCells_ = 0;
    cover_ = false;
    startVertex_ = kNoVertex;
}

ob::PlannerStatus SensorBasedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
    checkValidity();
    clear();
    const ob::State* start = pis_.nextStart();
    if (start == nullptr || !si_->isValid(start)) {
        OMPL_ERROR("%s: the start state is invalid", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    startVertex_ = access_.nearest(mapping_->toVector(start));
    ob::State* startState = stateOf(startVertex_);
    if (!si_->isValid(startState) || !si_->checkMotion(start, startState)) {
        OMPL_ERROR("%s: the start state cannot reach its nearest graph vertex %s", getName().c_str(),
                   graph_->describe(startVertex_).c_str());
        return ob::PlannerStatus::INVALID_START;
    }

    // --- goals
    const ob::GoalPtr& goal = pdef_->getGoal();
    Problem problem;
    std::unordered_map<VertexId, const ob::State*> goalStates;  // exact goal state of each goal vertex
    std::vector<ob::State*> sampled;
    auto addGoalState = [&](const ob::State* g, std::vector<VertexId>& group) {
        if (!si_->isValid(g)) return;
        const VertexId v = access_.nearest(mapping_->toVector(g));
        if (goalStates.count(v)) return;
        ob::State* vs = stateOf(v);
        if (!si_->isValid(vs) || !si_->checkMotion(vs, g)) return;
        goalStates.emplace(v, g);
        group.push_back(v);
    };
    if (auto* cover = dynamic_cast<const CoverageGoal*>(goal.get())) {
        if (!graph_->vertexCount()) {
            OMPL_ERROR(
                "%s: the cover-goal problem needs a graph whose vertices can be enumerated; this one has %llu "
                "ids: use fewer steps_per_joint",
                getName().c_str(), static_cast<unsigned long long>(graph_->idBound()));
            return ob::PlannerStatus::ABORT;
        }
        std::vector<VertexId> all;
        graph_->vertices(all);
        std::vector<std::vector<VertexId>> groups(cover->cellCount());
        for (VertexId v : all)
            if (auto c = cover->taskMap()(access_.configuration(v)); c && *c < groups.size()) groups[*c].push_back(v);
        GoalSet goals;
        for (auto& g : groups)
            if (!g.empty()) goals.addGroup(g);
        problem = Problem::coverGoal(startVertex_, std::move(goals));
        cover_ = true;
    } else {
        std::vector<VertexId> group;
        if (auto* states = dynamic_cast<const ob::GoalStates*>(goal.get())) {
            for (std::size_t i = 0; i < states->getStateCount(); ++i) addGoalState(states->getState(i), group);
        } else if (auto* one = dynamic_cast<const ob::GoalState*>(goal.get())) {
            addGoalState(one->getState(), group);
        } else if (auto* region = dynamic_cast<const ob::GoalSampleableRegion*>(goal.get())) {
            for (int i = 0; i < goalSamples_ && region->canSample(); ++i) {
                sampled.push_back(si_->allocState());
                region->sampleGoal(sampled.back());
                addGoalState(sampled.back(), group);
            }
        } else {
            OMPL_ERROR(
                "%s: unrecognized goal type (use GoalState, GoalStates, a GoalSampleableRegion, TaskSpaceGoal "
                "or CoverageGoal)",
                getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        if (group.empty()) {
            OMPL_ERROR("%s: no goal state is valid and connected to a graph vertex", getName().c_str());
            for (ob::State* s : sampled) si_->freeState(s);
            return ob::PlannerStatus::INVALID_GOAL;
        }
        GoalSet goals;
        goals.addGroup(group);
        problem = Problem::findGoal(startVertex_, std::move(goals));
    }

    // --- search
    MotionSensor sensor([this](VertexId v) { return stateOf(v); }, si_, motionChecks_);
    SearchOptions options;
    options.marking = marking_;
    options.logAttempts = true;  // getPlannerData() exports every edge tried
    options.progress = &progress_;
    options.shouldStop = [&ptc] { return ptc(); };
    result_ = runSearch(algorithm_, *graph_, sensor, std::move(problem), options);
    OMPL_INFORM("%s: %llu moves, %llu failed moves, %llu marks, %llu motion checks", getName().c_str(),
                static_cast<unsigned long long>(result_.moves), static_cast<unsigned long long>(result_.failedMoves),
                static_cast<unsigned long long>(result_.marks), static_cast<unsigned long long>(motionChecks_.load()));

    ob::PlannerStatus status = ob::PlannerStatus::TIMEOUT;
    if (cover_) {
        auto* cover = static_cast<const CoverageGoal*>(goal.get());
        std::set<std::size_t> cells;
        for (VertexId v : result_.trajectory)
            if (auto c = cover->taskMap()(access_.configuration(v))) cells.insert(*c);
        coveredCells_ = cells.size();
    }
    if (!result_.stopped && (result_.reached || cover_)) {
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        path->append(start);
        for (VertexId v : result_.trajectory) path->append(stateOf(v));
        if (result_.reached) path->append(goalStates.at(result_.trajectory.back()));
        pdef_->addSolutionPath(path, false, 0.0, getName());
        status = ob::PlannerStatus::EXACT_SOLUTION;
    } else if (provedUnreachable()) {
        OMPL_INFORM("%s: the goal is unreachable: every path to it is blocked (proved by the search)",
                    getName().c_str());
        status = kUnreachableStatus;
    }
    for (ob::State* s : sampled) si_->freeState(s);
    return status;
}

void SensorBasedPlanner::exportProperties(ob::PlannerData& data) const {
    data.properties["moves INTEGER"] = std::to_string(result_.moves);
    data.properties["failed_moves INTEGER"] = std::to_string(result_.failedMoves);
    data.properties["marks INTEGER"] = std::to_string(result_.marks);
    data.properties["motion_checks INTEGER"] = std::to_string(motionChecks_.load());
    data.properties["goal_unreachable BOOLEAN"] = provedUnreachable() ? "1" : "0";
    data.properties["covered_vertices INTEGER"] = std::to_string(result_.covered);
    if (cover_) data.properties["covered_cells INTEGER"] = std::to_string(coveredCells_);
}

void SensorBasedPlanner::getPlannerData(ob::PlannerData& data) const {
    ob::Planner::getPlannerData(data);
    exportProperties(data);
    // The explored graph: every vertex tried, edges weighted 1 when open and +inf when closed;
    // vertex tag 1 = visited, 0 = only tried.
    std::unordered_map<VertexId, unsigned> index;
    std::set<VertexId> visited(result_.trajectory.begin(), result_.trajectory.end());
    auto vertex = [&](VertexId v) {
        auto it = index.find(v);
        if (it != index.end()) return it->second;
        auto s = states_.find(v);
        if (s == states_.end()) return ob::PlannerData::INVALID_INDEX;
        const unsigned i = v == startVertex_ ? data.addStartVertex(ob::PlannerDataVertex(s->second, visited.count(v)))
                                             : data.addVertex(ob::PlannerDataVertex(s->second, visited.count(v)));
        index.emplace(v, i);
        return i;
    };
    for (VertexId v : result_.trajectory) vertex(v);
    for (const Attempt& a : result_.attempts) {
        const unsigned i = vertex(a.from), j = vertex(a.to);
        if (i == ob::PlannerData::INVALID_INDEX || j == ob::PlannerData::INVALID_INDEX) continue;
        data.addEdge(i, j, ob::PlannerDataEdge(), ob::Cost(a.ok ? 1.0 : std::numeric_limits<double>::infinity()));
    }
    if (result_.reached && !result_.trajectory.empty()) data.markGoalState(states_.at(result_.trajectory.back()));
}

}  // namespace sensorplan
