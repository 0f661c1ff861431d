#include "sensorplan/planners/SensorBasedPlanner.h"

#include <cmath>
#include <stdexcept>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/util/Exception.h>

#include "CarLattice.h"
#include "CheckedParams.h"
#include "Connection.h"
#include "DirectedSearch.h"
#include "MemoryBudget.h"
#include "MotionSensor.h"
#include "QueryOutput.h"
#include "VertexStates.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/graph/ShuffledGraph.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/PathMerging.h"
#include "sensorplan/planners/ThrottledStop.h"
#include "sensorplan/search/Knowledge.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

SensorBasedPlanner::SensorBasedPlanner(const ob::SpaceInformationPtr& si, Algorithm algorithm, const std::string& name)
    : ob::Planner(si, name), algorithm_(algorithm) {
    specs_.recognizedGoal = ob::GOAL_ANY;  // checked in solve(): states, sampleable regions, coverage
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.directed = false;
    specs_.provingSolutionNonExistence = true;
    specs_.canReportIntermediateSolutions = false;
    specs_.multithreaded = false;

    using P = SensorBasedPlanner;
    declareParam<int>("steps_per_joint", this, &P::setStepsPerJoint, &P::getStepsPerJoint,
                      std::to_string(kStepsFromSpace) + ":1:" + std::to_string(kMaxSteps));
    declareParam<int>("memory_budget", this, &P::setMemoryBudget, &P::getMemoryBudget,
                      std::to_string(kMinMemoryBudgetMiB) + ":1:" + std::to_string(kMaxMemoryBudgetMiB));
    declareParam<bool>("anchor_lattice", this, &P::setAnchorLattice, &P::getAnchorLattice, "0,1");
    declareParam<std::string>("marking", this, &P::setMarking, &P::getMarking, markingRangeSuggestion());
    declareParam<std::string>("preference", this, &P::setPreference, &P::getPreference, "graph,random");
    declareParam<std::string>("tie_order", this, &P::setTieOrder, &P::getTieOrder, "auto,graph,straight");
    declareParam<unsigned>("seed", this, &P::setSeed, &P::getSeed);
    declareParam<int>("goal_samples", this, &P::setGoalSamples, &P::getGoalSamples, "1:1:100000");
    declareParam<int>("connect_candidates", this, &P::setConnectCandidates, &P::getConnectCandidates, "1:1:100000");
    declareParam<std::string>("solution", this, &P::setSolution, &P::getSolution, "known_shortest,executed");
    checkParams(*this);  // whole values only; a refused one makes setParam() return false

    addPlannerProgressProperty("moves INTEGER", [this] { return std::to_string(progress_.moves.load()); });
    addPlannerProgressProperty("failed_moves INTEGER", [this] { return std::to_string(progress_.failedMoves.load()); });
    addPlannerProgressProperty("marks INTEGER", [this] { return std::to_string(progress_.marks.load()); });
    addPlannerProgressProperty("motion_checks INTEGER", [this] { return std::to_string(motionChecks_.load()); });
}

SensorBasedPlanner::~SensorBasedPlanner() {
    forgetQuery();
}

void SensorBasedPlanner::setStepsPerJoint(int steps) {
    if (steps != kStepsFromSpace && (steps < kMinSteps || steps > kMaxSteps))
        throw ompl::Exception(getName() + ": steps_per_joint must be " + std::to_string(kStepsFromSpace) +
                              " (from the space) or in " + std::to_string(kMinSteps) + ".." +
                              std::to_string(kMaxSteps) + ", got " + std::to_string(steps));
    if (steps != steps_) setup_ = false;
    steps_ = steps;
}

void SensorBasedPlanner::requireIn(const char* key, int value, int lo, int hi, const char* unit) const {
    if (value < lo || value > hi)
        throw ompl::Exception(getName() + ": " + key + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) +
                              unit + ", got " + std::to_string(value));
}

void SensorBasedPlanner::setMemoryBudget(int mebibytes) {
    requireIn("memory_budget", mebibytes, kMinMemoryBudgetMiB, kMaxMemoryBudgetMiB, " MiB");
    memoryBudgetMiB_ = mebibytes;
}

