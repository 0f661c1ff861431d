#pragma once
/// @file Pictures of one sensor-based exploration of a grid, like thesis figs. 3-3, 3-4 and 7-6 .. 7-9.
#include <string>
#include <vector>

#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/SearchResult.h"

namespace sensorplan::viz {

/// What drawGridExploration shows besides the grid and the result.
struct GridPictureOptions {
    std::vector<VertexId> goals;  ///< goal cells, drawn as "G" markers (the start is trajectory.front())
    std::string title;            ///< top line; empty = none
    /// Bottom line; empty = a summary made from the result (moves, failed attempts, outcome).
    std::string caption;
    int cellSize = 28;        ///< px per cell (pt for SVG), >= 4; shrunk so the image stays within 2400 px
    bool visitCounts = true;  ///< visit counts as numbers in the cells (only when cells are >= 14 px)
    bool arrows = true;       ///< arrowheads along the path
    bool legend = true;
};

/// Size of a picture in px (pt for SVG).
struct ImageSize {
    int width = 0;
    int height = 0;
};

/// The size drawGridExploration gives the picture of @p grid: the grid at the (possibly shrunk)
/// cell size plus margins, title, legend and caption; at least 640 px wide with a legend.
/// @throws std::invalid_argument for cellSize < 4.
ImageSize gridPictureSize(const GridGraph& grid, const GridPictureOptions& options);

/// Draws the true grid and what the robot did: free cells white (visited ones tinted), blocked
/// cells shaded, cut edges as dark bars, the closed edges the robot found (its failed attempts)
/// as red bars, the path as a polyline through cell centres whose colour runs from light (early)
/// to dark (late) with arrowheads, visit counts in the cells, S and G markers, a legend and a
/// caption. Row y = 0 is at the top, as in the map files. Closed edges come from
/// result.attempts (SearchOptions::logAttempts); without them the caption says so.
/// The format follows the extension of @p path (.png or .svg).
/// @throws sensorplan::InputError naming @p path for another extension or an unwritable path;
///         std::invalid_argument for a trajectory vertex or goal outside the grid, or a cellSize < 4.
void drawGridExploration(const GridGraph& grid, const SearchResult& result, const GridPictureOptions& options,
                         const std::string& path);

}  // namespace sensorplan::viz
