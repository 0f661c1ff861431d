#pragma once
/// @file The CLI's side of an arm run in a scene file (`sensorplan plan`, `cover`, `demo`): naming the
/// planner and the scene, the summary and the picture. The run itself and its JSON record are the
/// library's (sensorplan/scene/SceneRunner.h).
#include <iosfwd>
#include <string>

#include "sensorplan/scene/Scene.h"
#include "sensorplan/scene/SceneRunner.h"
#include "sensorplan/search/Marker.h"
#include "sensorplan/search/Problem.h"

namespace CLI {
class App;
}

namespace sensorplan::cli {

/// The planner named by --planner of `plan` (@p kind find-goal: ours and OMPL's) or `cover`
/// (cover-goal: the registry's cover-goal planners OSP, PDFS, PDFS-FORGET, DStarLite), case-insensitive.
/// @return the registry's spelling ("PDFS-FORGET", "RRTConnect").
/// @throws InputError "--planner \"NAME\": unknown planner for plan; accepted: ..." listing them.
std::string parseScenePlanner(const std::string& name, ProblemKind kind);

/// Resolves --scene: an existing path is used as given; a bare name that is not a file is looked up
/// among the bundled scenes (environments/NAME, environments/NAME.yaml). Otherwise returned as given,
/// so that loading it reports the missing file.
std::string resolveScenePath(const std::string& scene);

/// The short human-readable summary (sensor-based runs and OMPL's alike).
void printSummary(std::ostream& out, const SceneRunReport& report, const Scene& scene);

/// --marking of `plan` and `cover`. @throws InputError naming the option and the value.
MarkingKind parseMarkingOption(const std::string& marking);

enum class ReportFormat { Summary, Json };

/// What `plan` and `cover` print: the run's JSON document on one line (toJson, or toOmplJson for one
/// of OMPL's planners), or printSummary().
void printSceneRun(std::ostream& out, const SceneRunReport& report, const Scene& scene, ReportFormat format);

/// The options `plan` and `cover` share, and what both do with them once the run is specified.
struct SceneRunOptions {
    std::string scene;
    std::string planner = "OSP";
    std::string marking = "incremental";
    std::string picture;
    bool json = false;

    /// Declares --scene (required), --planner (described by @p plannerHelp), --marking, --json and
    /// --picture on @p sub.
    void declare(CLI::App& sub, const std::string& plannerHelp);
    /// Loads the scene (resolveScenePath), refusing a goal-less one when @p spec is find-goal.
    /// @throws InputError naming the scene file
    Scene loadScene(const SceneRunSpec& spec) const;
    /// Runs @p spec on @p scene, draws --picture if given and prints the run. @return the exit code.
    int runAndPrint(const Scene& scene, const SceneRunSpec& spec) const;
};

}  // namespace sensorplan::cli
