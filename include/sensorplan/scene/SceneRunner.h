#pragma once
/// @file An arm run in a scene through OMPL, and its JSON record: what `sensorplan plan`, `cover` and
/// `demo` run; `sensorplan benchmark` poses the scene the same way (makeOmplScene), so the same
/// planner on the same scene makes the same state and motion checks in all four.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/PlannerStatus.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "sensorplan/scene/Scene.h"
#include "sensorplan/scene/SceneSetup.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/SearchResult.h"

namespace sensorplan {

struct SceneRunSpec {
    ProblemKind kind = ProblemKind::FindGoal;
    /// A registry name (PlannerRegistry.h) accepting @ref kind: OSP, PDFS, DFS, PDFS-FORGET or one of
    /// OMPL's; case does not matter.
    std::string planner = "OSP";
    MarkingKind marking = MarkingKind::Incremental;  ///< sensor-based planners only
    /// Time limit of the solve, seconds; <= 0: none (the sensor-based planners end by themselves;
    /// OMPL's planners need one).
    double timeLimit = 0.0;
    /// Also run the reachability oracle (after the search, so its checks are not counted).
    bool oracle = false;
};

/// What one run did.
struct SceneRunReport {
    SceneRunSpec spec;        ///< as asked, the planner in the registry's spelling ("PDFS-FORGET", "RRTConnect")
    bool sensorBased = true;  ///< OSP, PDFS, DFS, PDFS-FORGET: result holds the agent's run
    ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;
    SearchResult result;  ///< sensor-based: the agent's run (trajectory of vertices, attempts, counts)
    /// Sensor-based find-goal: the planner refused the goal before moving (INVALID_GOAL: no goal
    /// configuration is collision-free and joined to a graph vertex), so it cannot be reached;
    /// reported as unreachable with no moves.
    bool goalRefused = false;
    bool exact = false;                 ///< OMPL's planners: an exact solution path
    bool approximate = false;           ///< OMPL's planners: only an approximate one
    std::vector<Eigen::VectorXd> path;  ///< OMPL's planners: the solution path's states (exact or approximate)
    double pathLength = 0.0;            ///< OMPL's planners: its length
    /// OMPL's planners: ompl::RNG::getSeed() after the run, the seed of the process's random numbers
    /// (ompl::RNG::setSeed's, or the one OMPL drew from the clock, 64 bits wide on Linux); given to
    /// ompl::RNG::setSeed first in another process, it repeats the run.
    std::uint64_t seed = 0;
    /// ArmValidityChecker calls during solve() (reset right before it, as `benchmark` counts them).
    std::uint64_t stateChecks = 0;
    /// Sensor-based: edges tried (SensorBasedPlanner::motionChecks(), as `benchmark` logs them);
    /// OMPL's planners: the motion validator's checks during solve().
    std::uint64_t motionChecks = 0;
    std::uint64_t invalidMotions = 0;             ///< OMPL's planners: motion checks that failed
    std::uint64_t coveredCells = 0;               ///< distinct task cells of the vertices occupied, start included
    std::optional<std::uint64_t> reachableCells;  ///< oracle (spec.oracle): cells reachable from the start
    double planSeconds = 0.0;  ///< sensor-based: computation only (result.planSeconds); OMPL's: the solve
    double wallSeconds = 0.0;  ///< the whole solve(), sensing included
    /// How the run sensed, read off the problem it ran on, e.g. "ArmValidityChecker through
    /// DiscreteMotionValidator, a state every 0.02 (scene resolution 0.02)".
    std::string checker;
};

/// Runs the planner through OMPL on @p problem (makeOmplScene(scene, spec.kind)): makePlanner(),
/// the marking set, setup(), the checker's count reset, solve(). Every command's arm runs go
/// through here, so they sense alike: OMPL's motion validator at the scene's resolution over the
/// problem's ArmValidityChecker. The problem may serve several runs in turn (its solutions are
/// cleared first).
/// @throws InputError for a planner name that is unknown or does not accept spec.kind, for one of
/// OMPL's planners without a time limit, or when a sensor-based planner finds the scene's start
/// invalid (INVALID_START).
SceneRunReport runScene(const OmplScene& problem, const Scene& scene, const SceneRunSpec& spec);
/// The same on a fresh makeOmplScene(scene, spec.kind).
/// @throws std::logic_error when a find-goal run is asked of a scene without a goal (check hasGoal()).
SceneRunReport runScene(const Scene& scene, const SceneRunSpec& spec);

/// A sensor-based run's JSON document of `plan --json` / `cover --json` (the field names are a
/// contract: the CLI's help and README.md list them): scene, name, planner, problem, marking, arm,
/// graph, vertices, start_vertex, reached (null for coverage), unreachable, stopped, goals_reached,
/// moves, failed_moves, marks, state_checks, motion_checks, plan_seconds, wall_seconds,
/// visited_vertices; cover-goal adds covered_cells, reachable_cells, mapped_cells and
/// unreachable_cells (mapped cells the finished run proved unreachable; null when stopped); then
/// joint_names, start_configuration (the scene's start as written; the arm moves from it to
/// trajectory[0], the start vertex, by a checked straight motion) and last the trajectory [[q...]...]
/// (the configurations of the vertices occupied, start vertex first: moves + 1 entries).
nlohmann::ordered_json toJson(const SceneRunReport& report, const Scene& scene);

/// The JSON document of `plan --json` with one of OMPL's planners: scene, name, planner, problem,
/// reached (exact solution), approximate, unreachable (always false), stopped, seed (SceneRunReport::seed),
/// state_checks, motion_checks, plan_seconds, path_length, joint_names, start_configuration,
/// trajectory (the path's states, start_configuration first).
nlohmann::ordered_json toOmplJson(const SceneRunReport& report, const Scene& scene);

}  // namespace sensorplan
