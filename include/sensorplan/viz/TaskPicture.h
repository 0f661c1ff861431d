#pragma once
/// @file A top-down picture of one arm run in task space, for any arm and any planner: the task grid
/// with the cells cleaned, the obstacles' true outline at the task height, the tool's path, failed
/// moves and a few arm poses, with axes in metres and a legend of every mark.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/viz/Outline.h"

namespace sensorplan::viz {

/// Everything the picture draws, already in task-plane coordinates (world x, y in metres). The
/// picture knows no arm, scene or planner: the caller projects them (sensorplan's CLI does it for
/// every scene).
struct TaskPicture {
    std::string title;    ///< top line; empty = none
    std::string caption;  ///< bottom line; empty = none

    // The task grid: cols x rows square cells of edge cellSize, cell (0, 0)'s lower-left corner at
    // origin; cell c is column c % cols, row c / cols.
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    double cellSize = 1.0;
    int cols = 0, rows = 0;
    /// Per cell: how often the run occupied it (0 = not cleaned); empty = no coverage drawn.
    std::vector<std::uint32_t> visits;
    /// Write each visited cell's count in it, as the thesis's fig. 3-4 does (needs visits).
    bool visitNumbers = false;
    /// Per cell: whether any configuration of the arm's graph maps to it; empty = all do.
    std::vector<char> mapped;

    /// The obstacles' outline at the task height (the inside of each obstacle's edges is shaded).
    std::vector<OutlineEdge> obstacleEdges;
    double sectionZ = 0.0;  ///< the height the outline was cut at, for the legend

    /// Arm poses to draw: each the joint positions from the base to the tool point, projected.
    /// Written: the start as the scene writes it, when the run starts from another configuration
    /// (the graph vertex the loader connects it to: the Start pose).
    struct Pose {
        std::vector<Eigen::Vector2d> points;
        enum class Kind { Start, Along, End, Written } kind = Kind::Along;
    };
    std::vector<Pose> poses;
    /// The tool point along the motion from the Written start to the Start pose (empty: none).
    std::vector<Eigen::Vector2d> startMotion;
    std::vector<Eigen::Vector2d> toolPath;                 ///< the tool point along the run (or the planner's path)
    std::string pathLabel = "tool path";                   ///< its legend entry
    std::vector<Eigen::Vector2d> failed;                   ///< tool points of the configurations a failed move aimed at
    std::string failedLabel = "failed move (its target)";  ///< their legend entry
    std::optional<std::size_t> goalCell;                   ///< find-goal: the goal's task cell
    std::optional<Eigen::Vector2d> goalPoint;
    int pixelsPerCell = 0;  ///< 0 = chosen so the grid is about 640 px across; else >= 2
};

/// Draws @p picture to @p path (.png or .svg).
/// @throws sensorplan::InputError naming @p path for a bad extension or an unwritable file;
///         std::invalid_argument for an empty grid, a per-cell vector of the wrong size, a cell size
///         that is not positive, a goal cell outside the grid or pixelsPerCell in (0, 2).
void drawTaskPicture(const TaskPicture& picture, const std::string& path);

}  // namespace sensorplan::viz