void SensorBasedPlanner::setAnchorLattice(bool anchor) {
    if (anchor != anchor_) setup_ = false;
    anchor_ = anchor;
}

void SensorBasedPlanner::setMarking(const std::string& marking) {
    const Parsed<MarkingKind> kind = parseMarkingKind(marking);  // the one name table of markings
    if (!kind) throw ompl::Exception(getName() + ": " + kind.reason);
    marking_ = *kind.value;
}

void SensorBasedPlanner::setPreference(const std::string& preference) {
    if (preference != "graph" && preference != "random")
        throw ompl::Exception(getName() + ": unknown preference '" + preference + "' (expected graph or random)");
    randomOrder_ = preference == "random";
    setup_ = false;
}

void SensorBasedPlanner::setTieOrder(const std::string& order) {
    const std::optional<TieOrder> parsed = parseTieOrder(order);
    if (!parsed)
        throw ompl::Exception(getName() + ": unknown tie_order '" + order + "' (expected auto, graph or straight)");
    if (*parsed != tieOrder_) setup_ = false;
    tieOrder_ = *parsed;
}

void SensorBasedPlanner::setGoalSamples(int samples) {
    requireIn("goal_samples", samples, 1, 100000);
    goalSamples_ = samples;
}

void SensorBasedPlanner::setConnectCandidates(int candidates) {
    requireIn("connect_candidates", candidates, 1, 100000);
    connectCandidates_ = candidates;
}

void SensorBasedPlanner::setSolution(const std::string& solution) {
    if (solution != "known_shortest" && solution != "executed")
        throw ompl::Exception(getName() + ": unknown solution '" + solution +
                              "' (expected known_shortest or executed)");
    solution_ = solution == "executed" ? SolutionKind::Executed : SolutionKind::KnownShortest;
}

std::optional<Eigen::VectorXd> SensorBasedPlanner::firstStart() const {
    if (!pdef_ || pdef_->getStartStateCount() == 0) return std::nullopt;
    return mapping_->toVector(pdef_->getStartState(0));
}

double SensorBasedPlanner::carSpacing() const {
    // A forward-only car's lattice is anchored at the goal's heading (headingOfGoal): off the axes.
    return anchor_ && directedKnowledge(algorithm_, symmetric_) ? kCarSpacingOffAxis : kCarSpacing;
}

std::vector<int> SensorBasedPlanner::latticeSteps() const {
    if (!mapping_) throw ompl::Exception(getName() + ": latticeSteps() needs setup() first");
    const std::optional<Eigen::VectorXd> start = firstStart();
    return sensorplan::latticeSteps(si_->getStateSpace(), *mapping_, steps_,
                                    start && start->allFinite() ? *start : limitsCentre(mapping_->limits()),
                                    carSpacing());
}

