#include "sensorplan/cspace/TaskGrid.h"

#include <cmath>
#include <stdexcept>

#include "sensorplan/core/Checks.h"
#include "sensorplan/core/Text.h"

namespace sensorplan {

TaskGrid::TaskGrid(int width, int height, const Eigen::Vector2d& origin, double cellSize)
    : width_(width), height_(height), origin_(origin), cellSize_(cellSize) {
    checkGridSize("TaskGrid", width, height, kMaxCells);
    if (!std::isfinite(cellSize) || cellSize <= 0.0)
        throw std::invalid_argument("TaskGrid: cell size is " + formatNumber(cellSize) +
                                    ", must be positive and finite");
    if (!origin.allFinite())
        throw std::invalid_argument("TaskGrid: origin (" + formatNumber(origin.x()) + ", " + formatNumber(origin.y()) +
                                    ") is not finite");
}

TaskGrid TaskGrid::centredOn(const Eigen::Vector2d& centre, int width, int height, double cellSize) {
    const Eigen::Vector2d half(0.5 * width * cellSize, 0.5 * height * cellSize);
    return TaskGrid(width, height, centre - half, cellSize);
}

Eigen::Vector2d TaskGrid::center(int x, int y) const {
    return origin_ + cellSize_ * Eigen::Vector2d(static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5);
}

Eigen::Vector2d TaskGrid::center(std::size_t cell) const {
    return center(x(cell), y(cell));
}

std::optional<std::size_t> TaskGrid::cellOf(const Eigen::Vector2d& p) const {
    if (!p.allFinite()) return std::nullopt;
    const double fx = std::floor((p.x() - origin_.x()) / cellSize_);
    const double fy = std::floor((p.y() - origin_.y()) / cellSize_);
    if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) return std::nullopt;
    return index(static_cast<int>(fx), static_cast<int>(fy));
}

void TaskGrid::neighbors(std::size_t cell, std::vector<std::size_t>& out) const {
    out.clear();
    const int cx = x(cell), cy = y(cell);
    if (cx + 1 < width_) out.push_back(cell + 1);
    if (cy + 1 < height_) out.push_back(cell + static_cast<std::size_t>(width_));
    if (cx > 0) out.push_back(cell - 1);
    if (cy > 0) out.push_back(cell - static_cast<std::size_t>(width_));
}

std::string TaskGrid::describe(std::size_t cell) const {
    return "(" + std::to_string(x(cell)) + ", " + std::to_string(y(cell)) + ")";
}

}  // namespace sensorplan
