#include "MemoryBudget.h"

namespace sensorplan {

ompl::base::PlannerTerminationCondition MemoryBudget::stopWith(const ompl::base::PlannerTerminationCondition& ptc) {
    return ompl::base::plannerOrTerminationCondition(
        ptc, ompl::base::PlannerTerminationCondition([this] { return poll(); }));
}

}  // namespace sensorplan
