#pragma once
/// @file The planner's memory_budget as a stop condition: a ResidentGrowthLimit composed with a
/// solve's termination condition.
#include <cstdint>

#include <ompl/base/PlannerTerminationCondition.h>

#include "sensorplan/core/ResidentMemory.h"

namespace sensorplan {

class MemoryBudget : public ResidentGrowthLimit {
  public:
    using ResidentGrowthLimit::ResidentGrowthLimit;

    /// A termination condition true when @p ptc is or the budget is exceeded (the budget polled only
    /// while @p ptc is false). @pre this budget outlives it
    ompl::base::PlannerTerminationCondition stopWith(const ompl::base::PlannerTerminationCondition& ptc);
};

}  // namespace sensorplan
