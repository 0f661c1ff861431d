#pragma once
/// @file sensorplan::DFS, an OMPL planner.
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {

/// Depth-first search without pruning, the ch. 7.3 baseline of P-DFS.
/// See SensorBasedPlanner for goals, parameters and statuses.
class DFS : public SensorBasedPlanner {
  public:
    explicit DFS(const ompl::base::SpaceInformationPtr& si) : SensorBasedPlanner(si, Algorithm::Dfs, "DFS") {}
};

}  // namespace sensorplan