void SensorBasedPlanner::setup() {
    ob::Planner::setup();
    setup_ = false;  // until the graph stands: a setup() that throws leaves the planner not set up
    latticeError_.clear();
    forgetQuery();
    forgetLearnt();
    states_.reset();  // it refers to the mapping
    graph_.reset();
    lattice_.reset();
    mapping_.reset();
    mapping_ = std::make_unique<JointSpaceMapping>(si_->getStateSpace());  // refuses SE3, SO3, ...
    symmetric_ = symmetricInterpolation(si_->getStateSpace().get());
    std::vector<double> wrapAnchors;  // none on a user's graph and a car's lattice
    if (userGraph_) {
        if (userGraph_->dof != mapping_->dof())
            throw ompl::Exception(getName() + ": the graph has " + std::to_string(userGraph_->dof) +
                                  " joints but the state space has " + std::to_string(mapping_->dof()));
        access_ = *userGraph_;
    } else {
        // Ids must fit the lattice's numbering. Neither thrown nor logged here (SimpleSetup::solve()
        // calls setup() and then solve()): solve() says the reason and returns ABORT.
        const std::vector<int> steps = latticeSteps();  // sized once, for the check and the lattice
        const bool car = carLattice(si_->getStateSpace(), *mapping_, steps_);
        const CarLatticeSize carSize =
            car ? carLatticeSize(si_->getStateSpace(), *mapping_, carSpacing()) : CarLatticeSize{};
        latticeError_ = latticeTooLarge(steps_, steps);
        latticeRefusal_ = StopReason::LatticeTooLarge;
        if (latticeError_.empty() && !carSize.refused.empty()) {
            latticeError_ = carSize.refused;  // a problem the car's lattice cannot search
            latticeRefusal_ = StopReason::BadInput;
        }
        if (!latticeError_.empty()) {
            setup_ = true;
            return;
        }
        if (!carSize.note.empty()) OMPL_WARN("%s: %s", getName().c_str(), carSize.note.c_str());
        std::optional<Eigen::VectorXd> start = anchor_ ? firstStart() : std::nullopt;
        if (start && car && directedKnowledge(algorithm_, symmetric_)) headingOfGoal(pdef_, *mapping_, *start);
        const auto lattice = anchoredLattice(*mapping_, steps, start ? &*start : nullptr, getName());
        access_ = car ? accessOf(std::make_shared<CarLattice>(lattice, carTurningRadius(si_->getStateSpace()),
                                                              carSize.turnCells),
                                 lattice->dof())
                      : accessOf(lattice, lattice->dof());
        if (!car) lattice_ = lattice;                  // ordered per query (orderTies)
        if (!car) wrapAnchors = so2Anchors(*lattice);  // SO2 vertex states kept off OMPL's wrap (VertexStates.h)
    }
    states_ = std::make_unique<VertexStates>(si_, *mapping_, access_.configuration, getName(), std::move(wrapAnchors));
    // One configuration read before any solve: a map giving vectors of another length than the
    // space's joints is refused here, naming both (every later read is checked by VertexStates).
    if (userGraph_ && access_.graph->isVertex(0)) states_->configuration(0);
    graph_ = randomOrder_ ? std::make_shared<ShuffledGraph>(access_.graph, seed_) : access_.graph;
    setup_ = true;
}

void SensorBasedPlanner::forgetLearnt() {
    knowledge_.reset();
    if (states_) states_->clear();
    failedFrom_.clear();
}

void SensorBasedPlanner::forgetQuery() {
    result_ = SearchResult{};
    progress_.moves = progress_.failedMoves = progress_.marks = motionChecks_ = 0;
    coveredCells_ = mergeChecks_ = 0;
    overBudget_ = cover_ = false;
    startVertex_ = goalVertex_ = kNoVertex;
    if (startState_) si_->freeState(startState_);
    if (goalState_) si_->freeState(goalState_);
    startState_ = goalState_ = nullptr;
    executed_.reset();
    stopReason_ = StopReason::None;
}

void SensorBasedPlanner::clear() {
    ob::Planner::clear();
    forgetQuery();
    forgetLearnt();
}

void SensorBasedPlanner::clearQuery() {
    ob::Planner::clear();  // the input states only (OMPL's clearQuery() would call our clear())
    forgetQuery();
}

std::uint64_t SensorBasedPlanner::knownEdges() const {
    return knowledge_ ? knowledge_->knownEdgeCount() : 0;
}

ob::PlannerStatus SensorBasedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
    // OMPL's planners are not re-entrant: a second solve() while one runs is refused, touching nothing.
    if (solving_.exchange(true)) {
        OMPL_ERROR("%s: solve() is already running on this planner in another thread; refused", getName().c_str());
        return ob::PlannerStatus::ABORT;
    }
    const std::shared_ptr<void> running(nullptr, [this](void*) { solving_ = false; });
    checkValidity();
    forgetQuery();
    const std::string refused = !latticeError_.empty()                ? latticeError_
                                : pdef_->getSpaceInformation() != si_ ? "the problem definition was made for another "
                                                                        "SpaceInformation than the planner's"
                                                                      : "";
    if (!refused.empty()) {
        OMPL_ERROR("%s: %s", getName().c_str(), refused.c_str());
        stopReason_ = latticeError_.empty() ? StopReason::BadInput : latticeRefusal_;
        return ob::PlannerStatus::ABORT;
    }
    // OMPL's optimizing planners honour the objective; these do not, and a user of OptimalPlanning's
    // pattern should hear it once (specs().optimizingPaths alone says nothing at the call).
    if (!objectiveSaid_ && pdef_->hasOptimizationObjective()) {
        objectiveSaid_ = true;
        const std::string name = pdef_->getOptimizationObjective()->getDescription();  // empty for a weighted one
        const std::string named = name.empty() ? std::string() : " (" + name + ")";
        OMPL_WARN(
            "%s: the problem's optimization objective%s is not optimized: the path returned is the "
            "shortest through the motions the search verified (solution = %s), whatever the objective "
            "or its cost threshold",
            getName().c_str(), named.c_str(), getSolution().c_str());
    }
    try {
        const ob::PlannerStatus status = solveQuery(ptc);
        stopReason_ = stopReasonOf(status, overBudget_, provedUnreachable());
        return status;
    } catch (const ompl::Exception& e) {
        // A user's graph with a neighbour outside its id bound, or a configuration of the wrong
        // length or not finite (CheckedGraph, VertexStates): bad input, not a crash. What was
        // learnt on it is dropped with the query.
        OMPL_ERROR("%s: %s", getName().c_str(), e.what());
        forgetQuery();
        forgetLearnt();
        stopReason_ = StopReason::BadInput;
        return ob::PlannerStatus::ABORT;
    }
}

