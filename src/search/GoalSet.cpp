#include "sensorplan/search/GoalSet.h"

#include <stdexcept>
#include <string>

namespace sensorplan {

std::size_t GoalSet::addGroup(const std::vector<VertexId>& vertices) {
    if (vertices.empty()) throw std::invalid_argument("GoalSet::addGroup: empty goal group");
    const std::size_t g = groups_.size();
    for (VertexId v : vertices)
        if (!groupOf_.emplace(v, g).second)
            throw std::invalid_argument("GoalSet::addGroup: vertex " + std::to_string(v) + " is already a goal");
    groups_.push_back(vertices);
    active_.push_back(1);
    ++activeGroups_;
    return g;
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
    return groups_[g];
}

std::vector<VertexId> GoalSet::activeGoals() const {
    std::vector<VertexId> out;
    for (std::size_t g = 0; g < groups_.size(); ++g)
        if (active_[g]) out.insert(out.end(), groups_[g].begin(), groups_[g].end());
    return out;
}

}  // namespace sensorplan
