#pragma once
/// @file The task-space grid T of thesis ch. 4.3: uniformly spaced task vertices, 4-connected.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sensorplan {

/// A width x height grid of square cells in the task plane (the floor being cleaned). Each cell
/// is one task-space vertex, represented by its centre. Cell (x, y) covers
/// [origin.x + x s, origin.x + (x + 1) s) x [origin.y + y s, origin.y + (y + 1) s) for cell
/// size s; its index is y * width + x (the GridGraph vertex id of the same cell). x grows with
/// the task x axis, y with the task y axis.
class TaskGrid {
  public:
    /// Largest grid accepted (cells), as GridGraph.
    static constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 26;

    /// @param origin lower-left corner of cell (0, 0), m
    /// @param cellSize edge of a cell, m, > 0
    /// @throws std::invalid_argument naming the value for a non-positive dimension, too many
    ///         cells, a non-positive or non-finite cell size or a non-finite origin.
    TaskGrid(int width, int height, const Eigen::Vector2d& origin, double cellSize);

    /// A grid of width x height cells of @p cellSize centred on @p centre (the thesis places the
    /// arm's base at the centre of the task grid, ch. 7.4.6).
    static TaskGrid centredOn(const Eigen::Vector2d& centre, int width, int height, double cellSize);

    int width() const { return width_; }
    int height() const { return height_; }
    std::size_t cellCount() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }
    const Eigen::Vector2d& origin() const { return origin_; }
    double cellSize() const { return cellSize_; }

    bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + static_cast<std::size_t>(x); }
    int x(std::size_t cell) const { return static_cast<int>(cell % static_cast<std::size_t>(width_)); }
    int y(std::size_t cell) const { return static_cast<int>(cell / static_cast<std::size_t>(width_)); }

    /// Centre of @p cell, m.
    Eigen::Vector2d center(std::size_t cell) const;
    Eigen::Vector2d center(int x, int y) const;

    /// The cell containing @p p, or std::nullopt outside the grid.
    std::optional<std::size_t> cellOf(const Eigen::Vector2d& p) const;

    /// The 4-neighbours of @p cell inside the grid, in the order x + 1, y + 1, x - 1, y - 1 (the
    /// index order of GridGraph::neighbors; no compass names here, as y points up the task plane).
    void neighbors(std::size_t cell, std::vector<std::size_t>& out) const;

    /// "(x, y)".
    std::string describe(std::size_t cell) const;

  private:
    int width_;
    int height_;
    Eigen::Vector2d origin_;
    double cellSize_;
};

}  // namespace sensorplan
