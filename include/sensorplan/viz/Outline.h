#pragma once
/// @file Obstacle outlines the pictures draw: straight edges in the task plane (world x, y, m), each
/// tagged with its obstacle; one obstacle's edges form closed polylines, its inside shaded even-odd.
#include <array>
#include <cstddef>

#include <Eigen/Core>

namespace sensorplan::viz {

struct OutlineEdge {
    std::array<Eigen::Vector2d, 2> ends;
    std::size_t obstacle = 0;
};

}  // namespace sensorplan::viz
