#include "sensorplan/cspace/TaskGroups.h"

#include <stdexcept>
#include <string>

namespace sensorplan {

TaskGroups::TaskGroups(std::size_t cellCount, std::uint64_t idBound)
    : groups_(cellCount), cellOf_(static_cast<std::size_t>(idBound), -1) {}

void TaskGroups::add(VertexId v, std::size_t cell) {
    std::vector<VertexId>& g = groups_.at(cell);
    if (g.empty()) ++mapped_;
    g.push_back(v);
    cellOf_.at(static_cast<std::size_t>(v)) = static_cast<std::int32_t>(cell);
}

const std::vector<VertexId>& TaskGroups::group(std::size_t cell) const {
    if (cell >= groups_.size())
        throw std::out_of_range("TaskGroups: task cell " + std::to_string(cell) + " is outside the " +
                                std::to_string(groups_.size()) + " cells");
    return groups_[cell];
}

std::optional<std::size_t> TaskGroups::cellOf(VertexId v) const {
    if (v >= cellOf_.size() || cellOf_[static_cast<std::size_t>(v)] < 0) return std::nullopt;
    return static_cast<std::size_t>(cellOf_[static_cast<std::size_t>(v)]);
}

}  // namespace sensorplan
