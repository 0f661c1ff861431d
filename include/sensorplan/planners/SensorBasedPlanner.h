#pragma once
/// @file The OMPL planner around sensorplan's agents; OSP, PDFS and DFS are thin subclasses.
#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <Eigen/Core>

#include "sensorplan/graph/Graph.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/LatticeSizing.h"
#include "sensorplan/planners/StopReason.h"
#include "sensorplan/search/Agents.h"

namespace sensorplan {

class ConfigurationGraph;
class JointLattice;
class Knowledge;
class SheetGraph;
class VertexStates;
struct GoalPose;

/// A sensor-based planner (thesis ch. 5) as an ompl::base::Planner.
///
/// **Graph.** On setup() it builds a JointLattice over the joint space (RealVector, SO2, or
/// compounds of them such as SE2, Dubins and Reeds-Shepp spaces; `steps_per_joint` values per
/// joint, by default chosen from the space's extent and validity-checking resolution, see
/// latticeSteps(); a car's space, Dubins or Reeds-Shepp, gets a lattice of car motions, README)
/// unless a graph was handed over with setGraph(). With `anchor_lattice` (default on) the
/// lattice is shifted so that the problem's first start state is a vertex. The start and goal
/// states connect to the nearest graph vertex that is valid and reachable by a valid motion,
/// trying up to `connect_candidates` vertices near them in order of distance.
///
/// **Sensing.** Validity is discovered lazily: an edge costs si->checkMotion() only when the agent
/// first tries it, as the arm's force sensor would report a contact. When the space's
/// interpolation is not symmetric (Dubins), OSP and PDFS keep each direction of an edge apart
/// (directed knowledge, checked as travelled; PDFS backs up over edges verified that way, or from
/// its start); DFS and DStarLite count an edge open only when the motion is valid in both
/// directions. Either way every traversal the planner reports — back-steps included — was
/// checked in the direction travelled.
///
/// **Goals.** GoalState, GoalStates (all one goal group, e.g. both elbow solutions),
/// TaskSpaceGoal (all IK solutions of a task point as one group), any other GoalSampleableRegion
/// (`goal_samples` samples; a GoalLazySamples is waited for while the termination condition
/// allows) and CoverageGoal (the cover-goal problem).
///
/// **Solution.** EXACT_SOLUTION with, by default (`solution` = known_shortest), the shortest path
/// from the start to the reached goal through edges known open (every one was traversed; on a
/// car's lattice the shortest by motion length through the vertices driven to, the edges on it
/// checked first in the direction travelled: a P-DFS tree's branch wanders);
/// `solution` = executed gives the trajectory the arm executed while learning (back-steps and
/// dead ends included; the thesis's quantity). Cover-goal solutions are the covering (executed)
/// trajectory. The path handed to the problem definition has states at turns only: each run of
/// edges along one direction in joint coordinates becomes one segment where that is exact (spaces
/// of RealVector, SO2 and SE2 components, whose interpolation is linear per joint, the short way
/// round on SO2; each merged segment passes si->checkMotion(), else it is split; Dubins, Reeds-Shepp
/// and other spaces keep every vertex), so og::PathSimplifier works on the turns, not on every
/// lattice step. executedPath() always holds the executed trajectory with every vertex state
/// (PlannerData: "executed_states INTEGER", "executed_length REAL"; its edges are in the known graph). TIMEOUT when the
/// termination condition fired; INVALID_START / INVALID_GOAL when the start / every goal state is invalid or connects
/// to no vertex (a start in collision logged as OMPL's planners log it, "There are no valid initial states", saying
/// why). ABORT with an OMPL_ERROR naming the parameter when steps_per_joint gives a lattice too large to number (2^62
/// ids), or when the process's memory outgrew `memory_budget` during the search; ABORT with stop_reason bad_input and
/// an OMPL_ERROR saying so when a car's turning radius is too large for any quarter turn of its lattice to fit inside
/// the bounds (LatticeSizing.h: carLatticeSize()).
///
/// **Why it stopped.** stopReason() and the planner-data property "stop_reason ENUM" (StopReason's
/// value; docs/BENCHMARKS.md) tell apart what one OMPL status covers: solved, proved_unreachable,
/// memory_budget, lattice_too_large, timeout, invalid_start, invalid_goal, bad_input.
///
/// **Unreachable.** When the search proves that no goal can be reached *on this graph at its
/// resolution* (no path on this lattice: a finer lattice or a sampling planner may still find
/// one) it returns kUnreachableStatus — INFEASIBLE on OMPL >= 1.6, ABORT on OMPL 1.5, which has
/// no such status — provedUnreachable() is true and the planner data property
/// "goal_unreachable BOOLEAN" is "1".
///
/// **Knowledge between queries.** What the planner learnt (open and closed edges) is kept across
/// solve() calls, LazyPRM-style: clearQuery() forgets the start and goals only (and
/// setProblemDefinition() keeps the knowledge), clear() forgets everything. If the validity
/// checker or the environment changes, call clear().
///
/// **Misuse.** setup() throws ompl::Exception for a space that is not a joint space (SE3, SO3) or a
/// graph of other joints, and then leaves the planner not set up (isSetup() false: the next
/// solve() sets up again and throws again). A user graph (setGraph) is checked as it is read: a
/// neighbour id outside its id bound, or a configuration of the wrong length or not finite, ends
/// solve() with ABORT naming the vertex. A solve() while another runs on the same planner (another
/// thread) returns ABORT at once and leaves the running one alone.
class SensorBasedPlanner : public ompl::base::Planner {
  public:
#if OMPL_VERSION_VALUE >= 1006000
    static constexpr ompl::base::PlannerStatus::StatusType kUnreachableStatus = ompl::base::PlannerStatus::INFEASIBLE;
#else
    static constexpr ompl::base::PlannerStatus::StatusType kUnreachableStatus = ompl::base::PlannerStatus::ABORT;
#endif
    /// Limits of `steps_per_joint` (LatticeSizing.h).
    static constexpr int kMinSteps = kMinLatticeSteps;
    static constexpr int kMaxSteps = kMaxLatticeSteps;
    /// `steps_per_joint` = this (the default): chosen per joint from the space (latticeSteps()).
    static constexpr int kStepsFromSpace = 0;
    /// `memory_budget` (MiB) by default, and its limits: how far the process's heap may grow during
    /// one solve() (the marks, knowledge and states of the vertices the search touches) before the
    /// search is stopped with ABORT. A lattice is implicit, so its size alone does not decide what a
    /// query touches; the budget does.
    static constexpr int kDefaultMemoryBudgetMiB = 2048;
    static constexpr int kMinMemoryBudgetMiB = 1, kMaxMemoryBudgetMiB = 1 << 20;

