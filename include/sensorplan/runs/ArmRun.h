#pragma once
/// @file One arm run in a scene (`sensorplan plan`, `cover`, `demo`): the sensor-based agents run
/// directly over the scene's graph with the one ArmSensor, as a grid run runs them over its grid
/// (GridRun.h); OMPL's planners run through makeOmplScene, whose ArmMotionValidator asks the same
/// CollisionWorld::motionFree. No OMPL or JSON in this header: the JSON writers are the CLI's.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/search/Agents.h"
#include "sensorplan/search/MarkingKind.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/SearchResult.h"

namespace sensorplan {

class Scene;
struct PlannerEntry;  // sensorplan/planners/PlannerRegistry.h

/// A planner named once: its registry entry, and for the sensor-based ones the agent that runs.
struct ArmPlanner {
    const PlannerEntry* entry = nullptr;  ///< never null in an ArmPlanner from findArmPlanner()
    std::optional<Algorithm> agent;       ///< OSP, PDFS, DFS, PDFS-FORGET, DStarLite; empty for OMPL's
    /// The registry's spelling ("PDFS-FORGET", "RRTConnect").
    const std::string& name() const;
    bool sensorBased() const { return agent.has_value(); }
};

/// The planner named @p name (case-insensitive) if one accepts @p kind, else nothing: the run's one
/// lookup of the name.
std::optional<ArmPlanner> findArmPlanner(const std::string& name, ProblemKind kind);

struct ArmRunSpec {
    ProblemKind kind = ProblemKind::FindGoal;
    ArmPlanner planner;                     ///< accepting kind (findArmPlanner)
    MarkingKind marking = kDefaultMarking;  ///< sensor-based planners only
    /// Time limit, seconds; <= 0: none (the agents end by themselves; OMPL's planners need one).
    double timeLimit = 0.0;
    /// Also run the reachability oracle (after the run, so its checks are not counted).
    bool oracle = false;
    /// Sensor-based: how far the process's resident memory may grow during the run, bytes (0: no
    /// limit). A run that outgrows it stops (result.stopped, ArmRunRecord::overMemory): the memory of
    /// a lattice whose task cells are computed on first ask follows what the search touches, which
    /// no estimate before the run knows.
    std::uint64_t memoryLimitBytes = 0;
    /// Cover-goal, sensor-based: SearchOptions::provingBudget (nothing: the complete algorithm, every
    /// cell left proved unreachable).
    std::optional<std::uint64_t> provingBudget;
    /// Sensor-based: live counters for a progress line (SearchOptions::progress), or null.
    SearchProgress* progress = nullptr;
};

/// What one run did.
struct ArmRunRecord {
    ArmRunSpec spec;
    SearchResult result;  ///< sensor-based: the agent's run (trajectory of vertices, attempts, counts)
    /// Sensor-based find-goal: no goal vertex is collision-free, so the goal cannot be reached;
    /// reported as unreachable with no moves (the agent never ran).
    bool goalRefused = false;
    bool exact = false;                 ///< OMPL's planners: an exact solution path
    bool approximate = false;           ///< OMPL's planners: only an approximate one
    std::vector<Eigen::VectorXd> path;  ///< OMPL's planners: the solution path's states
    double pathLength = 0.0;            ///< OMPL's planners: its length
    /// OMPL's planners: ompl::RNG::getSeed() after the run (repeats it when given to ompl::RNG::setSeed).
    std::uint64_t seed = 0;
    /// Configurations the scene's CollisionWorld checked during the run (its counters' growth).
    std::uint64_t stateChecks = 0;
    /// Sensor-based: edges tried (ArmSensor::motionChecks()); OMPL's planners: the motion validator's checks.
    std::uint64_t motionChecks = 0;
    std::uint64_t invalidMotions = 0;  ///< motion checks that failed
    std::uint64_t coveredCells = 0;    ///< sensor-based: distinct task cells occupied, start included
    /// Cover-goal with spec.provingBudget: cells given up (result.givenUp) that the run did not cover;
    /// neither covered nor proved unreachable.
    std::uint64_t unprovedCells = 0;
    std::optional<std::uint64_t> reachableCells;  ///< oracle (spec.oracle): cells reachable from the start
    double planSeconds = 0.0;  ///< sensor-based: computation only (result.planSeconds); OMPL's: the solve
    double wallSeconds = 0.0;  ///< the whole run, sensing included
    /// How the run sensed, e.g. "CollisionWorld::motionFree, no joint moving more than 0.02 between
    /// checked states".
    std::string checker;
    /// Sensor-based: the run stopped because resident memory grew by more than spec.memoryLimitBytes.
    bool overMemory = false;
    std::uint64_t memoryGrownBytes = 0;  ///< with overMemory: the growth measured when it stopped

    bool sensorBased() const { return spec.planner.sensorBased(); }
};

/// Runs @p spec on @p scene. Sensor-based: runSearch(agent, scene.graph(), ArmSensor, problem) from
/// the scene's start vertex (checked by the loader), to the goal vertices that are free (find-goal:
/// none free is goalRefused) or every task cell (cover-goal). OMPL's planners: a fresh
/// makeOmplScene(scene, spec.kind), the entry's planner, setup() and solve().
/// @throws InputError when the scene's start is unusable (Scene::startProblem()) or one of OMPL's
///         planners has no time limit; std::logic_error for a find-goal run of a scene without goal.
ArmRunRecord runArm(const Scene& scene, const ArmRunSpec& spec);

}  // namespace sensorplan
