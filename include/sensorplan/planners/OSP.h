#pragma once
/// @file sensorplan::OSP, an OMPL planner.
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {

/// Optimistic shortest path (thesis ch. 5.4): follows the shortest path under the freespace assumption and replans when
/// a move fails. See SensorBasedPlanner for goals, parameters and statuses.
class OSP : public SensorBasedPlanner {
  public:
    explicit OSP(const ompl::base::SpaceInformationPtr& si) : SensorBasedPlanner(si, Algorithm::Osp, "OSP") {}
};

}  // namespace sensorplan
