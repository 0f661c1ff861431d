#pragma once
/// @file The OMPL planner around sensorplan's agents; OSP, PDFS and DFS are thin subclasses.
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include <ompl/base/Planner.h>
#include <Eigen/Core>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {

class JointLattice;
class SheetGraph;

/// A sensor-based planner (thesis ch. 5) as an ompl::base::Planner. On setup() it builds a
/// JointLattice over the joint space (RealVector, SO2 or compounds of them; `steps_per_joint`
/// values per joint) unless a graph was handed over with setGraph(). The start and goal states
/// snap to their nearest vertices (the connecting motions checked). Validity is discovered lazily:
/// an edge costs one si->checkMotion() only when the agent tries it, as the arm's force sensor
/// would report a contact.
///
/// Goals: GoalState, GoalStates (each state a goal vertex, all one goal group, e.g. both elbow
/// solutions), TaskSpaceGoal (all IK solutions of a task point as one group), any other
/// GoalSampleableRegion (`goal_samples` samples snapped to vertices) and CoverageGoal (the
/// cover-goal problem: the solution path is the covering trajectory).
///
/// Outcomes: EXACT_SOLUTION with the executed trajectory as the path (start state first, the
/// goal state last); TIMEOUT when the termination condition fired; INVALID_START / INVALID_GOAL
/// when the start / every goal state is invalid or cannot reach its vertex. OMPL 1.5 has no
/// "infeasible" status: when the search *proves* that no goal can be reached it returns
/// kUnreachableStatus (ABORT), provedUnreachable() is true and the planner data property
/// "goal_unreachable BOOLEAN" is "1". A solve() that did not finish starts afresh next time.
class SensorBasedPlanner : public ompl::base::Planner {
  public:
    static constexpr ompl::base::PlannerStatus::StatusType kUnreachableStatus = ompl::base::PlannerStatus::ABORT;

    SensorBasedPlanner(const ompl::base::SpaceInformationPtr& si, Algorithm algorithm, const std::string& name);
    ~SensorBasedPlanner() override;

    void setup() override;
    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    void clear() override;
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// Lattice values per joint (>= 2); used when no graph was set.
    void setStepsPerJoint(int steps);
    int getStepsPerJoint() const { return steps_; }
    /// "incremental" (ch. 6, default) or "scratch".
    void setMarking(const std::string& marking);
    std::string getMarking() const { return toString(marking_); }
    /// Tie-break among equally marked neighbours: "graph" (the graph's order) or "random" (seeded).
    void setPreference(const std::string& preference);
    std::string getPreference() const { return randomOrder_ ? "random" : "graph"; }
    void setSeed(unsigned seed);
    unsigned getSeed() const { return seed_; }
    /// Samples drawn from a GoalSampleableRegion that is not a GoalState(s).
    void setGoalSamples(int samples);
    int getGoalSamples() const { return goalSamples_; }

    /// Searches this lattice instead of building one (its joints must match the space).
    void setGraph(std::shared_ptr<const JointLattice> lattice);
    /// Searches the thesis's IK sheet graph of a planar arm (ch. 4).
    void setGraph(std::shared_ptr<const SheetGraph> sheets);

    /// Searches any graph whose vertices map to joint vectors of this space (e.g. a Scene's):
    /// @p configuration gives a vertex's joint vector, @p nearest the vertex closest to a joint
    /// vector. The graph and whatever the functions refer to must outlive the planner's use.
    void setGraph(std::shared_ptr<const Graph> graph, std::function<Eigen::VectorXd(VertexId)> configuration,
                  std::function<VertexId(const Eigen::VectorXd&)> nearest, int dof);

    /// The graph searched (after setup()).
    const Graph* graph() const { return graph_.get(); }
    /// The last solve()'s agent result (moves, failed moves, marks, trajectory of vertices).
    const SearchResult& lastResult() const { return result_; }
    bool provedUnreachable() const { return result_.unreachable && !result_.stopped; }
    std::uint64_t motionChecks() const { return motionChecks_.load(); }
    /// Distinct task cells visited by the last cover-goal solve.
    std::uint64_t coveredCells() const { return coveredCells_; }

  private:
    struct GraphAccess {
        std::shared_ptr<const Graph> graph;
        std::function<Eigen::VectorXd(VertexId)> configuration;
        std::function<VertexId(const Eigen::VectorXd&)> nearest;
        int dof = 0;
    };
    ompl::base::State* stateOf(VertexId v);
    void freeStates();
    void exportProperties(ompl::base::PlannerData& data) const;

    Algorithm algorithm_;
    int steps_ = 16;
    MarkingKind marking_ = MarkingKind::Incremental;
    bool randomOrder_ = false;
    unsigned seed_ = 1;
    int goalSamples_ = 16;

    std::optional<GraphAccess> userGraph_;
    GraphAccess access_;
    std::shared_ptr<const Graph> graph_;  // access_.graph, possibly shuffled
    std::unique_ptr<JointSpaceMapping> mapping_;

    SearchResult result_;
    SearchProgress progress_;
    std::atomic<std::uint64_t> motionChecks_{0};
    std::uint64_t coveredCells_ = 0;
    bool cover_ = false;
    VertexId startVertex_ = kNoVertex;
    std::unordered_map<VertexId, ompl::base::State*> states_;
};

}  // namespace sensorplan
