#include "sensorplan/search/GoalSet.h"

#include <algorithm>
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
    if (count == 1 && fitsCompact(vertices[0])) {
        const VertexId v = vertices[0];
        const std::size_t word = static_cast<std::size_t>(v / 64);
        if (word >= memberBits_.size()) {
            memberBits_.resize(word + 1, 0);
            activeBits_.resize(word + 1, 0);
            rankBefore_.resize(word + 1, static_cast<std::uint32_t>(compactCount_));
        }
        memberBits_[word] |= std::uint64_t{1} << (v % 64);
        activeBits_[word] |= std::uint64_t{1} << (v % 64);
        lastCompact_ = v;
        ++activeGroups_;
        return compactCount_++;
    }
    if (compact_) toGeneral();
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

void GoalSet::toGeneral() {
    const std::size_t n = std::max(reserved_, compactCount_);
    members_.reserve(n);
    begin_.reserve(n + 1);
    active_.reserve(n);
    groupOf_.reserve(n);
    for (std::size_t w = 0; w < memberBits_.size(); ++w)
        for (std::uint64_t bits = memberBits_[w]; bits != 0; bits &= bits - 1) {
            const unsigned b = static_cast<unsigned>(__builtin_ctzll(bits));
            const VertexId v = 64 * w + b;
            groupOf_.emplace(v, members_.size());
            members_.push_back(v);
            begin_.push_back(members_.size());
            active_.push_back(static_cast<char>((activeBits_[w] >> b) & 1u));
        }
    compact_ = false;
    memberBits_ = {};
    activeBits_ = {};
    rankBefore_ = {};
    compactCount_ = 0;
}

void GoalSet::reserveGoals(std::size_t goals) {
    if (compact_) {
        reserved_ = compactCount_ + goals;
        return;
    }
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
    if (compact_) {
        const std::size_t word = static_cast<std::size_t>(v / 64);
        if (word >= memberBits_.size() || !((memberBits_[word] >> (v % 64)) & 1u)) return npos;
        const std::uint64_t below = memberBits_[word] & ((std::uint64_t{1} << (v % 64)) - 1);
        return rankBefore_[word] + static_cast<std::size_t>(__builtin_popcountll(below));
    }
    auto it = groupOf_.find(v);
    return it == groupOf_.end() ? npos : it->second;
}

bool GoalSet::isGoal(VertexId v) const {
    if (compact_) {
        const std::size_t word = static_cast<std::size_t>(v / 64);
        return word < activeBits_.size() && ((activeBits_[word] >> (v % 64)) & 1u);
    }
    const std::size_t g = groupOf(v);
    return g != npos && active_[g];
}

std::vector<VertexId> GoalSet::retire(VertexId v) {
    if (compact_) {
        if (!isGoal(v)) return {};
        activeBits_[static_cast<std::size_t>(v / 64)] &= ~(std::uint64_t{1} << (v % 64));
        --activeGroups_;
        return {v};
    }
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
