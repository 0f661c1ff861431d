#pragma once
// The --picture of plan, cover and demo: every scene, every planner.
#include <string>

#include "sensorplan/runs/ArmRun.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan::cli {

/// Checks that @p path names a picture format (.png or .svg) before anything runs.
/// @throws InputError naming --picture and the path.
void checkPicturePath(const std::string& path);

/// Draws the run to @p path (.png or .svg). A 2-link planar arm on sheets run by a sensor-based
/// planner gets viz::drawSheetExploration (task space and both IK sheets); every other scene and
/// planner a task-space picture (viz::drawTaskPicture): the cells cleaned, the obstacles cut at the
/// task height, the tool's path (the agent's moves, or the OMPL planner's path interpolated in joint
/// space), failed moves and a few arm poses. @throws InputError naming --picture when the file
/// cannot be written.
void drawScenePicture(const Scene& scene, const ArmRunRecord& report, const std::string& path);

}  // namespace sensorplan::cli
