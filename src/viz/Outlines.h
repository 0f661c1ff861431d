#pragma once
// Private to sensorplan_viz: obstacle outlines (viz::OutlineEdge) drawn the same way in every picture.
#include <algorithm>
#include <array>
#include <vector>

#include <Eigen/Core>

#include "Canvas.h"
#include "Palette.h"
#include "sensorplan/viz/Outline.h"

namespace sensorplan::viz {

/// Shades each obstacle's inside (even-odd over its own edges, so overlapping obstacles do not
/// cancel) between picture rows @p top and @p bottom, then draws the edges. @p toPixel maps task
/// coordinates (m) to the picture's (px).
template <class ToPixel>
void drawOutlines(Canvas& canvas, const std::vector<OutlineEdge>& outline, ToPixel toPixel, double top, double bottom) {
    std::size_t obstacles = 0;
    for (const OutlineEdge& e : outline) obstacles = std::max(obstacles, e.obstacle + 1);
    std::vector<std::vector<std::array<Eigen::Vector2d, 2>>> byObstacle(obstacles);
    for (const OutlineEdge& e : outline) byObstacle[e.obstacle].push_back({toPixel(e.ends[0]), toPixel(e.ends[1])});
    for (const auto& edges : byObstacle) canvas.fillEvenOdd(edges, top, bottom, palette::kObstacle);
    for (const auto& edges : byObstacle)
        for (const auto& e : edges) canvas.line(e[0].x(), e[0].y(), e[1].x(), e[1].y(), 1.2, palette::kObstacleEdge);
}

}  // namespace sensorplan::viz