    /// Which path solve() reports.
    enum class SolutionKind {
        KnownShortest,  ///< shortest path through edges known open (default)
        Executed,       ///< the trajectory executed while learning
    };

    SensorBasedPlanner(const ompl::base::SpaceInformationPtr& si, Algorithm algorithm, const std::string& name);
    ~SensorBasedPlanner() override;

    void setup() override;
    using ompl::base::Planner::solve;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
    /// Forgets everything learnt (edge status, states) and the query.
    void clear() override;
    /// Forgets the query (start, goals, last result) and keeps what was learnt.
    void clearQuery() override;
    /// Vertices: the start and goal states of the last query (tagged 0) and every graph vertex
    /// the arm occupied in any query (tag = 1 + the number of failed motion attempts made from
    /// it, across queries). Edges: every edge known open, both ways (directed knowledge: each
    /// direction known open; cost 1; the connections
    /// start → first vertex and last vertex → goal state included). Failed attempts are not
    /// edges: their number is the property "failed_attempts INTEGER" and lastResult().attempts
    /// lists those of the last query.
    void getPlannerData(ompl::base::PlannerData& data) const override;

    /// Lattice values per joint, kMinSteps..kMaxSteps, or kStepsFromSpace (0, the default) to
    /// choose them from the space; used when no graph was set.
    /// @throws ompl::Exception naming the value when out of range (setParam returns false instead)
    void setStepsPerJoint(int steps);
    int getStepsPerJoint() const {
        return steps_;
    }
    /// The values per joint a lattice built now would have: sensorplan::latticeSteps() measured at
    /// the first start state, else the centre of the bounds (LatticeSizing.h).
    /// @throws ompl::Exception before setup()
    std::vector<int> latticeSteps() const;
    /// The memory budget of one solve(), kMinMemoryBudgetMiB..kMaxMemoryBudgetMiB MiB (see
    /// kDefaultMemoryBudgetMiB). Measured as the growth of the process's resident memory
    /// (/proc/self/statm) since the solve started, every 64th poll of the stop condition; it is the
    /// process's, so planners solving side by side in one process count each other's growth. Where
    /// it cannot be read (no /proc) there is no budget.
    /// @throws ompl::Exception naming the value when out of range (setParam returns false instead)
    void setMemoryBudget(int mebibytes);
    int getMemoryBudget() const {
        return memoryBudgetMiB_;
    }
    /// True when the last solve() was stopped (ABORT) because the process's resident memory grew by
    /// more than the memory budget while the search ran (the search's own growth, or another
    /// thread's: the reading cannot tell them apart).
    bool exceededMemoryBudget() const {
        return overBudget_;
    }
    /// Shift the lattice so the first start state is a vertex (default true).
    void setAnchorLattice(bool anchor);
    bool getAnchorLattice() const {
        return anchor_;
    }
    /// Any name of markingKindNames(): "adaptive" (default, kDefaultMarking: focused until its
    /// heuristic stops pruning, then incremental), "focused" (LPA* / D* Lite toward the agent, marks
    /// only what the next move needs), "incremental" (ch. 6) or "scratch" (ch. 5, a full BFS after
    /// every change). All give the same moves; the CLI has the same default.
    void setMarking(const std::string& marking);
    std::string getMarking() const {
        return toString(marking_);
    }
    /// Tie-break among equally marked neighbours: "graph" (the graph's order) or "random" (seeded).
    void setPreference(const std::string& preference);
    std::string getPreference() const {
        return randomOrder_ ? "random" : "graph";
    }
    /// The lattice's neighbour order, which breaks the agents' ties (LatticeSizing.h, TieOrder):
    /// "auto" (kDefaultTieOrder: "straight" for P-DFS and DFS on a lattice of SO2 joints, "graph"
    /// otherwise), "straight" (along the straight line in joint space from the first start to the
    /// goal, when the goal is one state; graph order otherwise) or "graph" (joint 0 first, the order
    /// before issue 26's stop 38). Chosen at the
    /// first solve() after setup() or clear() from that query, and kept while what was learnt is
    /// kept (it is indexed by the order): later queries before a clear() search in it too. Lattices
    /// the planner builds only (not a car's, not setGraph()'s); `preference` = random shuffles the
    /// graph order instead.
    /// @throws ompl::Exception for another name (setParam returns false instead)
    void setTieOrder(const std::string& order);
    std::string getTieOrder() const {
        return toString(tieOrder_);
    }
    void setSeed(unsigned seed) {
        seed_ = seed;
        setup_ = false;
    }
    unsigned getSeed() const {
        return seed_;
    }
    /// Samples drawn from a GoalSampleableRegion that is not a GoalState(s), 1..100000.
    void setGoalSamples(int samples);
    int getGoalSamples() const {
        return goalSamples_;
    }
    /// Vertices tried, nearest first, when connecting a start or goal state, 1..100000 (default 64).
    void setConnectCandidates(int candidates);
    int getConnectCandidates() const {
        return connectCandidates_;
    }
    /// "known_shortest" (default) or "executed".
    void setSolution(const std::string& solution);
    std::string getSolution() const {
        return solution_ == SolutionKind::KnownShortest ? "known_shortest" : "executed";
    }
    SolutionKind solutionKind() const {
        return solution_;
    }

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
    const Graph* graph() const {
        return graph_.get();
    }
    /// The last solve()'s agent result (moves, failed moves, marks, trajectory of vertices).
    const SearchResult& lastResult() const {
        return result_;
    }
    /// The trajectory the last solve() executed (start state first; the goal state last when
    /// one was reached); null before a solve that got past its start.
    const ompl::geometric::PathGeometricPtr& executedPath() const {
        return executed_;
    }
    /// Why the last solve() stopped (StopReason::None before one).
    StopReason stopReason() const {
        return stopReason_;
    }
    bool provedUnreachable() const {
        return result_.unreachable && !result_.stopped;
    }
    /// Motion checks (si->checkMotion calls) the last solve() made to try edges. The returned path's
    /// merged segments are checked once more (planner data "merge_checks INTEGER"; a validity
    /// checker counting its calls sees both).
    std::uint64_t motionChecks() const {
        return motionChecks_.load();
    }
    /// Distinct task cells visited by the last cover-goal solve.
    std::uint64_t coveredCells() const {
        return coveredCells_;
    }
    /// Edges whose status is known (open or closed), across queries.
    std::uint64_t knownEdges() const;

