#pragma once
/// @file sensorplan::PDFS, an OMPL planner.
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {

/// Pruned depth-first search (thesis ch. 5.5): at most 2(N-1) traversals and M+N-1 attempts on a reachable part of N
/// vertices and M edges. See SensorBasedPlanner for goals, parameters and statuses.
class PDFS : public SensorBasedPlanner {
  public:
    explicit PDFS(const ompl::base::SpaceInformationPtr& si) : SensorBasedPlanner(si, Algorithm::Pdfs, "PDFS") {}
};

}  // namespace sensorplan
