#include "sensorplan/planners/Goals.h"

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
    for (const auto& q : solutions) {
        mapping.fromVector(q, s.get());
        addState(s);
    }
}

CoverageGoal::CoverageGoal(const ompl::base::SpaceInformationPtr& si, TaskMap taskMap, std::size_t cellCount)
    : ompl::base::Goal(si), taskMap_(std::move(taskMap)), cellCount_(cellCount) {
    if (!taskMap_) throw ompl::Exception("CoverageGoal: no task map");
    if (cellCount_ == 0) throw ompl::Exception("CoverageGoal: no task cells");
}

}  // namespace sensorplan