  private:
    struct GraphAccess {
        std::shared_ptr<const Graph> graph;
        std::function<Eigen::VectorXd(VertexId)> configuration;
        std::function<VertexId(const Eigen::VectorXd&)> nearest;
        int dof = 0;
    };
    GraphAccess accessOf(std::shared_ptr<const ConfigurationGraph> graph, int dof) const;
    /// @throws ompl::Exception naming @p key and @p value when it is outside lo..hi
    void requireIn(const char* key, int value, int lo, int hi, const char* unit = "") const;
    // The steps of solve(): each returns a status when the query ends there.
    ompl::base::PlannerStatus solveQuery(const ompl::base::PlannerTerminationCondition& ptc);
    void runAgent(const ompl::base::PlannerTerminationCondition& ptc, Problem problem);
    ompl::base::PlannerStatus finishQuery(const GoalPose& pose, const ompl::base::PlannerTerminationCondition& ptc);
    /// The first start state's joint vector, if there is one.
    std::optional<Eigen::VectorXd> firstStart() const;
    void forgetQuery();
    void forgetLearnt();
    double carSpacing() const;  // a car lattice's quarter turn over the turning radius (LatticeSizing.h)
    /// Orders graph_ by `tie_order` for the query of pdef_ while nothing is learnt (TieOrder).
    void orderTies();

