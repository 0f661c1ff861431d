#include "sensorplan/search/GoalSet.h"

#include <stdexcept>
#include <string>

namespace sensorplan {

std::size_t GoalSet::addGroup(const std::vector<VertexId>& vertices) {
    if (vertices.empty()) throw std::invalid_argument("GoalSet::addGroup: empty goal group");
    return addMembers(vertices.data(), vertices.size());
}

std::size_t GoalSet::addGoal(VertexId v) {
    return addMembers(&v, 1);
}

std::size_t GoalSet::addMembers(const VertexId* vertices, std::size_t count) {
    const std::size_t g = groupCount();
    for (std::size_t i = 0; i < count; ++i)
        if (!groupOf_.emplace(vertices[i], g).second) {
            for (std::size_t j = 0; j < i; ++j) groupOf_.erase(vertices[j]);  // (the set stays as it was)
            throw std::invalid_argument("GoalSet::addGroup: vertex " + std::to_string(vertices[i]) +
                                        " is already a goal");
        }
    members_.insert(members_.end(), vertices, vertices + count);
    begin_.push_back(members_.size());
    active_.push_back(1);
    ++activeGroups_;
    return g;
}

void GoalSet::reserveGoals(std::size_t goals) {
    members_.reserve(members_.size() + goals);
    begin_.reserve(begin_.size() + goals);
    active_.reserve(active_.size() + goals);
    groupOf_.reserve(groupOf_.size() + goals);
}

GoalSet GoalSet::fromGroups(const std::vector<std::vector<VertexId>>& groups) {
    GoalSet goals;
    for (const std::vector<VertexId>& g : groups)
        if (!g.empty()) goals.addGroup(g);
    return goals;
}

std::size_t GoalSet::groupOf(VertexId v) const {
    auto it = groupOf_.find(v);
    return it == groupOf_.end() ? npos : it->second;
}

bool GoalSet::isGoal(VertexId v) const {
    const std::size_t g = groupOf(v);
    return g != npos && active_[g];
}

std::vector<VertexId> GoalSet::retire(VertexId v) {
    const std::size_t g = groupOf(v);
    if (g == npos || !active_[g]) return {};
    active_[g] = 0;
    --activeGroups_;
    return {members_.begin() + static_cast<std::ptrdiff_t>(begin_[g]),
            members_.begin() + static_cast<std::ptrdiff_t>(begin_[g + 1])};
}

std::vector<VertexId> GoalSet::activeGoals() const {
    std::vector<VertexId> out;
    forEachActiveGoal([&out](VertexId v) { out.push_back(v); });
    return out;
}

}  // namespace sensorplan
