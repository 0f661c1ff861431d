#pragma once
/// @file Goal vertices organised in goal groups (thesis ch. 4.5).
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// A set of goal vertices organised in groups. A group is the set of joint-space vertices that
/// map onto one task-space goal; once any of them is reached the whole group stops being a goal
/// (ch. 4.5). On a plain grid each goal is a group of one.
class GoalSet {
  public:
    /// Adds a group; a vertex already in another group is refused.
    /// @throws std::invalid_argument for an empty group or a vertex in two groups.
    /// @return the group's index.
    std::size_t addGroup(const std::vector<VertexId>& vertices);
    std::size_t addGoal(VertexId v);
    /// Room for @p goals more goal vertices (each its own group), so adding them reallocates nothing.
    void reserveGoals(std::size_t goals);

    /// One group per non-empty vertex list of @p groups, in order; empty lists (task cells no
    /// vertex maps onto) are skipped. The cover-goal goals of TaskGroups::groups(), and with one
    /// list the find-goal goals of a task cell (no goal when it is out of reach).
    /// @throws std::invalid_argument for a vertex in two groups.
    static GoalSet fromGroups(const std::vector<std::vector<VertexId>>& groups);

    /// True when @p v is a goal of a group that has not been retired.
    bool isGoal(VertexId v) const;

    /// Retires the group that @p v belongs to (if any, and if still active).
    /// @return the vertices that stopped being goals.
    std::vector<VertexId> retire(VertexId v);

    /// Active goal vertices, group by group.
    std::vector<VertexId> activeGoals() const;
    /// Calls @p fn(v) for every active goal vertex in activeGoals() order, without building the list
    /// (the markers' sweeps start from every goal of a cover-goal problem on every recompute).
    template <class Fn>
    void forEachActiveGoal(Fn&& fn) const {
        if (compact_) {
            for (std::size_t w = 0; w < activeBits_.size(); ++w)
                for (std::uint64_t bits = activeBits_[w]; bits != 0; bits &= bits - 1)
                    fn(static_cast<VertexId>(64 * w + static_cast<unsigned>(__builtin_ctzll(bits))));
            return;
        }
        for (std::size_t g = 0; g + 1 < begin_.size(); ++g)
            if (active_[g])
                for (std::size_t i = begin_[g]; i < begin_[g + 1]; ++i) fn(members_[i]);
    }
    std::size_t activeGroupCount() const { return activeGroups_; }
    std::size_t groupCount() const { return compact_ ? compactCount_ : begin_.size() - 1; }
    bool anyActive() const { return activeGroups_ > 0; }
    /// The group of @p v, or npos when @p v is not in any group.
    std::size_t groupOf(VertexId v) const;
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  private:
    /// Appends a group of @p count vertices (addGroup's and addGoal's work; the latter builds no list).
    std::size_t addMembers(const VertexId* vertices, std::size_t count);
    /// True when the goal @p v can join the compact form as a group of its own.
    bool fitsCompact(VertexId v) const {
        return compact_ && (compactCount_ == 0 || v > lastCompact_) && v / 64 < compactCount_ + 1024 &&
               compactCount_ < UINT32_MAX;
    }
    /// Moves the compact form's groups into the general one (before a group that does not fit it).
    void toGeneral();

    // The compact form, while every group is a single vertex with an id above the last one's and
    // the ids are not too sparse (cover-goal on a grid: every cell but the start, in id order):
    // bit v of memberBits_ says v is a goal, of activeBits_ that its group is active; group g is
    // the g-th member in id order, rankBefore_[w] the members in the words before word w. About
    // 0.3 bytes per cell, where the general form took 57 (a hash node, members, offsets).
    bool compact_ = true;
    std::vector<std::uint64_t> memberBits_;
    std::vector<std::uint64_t> activeBits_;
    std::vector<std::uint32_t> rankBefore_;
    std::size_t compactCount_ = 0;
    VertexId lastCompact_ = 0;
    std::size_t reserved_ = 0;  // reserveGoals()' hint, used when the general form starts
    // The general form. Group g is members_[begin_[g], begin_[g + 1]): flat, so a cover-goal problem
    // of a goal per cell costs no allocation per goal (a vector per group was 16 M mallocs and 2 GB
    // on a 4096^2 grid, 7 s before --time was first looked at).
    std::vector<VertexId> members_;
    std::vector<std::size_t> begin_ = {0};
    std::vector<char> active_;
    std::unordered_map<VertexId, std::size_t> groupOf_;
    std::size_t activeGroups_ = 0;
};

}  // namespace sensorplan