    Algorithm algorithm_;
    // Parameters
    int steps_ = kStepsFromSpace;
    bool anchor_ = true;
    MarkingKind marking_ = kDefaultMarking;
    bool randomOrder_ = false;
    TieOrder tieOrder_ = kDefaultTieOrder;
    unsigned seed_ = 1;
    int goalSamples_ = 16;
    int connectCandidates_ = 64;
    int memoryBudgetMiB_ = kDefaultMemoryBudgetMiB;
    SolutionKind solution_ = SolutionKind::KnownShortest;

    // The graph (setup())
    std::optional<GraphAccess> userGraph_;
    GraphAccess access_;
    std::shared_ptr<const Graph> graph_;           // access_.graph, possibly shuffled or ordered (orderTies)
    std::shared_ptr<const JointLattice> lattice_;  // the joint lattice the planner built (not a car's)
    std::unique_ptr<JointSpaceMapping> mapping_;
    bool symmetric_ = true;     // the space's interpolation is symmetric
    std::string latticeError_;  // why setup() could not build the lattice (solve() returns ABORT)
    StopReason latticeRefusal_ = StopReason::LatticeTooLarge;  // solve()'s stop reason with latticeError_

    // What was learnt (kept between queries)
    std::unique_ptr<Knowledge> knowledge_;
    std::unique_ptr<VertexStates> states_;
    std::unordered_map<VertexId, std::uint64_t> failedFrom_;  // failed attempts per vertex

    // The last query
    SearchResult result_;
    SearchProgress progress_;
    std::atomic<std::uint64_t> motionChecks_{0};
    std::uint64_t coveredCells_ = 0;
    std::uint64_t mergeChecks_ = 0;  // checkMotion() calls of mergeStraightRuns on the returned path
    bool cover_ = false;
    bool overBudget_ = false;
    StopReason stopReason_ = StopReason::None;
    bool objectiveSaid_ = false;  ///< the warning that an optimization objective is not optimized was logged
    VertexId startVertex_ = kNoVertex;
    VertexId goalVertex_ = kNoVertex;
    ompl::base::State* startState_ = nullptr;  // copies of the last query's start and goal states
    ompl::base::State* goalState_ = nullptr;
    ompl::geometric::PathGeometricPtr executed_;
    std::atomic<bool> solving_{false};  // a solve() is running
};

}  // namespace sensorplan
