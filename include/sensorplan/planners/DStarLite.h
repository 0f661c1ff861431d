#pragma once
/// @file sensorplan::DStarLite, an OMPL planner.
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {

/// D* Lite (Koenig & Likhachev 2002, search/DStarLite.h) as a sensor-based planner: the
/// incremental heuristic search OSP is measured against, with the same sensor model (an edge is
/// learnt only by trying it), the lattice's L1 joint-index distance as heuristic and OSP's
/// tie-break. See SensorBasedPlanner for goals, parameters and statuses; the `marking` parameter
/// is accepted and ignored (D* Lite keeps its own g and rhs values, not marks), and the `marks`
/// progress property counts the g and rhs values it wrote.
class DStarLite : public SensorBasedPlanner {
  public:
    explicit DStarLite(const ompl::base::SpaceInformationPtr& si)
        : SensorBasedPlanner(si, Algorithm::DStarLite, "DStarLite") {}
};

}  // namespace sensorplan
