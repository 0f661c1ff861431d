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

/// Draws a 2-link arm's run (task space and both IK sheets, viz::drawSheetExploration) to @p path
/// (.png or .svg). @throws InputError naming --picture when the scene is not a 2-link sheet graph
/// or the file cannot be written.
void drawScenePicture(const Scene& scene, const SceneRunReport& report, const std::string& path);

/// The short human-readable summary (sensor-based runs and OMPL's alike).
void printSummary(std::ostream& out, const SceneRunReport& report, const Scene& scene);

/// --marking of `plan` and `cover`. @throws InputError naming the option and the value.
MarkingKind parseMarkingOption(const std::string& marking);

/// What `plan` and `cover` print: the run's JSON document on one line (@p json: toJson, or
/// toOmplJson for one of OMPL's planners), else printSummary().
void printSceneRun(std::ostream& out, const SceneRunReport& report, const Scene& scene, bool json);

}  // namespace sensorplan::cli
