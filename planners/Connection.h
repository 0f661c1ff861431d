#pragma once
/// @file Where a query meets the graph: the start and goal states joined to graph vertices, and the
/// goal posed as the agents' problem.
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ompl/base/Planner.h>
#include <Eigen/Core>

#include "VertexStates.h"
#include "sensorplan/graph/Graph.h"
#include "sensorplan/search/Problem.h"

namespace sensorplan {

class JointSpaceMapping;

/// Joins exact states to the graph: the first of the `connect_candidates` vertices near a state
/// (the nearest and the graph around it, breadth-first, tried nearest first) that is valid and
/// joined to it by a valid motion.
class GraphConnector {
  public:
    using Nearest = std::function<VertexId(const Eigen::VectorXd&)>;
    enum class Direction { FromState, ToState };  ///< state -> vertex (a start), vertex -> state (a goal)

    GraphConnector(const ompl::base::SpaceInformationPtr& si, const Graph& graph, const Nearest& nearest,
                   const JointSpaceMapping& mapping, VertexStates& states, int candidates, const std::string& name)
        : si_(si),
          graph_(graph),
          nearest_(nearest),
          mapping_(mapping),
          states_(states),
          candidates_(candidates),
          name_(name) {}

    /// The vertex @p state connects to, or kNoVertex if none. FromState: @p state is known valid (a
    /// vertex equal to it is taken unchecked).
    VertexId connect(const ompl::base::State* state, Direction direction) const;
    /// connect()'s vertex, then every further candidate whose distance to @p state is at most
    /// @p reach and that joins it as connect() asks (none further with @p reach 0).
    std::vector<VertexId> connectAll(const ompl::base::State* state, Direction direction, double reach) const;
    /// The reach of a goal state: poseGoals() makes every candidate within it that joins the state a
    /// goal vertex (0, the default: connect()'s one). Set for directed searches (a car's lattice),
    /// where the nearest vertex may be one the car cannot drive into.
    void setGoalReach(double reach) { goalReach_ = reach; }
    double goalReach() const { return goalReach_; }
    /// Why @p state cannot be a start or a goal before any collision check: a value that is not
    /// finite, or outside the space's bounds; empty when it can.
    std::string unusable(const ompl::base::State* state) const;

    const ompl::base::SpaceInformationPtr& si() const { return si_; }
    const Graph& graph() const { return graph_; }
    const Nearest& nearest() const { return nearest_; }
    const JointSpaceMapping& mapping() const { return mapping_; }
    VertexStates& states() const { return states_; }
    int candidates() const { return candidates_; }
    const char* name() const { return name_.c_str(); }

  private:
    const ompl::base::SpaceInformationPtr& si_;
    const Graph& graph_;
    const Nearest& nearest_;
    const JointSpaceMapping& mapping_;
    VertexStates& states_;
    int candidates_;
    const std::string& name_;
    double goalReach_ = 0;
};

/// The query's start: the first start state OMPL's PlannerInputStates passes (valid and within
/// bounds: nextStart()'s validity check is the start's only one) and the vertex it connects to. When there is none,
/// INVALID_START with the reason logged as OMPL's planners log it: the start states of @p pdef are read again to say
/// why each was dropped (not finite, out of bounds, or in collision).
std::optional<ompl::base::PlannerStatus> connectStart(const GraphConnector& connector,
                                                      ompl::base::PlannerInputStates& pis,
                                                      const ompl::base::ProblemDefinition& pdef,
                                                      const ompl::base::State*& start, VertexId& vertex);

/// The goals of one query, posed on the graph: the agent's problem, the exact goal state behind each
/// goal vertex, and the region samples drawn (freed with the pose).
struct GoalPose {
    explicit GoalPose(ompl::base::SpaceInformationPtr space) : si(std::move(space)) {}
    ~GoalPose() {
        for (ompl::base::State* s : sampled) si->freeState(s);
    }
    GoalPose(const GoalPose&) = delete;
    GoalPose& operator=(const GoalPose&) = delete;

    ompl::base::SpaceInformationPtr si;
    Problem problem;
    std::unordered_map<VertexId, const ompl::base::State*> states;
    std::vector<ompl::base::State*> sampled;
    bool cover = false;             ///< a cover-goal problem
    bool everyGoalInvalid = false;  ///< every goal state is itself invalid: no path can end there
};

/// Poses @p pdef's goal from @p start: GoalState, GoalStates (one goal group; a GoalLazySamples
/// waited for while @p ptc allows), any GoalSampleableRegion (@p samples samples) or CoverageGoal
/// (task groups over every vertex). @return the status that ends the query, or nothing
std::optional<ompl::base::PlannerStatus> poseGoals(const GraphConnector& connector,
                                                   const ompl::base::ProblemDefinition& pdef,
                                                   const ompl::base::PlannerTerminationCondition& ptc, int samples,
                                                   VertexId start, GoalPose& pose);

}  // namespace sensorplan
