#pragma once
/// @file Goal classes for the find-goal and cover-goal problems of ch. 4.5, posed through OMPL.
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/goals/GoalStates.h>
#include <Eigen/Core>

#include "sensorplan/cspace/TaskGroups.h"

namespace sensorplan {

/// A task-space goal: every arm solution (IK) of one task point, handed to sensorplan's planners
/// as one goal group — reaching any of them solves the query (ch. 4.5). To OMPL's own planners it
/// is an ordinary GoalStates, so the same problem definition serves both in a comparison.
class TaskSpaceGoal : public ompl::base::GoalStates {
  public:
    /// @param solutions joint vectors, one per arm solution (as the space's JointSpaceMapping orders joints)
    /// @throws ompl::Exception when @p solutions is empty (the point is out of reach), or a solution
    /// has not as many values as the space has joints, or one that is not finite
    TaskSpaceGoal(const ompl::base::SpaceInformationPtr& si, const Eigen::Vector3d& point,
                  const std::vector<Eigen::VectorXd>& solutions);
    const Eigen::Vector3d& point() const { return point_; }

  private:
    Eigen::Vector3d point_;
};

/// The cover-goal problem (ch. 4.5, 7.4.5): visit every task cell the arm can reach. Not a goal
/// any state satisfies: a planner that understands it returns the covering trajectory; others
/// see an unsatisfiable goal.
class CoverageGoal : public ompl::base::Goal {
  public:
    /// Maps a joint vector to its task cell, or std::nullopt outside the task grid.
    using TaskMap = std::function<std::optional<std::size_t>(const Eigen::VectorXd&)>;

    /// The most task cells a cover-goal problem may have (16 M: its goal groups take 24 B a cell
    /// before any vertex is grouped).
    static constexpr std::size_t kMaxCells = kMaxCoverCells;

    /// @throws ompl::Exception without a task map, with no cells or more than kMaxCells
    CoverageGoal(const ompl::base::SpaceInformationPtr& si, TaskMap taskMap, std::size_t cellCount);
    bool isSatisfied(const ompl::base::State*) const override { return false; }
    const TaskMap& taskMap() const { return taskMap_; }
    std::size_t cellCount() const { return cellCount_; }

  private:
    TaskMap taskMap_;
    std::size_t cellCount_;
};

}  // namespace sensorplan
