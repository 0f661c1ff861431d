#include "Connection.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <thread>
#include <unordered_set>

#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

#include "sensorplan/cspace/ConfigurationGraph.h"
#include "sensorplan/planners/Goals.h"
#include "sensorplan/planners/JointSpaceMapping.h"

namespace sensorplan {

namespace ob = ompl::base;

namespace {

/// The graph searched, in the space's joints, as a ConfigurationGraph: the cover goals are grouped
/// by the one implementation, ConfigurationGraph::taskGroups.
class SearchedGraph final : public ConfigurationGraph {
  public:
    explicit SearchedGraph(const GraphConnector& c) : c_(c), limits_(c.mapping().limits()) {}

    int dof() const override { return static_cast<int>(limits_.size()); }
    const std::vector<JointLimits>& limits() const override { return limits_; }
    Eigen::VectorXd configuration(VertexId v) const override { return c_.states().configuration(v); }
    VertexId nearest(const Eigen::VectorXd& q) const override { return c_.nearest()(q); }
    void neighbors(VertexId v, std::vector<VertexId>& out) const override { c_.graph().neighbors(v, out); }
    std::uint64_t idBound() const override { return c_.graph().idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return c_.graph().vertexCount(); }
    bool isVertex(VertexId v) const override { return c_.graph().isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { c_.graph().vertices(out); }
    std::string describe(VertexId v) const override { return c_.graph().describe(v); }

  private:
    const GraphConnector& c_;
    std::vector<JointLimits> limits_;
};

}  // namespace

std::string GraphConnector::unusable(const ob::State* state) const {
    if (state == nullptr) return "no state";
    if (!mapping_.toVector(state).allFinite()) return "a joint value is not finite";
    if (!si_->satisfiesBounds(state)) return "it is outside the state space's bounds";
    return "";
}

VertexId GraphConnector::connect(const ob::State* state, Direction direction) const {
    const std::vector<VertexId> joined = connectAll(state, direction, 0.0);
    return joined.empty() ? kNoVertex : joined.front();
}

std::vector<VertexId> GraphConnector::connectAll(const ob::State* state, Direction direction, double reach) const {
    VertexId nearest = kNoVertex;
    try {
        nearest = nearest_(mapping_.toVector(state));
    } catch (const std::exception& e) {
        OMPL_ERROR("%s: no graph vertex near a %s state: %s", name(),
                   direction == Direction::FromState ? "start" : "goal", e.what());
        return {};
    }
    if (nearest == kNoVertex || !graph_.isVertex(nearest)) return {};
    // Candidates: the nearest vertex and the graph around it, breadth-first, tried nearest first.
    const std::size_t limit = static_cast<std::size_t>(candidates_);
    std::vector<VertexId> candidates{nearest};
    std::unordered_set<VertexId> seen{nearest};
    std::vector<VertexId> nbrs;
    for (std::size_t i = 0; i < candidates.size() && candidates.size() < limit; ++i) {
        graph_.neighbors(candidates[i], nbrs);
        for (VertexId w : nbrs)
            if (candidates.size() < limit && seen.insert(w).second) candidates.push_back(w);
    }
    const bool from = direction == Direction::FromState;
    std::vector<std::pair<double, VertexId>> order;
    order.reserve(candidates.size());
    for (VertexId v : candidates) {
        ob::State* vs = states_(v);
        order.emplace_back(from ? si_->distance(state, vs) : si_->distance(vs, state), v);
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<VertexId> joined;
    for (const auto& [d, v] : order) {
        if (!joined.empty() && !(d <= reach)) break;  // the first joined, then those within reach
        ob::State* vs = states_(v);
        // A start is valid when it gets here (connectStart), and so is a vertex equal to it (the
        // lattice anchored at the start): checked once. A goal state's vertex is checked here.
        const bool ok = (from && si_->equalStates(state, vs)) ||
                        (si_->isValid(vs) && (si_->equalStates(state, vs) ||
                                              (from ? si_->checkMotion(state, vs) : si_->checkMotion(vs, state))));
        if (!ok) continue;
        joined.push_back(v);
        if (!(reach > 0)) break;
    }
    return joined;
}

std::optional<ob::PlannerStatus> connectStart(const GraphConnector& c, ob::PlannerInputStates& pis,
                                              const ob::ProblemDefinition& pdef, const ob::State*& start,
                                              VertexId& vertex) {
    start = pis.nextStart();
    if (start == nullptr) {
        // PlannerInputStates dropped every start state (out of bounds or invalid) or there is none.
        const unsigned count = pdef.getStartStateCount();
        std::string why = count == 0 ? "the problem has no start state" : "";
        for (unsigned i = 0; i < count; ++i) {
            std::string reason = c.unusable(pdef.getStartState(i));
            if (reason.empty()) reason = "in collision";  // in bounds, so the validity checker refused it
            why += (i ? "; " : "") +
                   (count == 1 ? std::string("the start state") : "start state " + std::to_string(i)) +
                   " is invalid (" + reason + ")";
        }
        OMPL_ERROR("%s: There are no valid initial states: %s", c.name(), why.c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    // nextStart() passed only a start within bounds that the validity checker accepted: its one
    // collision check. What it does not test (a joint value that is not finite) costs none.
    if (const std::string why = c.unusable(start); !why.empty()) {
        OMPL_ERROR("%s: the start state is invalid (%s)", c.name(), why.c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    vertex = c.connect(start, GraphConnector::Direction::FromState);
    if (vertex == kNoVertex) {
        OMPL_ERROR(
            "%s: the start state connects to none of the %d graph vertices nearest to it (each is invalid or the "
            "motion to it is not); try more steps_per_joint or connect_candidates",
            c.name(), c.candidates());
        return ob::PlannerStatus::INVALID_START;
    }
    return std::nullopt;
}

std::optional<ob::PlannerStatus> poseGoals(const GraphConnector& c, const ob::ProblemDefinition& pdef,
                                           const ob::PlannerTerminationCondition& ptc, int samples, VertexId start,
                                           GoalPose& pose) {
    const ob::Goal* goal = pdef.getGoal().get();
    const ob::SpaceInformationPtr& si = c.si();
    if (auto* cover = dynamic_cast<const CoverageGoal*>(goal)) {
        if (!c.graph().vertexCount()) {
            OMPL_ERROR(
                "%s: the cover-goal problem needs a graph whose vertices can be enumerated; this one has %llu "
                "ids: use fewer steps_per_joint",
                c.name(), static_cast<unsigned long long>(c.graph().idBound()));
            return ob::PlannerStatus::ABORT;
        }
        // FK over every vertex: the termination condition is polled as it goes.
        const SearchedGraph searched(c);
        const std::optional<TaskGroups> groups =
            searched.taskGroups(cover->taskMap(), cover->cellCount(), [&ptc] { return ptc(); });
        if (!groups) return ob::PlannerStatus::TIMEOUT;
        pose.problem = Problem::coverGoal(start, GoalSet::fromGroups(groups->groups()));
        pose.cover = true;
        return std::nullopt;
    }

    std::vector<VertexId> group;
    std::size_t seen = 0, invalid = 0, unusableGoals = 0;
    std::string whyUnusable;
    bool complete = false;  // every goal state is known (not samples of a region)
    auto add = [&](const ob::State* g) {
        ++seen;
        if (const std::string why = c.unusable(g); !why.empty()) {
            // Not a goal the arm could be at: no claim either way about reaching it.
            ++unusableGoals;
            whyUnusable = why;
            return;
        }
        if (!si->isValid(g)) {
            ++invalid;
            return;
        }
        for (VertexId v : c.connectAll(g, GraphConnector::Direction::ToState, c.goalReach())) {
            if (pose.states.count(v)) continue;
            pose.states.emplace(v, g);
            group.push_back(v);
        }
    };
    if (auto* states = dynamic_cast<const ob::GoalStates*>(goal)) {
        auto* lazy = dynamic_cast<const ob::GoalLazySamples*>(goal);
        while (lazy && lazy->getStateCount() == 0 && lazy->isSampling() && !ptc())
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        complete = lazy == nullptr;
        // Each goal state costs up to connect_candidates motion checks: the termination condition
        // is polled between them.
        for (std::size_t i = 0; i < states->getStateCount(); ++i) {
            if (ptc()) return ob::PlannerStatus::TIMEOUT;
            add(states->getState(i));
        }
    } else if (auto* one = dynamic_cast<const ob::GoalState*>(goal)) {
        complete = true;
        add(one->getState());
    } else if (auto* region = dynamic_cast<const ob::GoalSampleableRegion*>(goal)) {
        for (int i = 0; i < samples && region->canSample() && !ptc(); ++i) {
            pose.sampled.push_back(si->allocState());
            region->sampleGoal(pose.sampled.back());
            add(pose.sampled.back());
        }
    } else {
        OMPL_ERROR(
            "%s: unrecognized goal type (use GoalState, GoalStates, a GoalSampleableRegion, TaskSpaceGoal or "
            "CoverageGoal)",
            c.name());
        return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    }
    if (group.empty()) {
        if (unusableGoals > 0 && unusableGoals + invalid == seen) {
            OMPL_ERROR("%s: %zu of the %zu goal states are invalid: %s", c.name(), unusableGoals, seen,
                       whyUnusable.c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (complete && seen > 0 && invalid == seen) {
            // Every goal state is itself in collision (or out of bounds): no path can end there. A
            // warning, as a start in collision is an error: at OMPL's LOG_WARN a user saw INVALID_GOAL
            // with no reason. A threshold (GoalState::setThreshold) makes a region around the states
            // whose free part is never searched here: no proof then.
            const auto* region = dynamic_cast<const ob::GoalRegion*>(goal);
            const double threshold = region ? region->getThreshold() : 0.0;
            if (threshold > std::numeric_limits<double>::epsilon()) {
                OMPL_WARN(
                    "%s: every goal state (%zu) is invalid (the validity checker refuses it); the states within "
                    "the goal's threshold %g of it are not searched (these planners reach goal states, not "
                    "their threshold regions): give a valid goal state",
                    c.name(), seen, threshold);
                return ob::PlannerStatus::INVALID_GOAL;
            }
            OMPL_WARN(
                "%s: every goal state (%zu) is invalid (the validity checker refuses it): the goal is "
                "unreachable",
                c.name(), seen);
            pose.everyGoalInvalid = true;
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (ptc()) return ob::PlannerStatus::TIMEOUT;
        if (seen == 0)
            OMPL_ERROR(
                "%s: the goal has no states (a GoalLazySamples whose sampling ended without one, an empty "
                "GoalStates, or a region that cannot sample)",
                c.name());
        else
            OMPL_ERROR(
                "%s: no goal state is valid and connected to one of the %d graph vertices nearest to it by a "
                "valid motion",
                c.name(), c.candidates());
        return ob::PlannerStatus::INVALID_GOAL;
    }
    GoalSet goals;
    goals.addGroup(group);
    pose.problem = Problem::findGoal(start, std::move(goals));
    return std::nullopt;
}

}  // namespace sensorplan
