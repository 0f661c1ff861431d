#pragma once
/// @file Which task cell each vertex of a configuration graph serves: the goal groups of ch. 4.5.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// The most task cells a cover-goal problem may hold (one goal group a cell): CoverageGoal's limit, and
/// the scene loader's, which refuses a larger task grid before building anything.
constexpr std::size_t kMaxCoverCells = std::size_t{1} << 24;

/// The vertices of a configuration graph grouped by the task cell they put the tool in (thesis
/// ch. 4.5: a goal group is every joint-space vertex mapping onto one task-space goal). Built by
/// ConfigurationGraph::taskGroups; the cover-goal goals are GoalSet::fromGroups(groups()), the
/// find-goal goals of cell c GoalSet::fromGroups({group(c)}).
/// Costs 4 bytes per vertex id (cellOf) and 8 per grouped vertex.
class TaskGroups {
  public:
    TaskGroups() = default;
    /// No vertex in any of @p cellCount cells yet, vertex ids below @p idBound.
    TaskGroups(std::size_t cellCount, std::uint64_t idBound);

    /// Puts @p v into @p cell. @pre ids are added in increasing order, each once, cell < cellCount()
    void add(VertexId v, std::size_t cell);

    std::size_t cellCount() const { return groups_.size(); }
    /// The vertices of @p cell in id order (possibly none). @throws std::out_of_range for a cell
    /// outside the grid.
    const std::vector<VertexId>& group(std::size_t cell) const;
    /// Every cell's group, in cell order.
    const std::vector<std::vector<VertexId>>& groups() const { return groups_; }
    /// The cell of @p v, or std::nullopt when it serves none.
    std::optional<std::size_t> cellOf(VertexId v) const;
    /// Cells that at least one vertex maps onto.
    std::size_t mappedCellCount() const { return mapped_; }

  private:
    std::vector<std::vector<VertexId>> groups_;
    std::vector<std::int32_t> cellOf_;  // per vertex id, -1 for none
    std::size_t mapped_ = 0;
};

}  // namespace sensorplan
