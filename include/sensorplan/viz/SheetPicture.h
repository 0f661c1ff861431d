#pragma once
/// @file A picture of one 2-link arm exploration: task space and the two IK sheets (thesis figs. 4-3, 7-22).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/search/SearchResult.h"
#include "sensorplan/viz/Outline.h"

namespace sensorplan::viz {

/// A round obstacle's outline on the task plane (m).
struct Circle {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0.0;
};

/// What drawSheetExploration shows besides the graph and the result. The picture knows no
/// obstacle model: it draws the shapes it is given and asks @c collides which vertices to shade.
struct SheetPictureOptions {
    std::vector<Circle> discs;  ///< round obstacles (task plane, m), drawn only
    /// Other obstacles as their footprints on the task plane (e.g. bounding boxes, m), drawn only.
    std::vector<Eigen::AlignedBox2d> footprints;
    /// Obstacles as their true outline where they cut the arm's plane (m), drawn only.
    std::vector<OutlineEdge> outline;
    /// Decides which vertices are in collision (e.g. a scene's FCL world, a DiscWorld); empty = none.
    std::function<bool(const Eigen::VectorXd&)> collides;
    std::optional<std::size_t> goalCell;  ///< find-goal: the goal's task cell
    std::string title;                    ///< top line; empty = none
    std::string caption;                  ///< bottom line; empty = a summary of the result
    int cellSize = 16;                    ///< px per task cell in each panel, >= 4
};

/// Three panels side by side: (1) the task space -- grid cells (cells without any IK solution
/// light grey), the discs, the cells covered (any vertex of the cell visited), the arm drawn at the
/// start configuration (solid) and at the end (dashed), the goal cell; (2) and (3) the elbow-up
/// and elbow-down sheets laid out over the task cells -- missing vertices light grey, vertices in
/// collision dark grey, visited vertices tinted with their visit counts, the path on the sheet
/// (light to dark), elbow changes (cross edges) as diamonds, failed attempts as red marks.
/// @throws sensorplan::InputError naming @p path for a bad extension or an unwritable path;
///         std::invalid_argument for a graph that is not a 2-link sheet graph, a trajectory
///         vertex outside it or cellSize < 4.
void drawSheetExploration(const SheetGraph& graph, const SearchResult& result, const SheetPictureOptions& options,
                          const std::string& path);

}  // namespace sensorplan::viz