void SensorBasedPlanner::orderTies() {
    // Only while nothing is learnt: Knowledge indexes edges by their place in the neighbour order.
    if (knowledge_ || !lattice_ || randomOrder_) return;
    graph_ = tieOrdered(lattice_, resolveTieOrder(tieOrder_, algorithm_, *lattice_), *mapping_, pdef_.get());
}

ob::PlannerStatus SensorBasedPlanner::solveQuery(const ob::PlannerTerminationCondition& ptc) {
    pis_.restart();  // a repeated solve() on the same problem definition sees its start again
    orderTies();
    GraphConnector connector(si_, *graph_, access_.nearest, *mapping_, *states_, connectCandidates_, getName());
    // A directed search: every candidate that joins a goal state is a goal vertex (kEveryCandidate).
    if (directedKnowledge(algorithm_, symmetric_)) connector.setGoalReach(kEveryCandidate);
    const ob::State* start = nullptr;
    if (const auto refused = connectStart(connector, pis_, *pdef_, start, startVertex_)) return *refused;
    startState_ = si_->cloneState(start);
    if (!knowledge_) knowledge_ = std::make_unique<Knowledge>(*graph_, directedKnowledge(algorithm_, symmetric_));
    GoalPose pose(si_);
    if (const auto ended = poseGoals(connector, *pdef_, ptc, goalSamples_, startVertex_, pose)) {
        if (pose.everyGoalInvalid) {
            result_.unreachable = true;
            result_.trajectory.push_back(startVertex_);
        }
        // Stopped while the goals were being built: the arm stands on its start vertex and the
        // search never ran, so the result says stopped (it proved nothing).
        if (*ended == ob::PlannerStatus::TIMEOUT) {
            result_.stopped = true;
            result_.trajectory = {startVertex_};
        }
        return *ended;
    }
    cover_ = pose.cover;
    runAgent(ptc, std::move(pose.problem));
    return finishQuery(pose, ptc);
}

