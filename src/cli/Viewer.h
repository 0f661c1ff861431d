#pragma once
/// @file --viewer of plan, cover and grid: one self-contained HTML page (viewer.html, the run's data
/// embedded as JSON) that plays the run back frame by frame, one frame per trajectory entry.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <nlohmann/json.hpp>

#include "sensorplan/io/MovingAiMap.h"
#include "sensorplan/runs/ArmRun.h"
#include "sensorplan/runs/GridRun.h"
#include "sensorplan/scene/Scene.h"

#include "ViewerBudget.h"

namespace sensorplan::cli {

/// Checks, before anything runs, that @p path names an HTML file (ends in .html, any case).
/// @throws InputError naming --viewer and the path.
void checkViewerPath(const std::string& path);

/// The page's data for an arm run in a scene: the task grid (cells, which ones some configuration
/// reaches), the obstacles cut at the task height, the goal, and per trajectory entry the arm seen
/// from above, the tool's path since the entry before (an OMPL planner's path interpolated in joint
/// space) and the task cell cleaned (sensor-based planners only); the failed moves with the frame
/// they were tried on.
/// Points as the page reads them: [x0, y0, x1, y1, ...] in metres, rounded to 0.01 mm.
nlohmann::ordered_json viewerPoints(const std::vector<Eigen::Vector2d>& points);

/// The scene's part of a page's data, the same for every run on it: "grid" (the task grid, with
/// "mapped" a 0/1 string of the cells @p mapped says some configuration reaches), "section_z" and
/// "obstacles" (the cross-section at the task height, as segment end points).
void addSceneFrame(nlohmann::ordered_json& data, const Scene& scene, const std::function<bool(std::size_t)>& mapped);

nlohmann::ordered_json sceneViewerData(const Scene& scene, const ArmRunRecord& report);

/// The page's data for a grid run: the map's blocked cells, start, goals, the trajectory of cells
/// and the failed moves with the frame they were tried on (needs report.result.attempts: run with
/// spec.logMoves). @p title heads the page.
nlohmann::ordered_json gridViewerData(const GridRunReport& report, const MovingAiMap& map, const std::string& title);

/// The page: viewer.html with @p data embedded in its <script type="application/json"> block.
std::string viewerPage(const nlohmann::ordered_json& data);

/// Writes viewerPage(@p data) to @p path atomically (writeOutputFile: a fresh temporary renamed over PATH),
/// a scene run's frames thinned first when the page would exceed @p budgetBytes (fitViewerBudget).
/// @throws InputError naming --viewer and the path when it cannot be written.
void writeViewer(const std::string& path, nlohmann::ordered_json data, std::size_t budgetBytes = kViewerPageBudget);

}  // namespace sensorplan::cli
