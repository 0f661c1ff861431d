#include "sensorplan/planners/Goals.h"

#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/util/Exception.h>

#include "sensorplan/planners/JointSpaceMapping.h"

namespace sensorplan {

TaskSpaceGoal::TaskSpaceGoal(const ompl::base::SpaceInformationPtr& si, const Eigen::Vector3d& point,
                             const std::vector<Eigen::VectorXd>& solutions)
    : ompl::base::GoalStates(si), point_(point) {
    if (solutions.empty())
        throw ompl::Exception("TaskSpaceGoal: the point (" + std::to_string(point.x()) + ", " +
                              std::to_string(point.y()) + ", " + std::to_string(point.z()) +
                              ") has no arm solution: it is out of reach");
    const JointSpaceMapping mapping(si->getStateSpace());
    ompl::base::ScopedState<> s(si);
    for (std::size_t i = 0; i < solutions.size(); ++i) {
        const Eigen::VectorXd& q = solutions[i];
        if (q.size() != mapping.dof())
            throw ompl::Exception("TaskSpaceGoal: solution " + std::to_string(i) + " has " + std::to_string(q.size()) +
                                  " joint values, the space has " + std::to_string(mapping.dof()) + " joints");
        if (!q.allFinite())
            throw ompl::Exception("TaskSpaceGoal: solution " + std::to_string(i) + " has a value that is not finite");
        mapping.fromVector(q, s.get());
        addState(s);
    }
}

CoverageGoal::CoverageGoal(const ompl::base::SpaceInformationPtr& si, TaskMap taskMap, std::size_t cellCount)
    : ompl::base::Goal(si), taskMap_(std::move(taskMap)), cellCount_(cellCount) {
    if (!taskMap_) throw ompl::Exception("CoverageGoal: no task map");
    if (cellCount_ == 0) throw ompl::Exception("CoverageGoal: no task cells");
    if (cellCount_ > kMaxCells)
        throw ompl::Exception("CoverageGoal: " + std::to_string(cellCount_) + " task cells, more than the " +
                              std::to_string(kMaxCells) + " a cover-goal problem may have (its goal groups alone " +
                              "would take " + std::to_string(cellCount_ * 24 / (1u << 20)) + " MiB)");
}

}  // namespace sensorplan
