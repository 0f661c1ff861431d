#pragma once
/// @file A sensor-based arm run in a scene file, shared by `sensorplan plan`, `sensorplan cover` and the
/// commands that build on them (demo, benchmark).
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sensorplan/scene/Scene.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/SearchResult.h"

namespace sensorplan::cli {

/// The planners `plan` and `cover` run (the thesis's agents; OMPL's own planners join later).
enum class ScenePlanner {
    Osp,         ///< optimistic shortest path (ch. 5.4)
    Pdfs,        ///< pruned depth-first search (ch. 5.5)
    Dfs,         ///< depth-first search without pruning (ch. 7.3); find-goal only
    PdfsForget,  ///< P-DFS forgetting its tree at each goal (fig. 7-21); cover-goal only
};

/// "OSP", "PDFS", "DFS", "PDFS-FORGET".
const char* toString(ScenePlanner planner);
/// The planners a problem kind accepts, in --help order: find-goal OSP, PDFS, DFS; cover-goal OSP,
/// PDFS, PDFS-FORGET.
const std::vector<ScenePlanner>& scenePlanners(ProblemKind kind);
/// Case-insensitive. @throws InputError "--planner NAME: ..." listing the accepted names.
ScenePlanner parseScenePlanner(const std::string& name, ProblemKind kind);
Algorithm toAlgorithm(ScenePlanner planner);

/// Resolves --scene: an existing path is used as given; a bare name that is not a file is looked up
/// among the bundled scenes (environments/NAME, environments/NAME.yaml). Otherwise returned as given,
/// so that loading it reports the missing file.
std::string resolveScenePath(const std::string& scene);

struct SceneRunSpec {
    ProblemKind kind = ProblemKind::FindGoal;
    ScenePlanner planner = ScenePlanner::Osp;
    MarkingKind marking = MarkingKind::Incremental;
    /// Also run the reachability oracle (after the search, so its checks are not counted).
    bool oracle = false;
    /// Keep every attempt in result.attempts (pictures draw the failed ones).
    bool logAttempts = false;
};

/// What one run did.
struct SceneRunReport {
    SceneRunSpec spec;
    SearchResult result;
    std::uint64_t stateChecks = 0;                ///< configurations the world checked during the search
    std::uint64_t motionChecks = 0;               ///< motions tried through the sensor (edges not yet known)
    std::uint64_t coveredCells = 0;               ///< distinct task cells of the vertices occupied, start included
    std::optional<std::uint64_t> reachableCells;  ///< oracle (spec.oracle): cells reachable from the start
    double wallSeconds = 0.0;                     ///< the whole search, sensing included
};

/// Runs the chosen agent on the scene's graph with an ArmSensor.
/// @throws InputError when a find-goal run is asked of a scene without a goal.
SceneRunReport runScene(const Scene& scene, const SceneRunSpec& spec);

/// The JSON document of `plan --json` / `cover --json` (field names are a contract, see DESIGN.md):
/// scene, planner, problem, marking, graph, vertices, start_vertex, reached (null for coverage),
/// unreachable, stopped, goals_reached, moves, failed_moves, marks, state_checks, motion_checks,
/// plan_seconds, wall_seconds, trajectory [[q...]...]; cover adds covered_cells, reachable_cells,
/// mapped_cells.
nlohmann::ordered_json toJson(const SceneRunReport& report, const Scene& scene);

/// Draws a 2-link arm's run (task space and both IK sheets, viz::drawSheetExploration) to @p path
/// (.png or .svg). @throws InputError naming --picture when the scene is not a 2-link sheet graph
/// or the file cannot be written.
void drawScenePicture(const Scene& scene, const SceneRunReport& report, const std::string& path);

/// The short human-readable summary.
void printSummary(std::ostream& out, const SceneRunReport& report, const Scene& scene);

}  // namespace sensorplan::cli