void SensorBasedPlanner::runAgent(const ob::PlannerTerminationCondition& ptc, Problem problem) {
    // The search goes on from what earlier queries learnt.
    MotionSensor sensor(*states_, si_, !symmetric_ && !knowledge_->directed(), motionChecks_,
                        longestCarMotion(access_.graph.get()));
    MemoryBudget budget(static_cast<std::uint64_t>(memoryBudgetMiB_) << 20);
    const ob::PlannerTerminationCondition stop = budget.stopWith(ptc);
    SearchOptions options;
    options.marking = marking_;
    options.logAttempts = true;  // pictures and the failed-attempt tags of getPlannerData()
    options.progress = &progress_;
    options.shouldStop = ThrottledStop([&stop] { return stop(); });  // asked at most every 0.1 ms
    options.knowledge = knowledge_.get();
    // Directed knowledge, find-goal: a dead end is no proof yet (restartAtDeadEnds(); a cover-goal
    // agent starts again by itself).
    const bool restartable = knowledge_->directed() && problem.kind == ProblemKind::FindGoal;
    Problem fromStart = restartable ? problem : Problem{};
    result_ = runSearch(algorithm_, *graph_, sensor, std::move(problem), options);
    if (restartable)
        result_ = restartAtDeadEnds(
            std::move(result_), std::move(fromStart), startVertex_,
            [&] {
                return GraphConnector(si_, *graph_, access_.nearest, *mapping_, *states_, connectCandidates_, getName())
                    .connectAll(startState_, GraphConnector::Direction::FromState, kEveryCandidate);
            },
            [&](Problem p) { return runSearch(algorithm_, *graph_, sensor, std::move(p), options); });
    overBudget_ = budget.exceeded();
    if (overBudget_)
        OMPL_ERROR(
            "%s: stopped at memory_budget = %d MiB: the process's resident memory grew by %llu MiB while the search "
            "ran (%llu moves on a graph of %llu ids; other threads' growth counts too); use fewer steps_per_joint or "
            "a larger memory_budget",
            getName().c_str(), memoryBudgetMiB_, static_cast<unsigned long long>(budget.grownBytes() >> 20),
            static_cast<unsigned long long>(result_.moves), static_cast<unsigned long long>(graph_->idBound()));
    for (const Attempt& a : result_.attempts)
        if (!a.ok) ++failedFrom_[a.from];
    OMPL_INFORM("%s: %llu moves, %llu failed moves, %llu marks, %llu motion checks", getName().c_str(),
                static_cast<unsigned long long>(result_.moves), static_cast<unsigned long long>(result_.failedMoves),
                static_cast<unsigned long long>(result_.marks), static_cast<unsigned long long>(motionChecks_.load()));
}

ob::PlannerStatus SensorBasedPlanner::finishQuery(const GoalPose& pose, const ob::PlannerTerminationCondition& ptc) {
    if (result_.reached) {
        goalVertex_ = result_.trajectory.back();
        goalState_ = si_->cloneState(pose.states.at(goalVertex_));
    }
    executed_ = statePath(si_, startState_, result_.trajectory, *states_, goalState_);
    if (cover_)
        coveredCells_ =
            sensorplan::coveredCells(static_cast<const CoverageGoal&>(*pdef_->getGoal()), result_.trajectory, *states_);
    if (!result_.stopped && (result_.reached || cover_)) {
        og::PathGeometricPtr path = executed_;
        // On a car's lattice the edges between visited vertices on the way are verified first
        // (verifiedShortestPath(): P-DFS's tree branch wanders).
        const double longest = longestCarMotion(access_.graph.get());
        const auto known = [&] {
            if (!std::isfinite(longest)) return knowledge_->shortestOpenPath(startVertex_, goalVertex_);
            MotionSensor sensor(*states_, si_, !symmetric_ && !knowledge_->directed(), motionChecks_, longest);
            const auto length = [this](VertexId a, VertexId b) { return si_->distance((*states_)(a), (*states_)(b)); };
            return verifiedShortestPath(*knowledge_, sensor, startVertex_, goalVertex_, length,
                                        [&ptc] { return ptc(); });
        };
        if (result_.reached && solution_ == SolutionKind::KnownShortest)
            path = statePath(si_, startState_, known(), *states_, goalState_);
        pdef_->addSolutionPath(mergeStraightRuns(si_, *mapping_, *path, &mergeChecks_), false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    if (overBudget_) return ob::PlannerStatus::ABORT;
    if (provedUnreachable()) {
        informUnreachable(getName(), userGraph_.has_value(), !symmetric_ && !knowledge_->directed());
        return kUnreachableStatus;
    }
    return ob::PlannerStatus::TIMEOUT;
}

void SensorBasedPlanner::getPlannerData(ob::PlannerData& data) const {
    ob::Planner::getPlannerData(data);
    addQueryProperties(data, result_, provedUnreachable(), stopReason_, {motionChecks_.load(), mergeChecks_},
                       executed_.get(), failedFrom_, knownEdges(),
                       cover_ ? std::optional<std::uint64_t>(coveredCells_) : std::nullopt);
    if (knowledge_)
        addKnownGraph(data, *knowledge_, *states_, failedFrom_, QueryEnd{startState_, startVertex_},
                      QueryEnd{goalState_, goalVertex_}, symmetric_);
}

}  // namespace sensorplan
