// SensorBasedPlanner's setGraph(): the graphs a user hands over, and how the planner reads them.
#include <ompl/util/Exception.h>

#include "CheckedGraph.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan {

SensorBasedPlanner::GraphAccess SensorBasedPlanner::accessOf(std::shared_ptr<const ConfigurationGraph> g,
                                                             int dof) const {
    if (!g) throw ompl::Exception(getName() + ": setGraph(nullptr)");
    return GraphAccess{g, [g](VertexId v) { return g->configuration(v); },
                       [g](const Eigen::VectorXd& q) { return g->nearest(q); }, dof};
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const JointLattice> lattice) {
    userGraph_ = accessOf(lattice, lattice ? lattice->dof() : 0);
    setup_ = false;
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const SheetGraph> sheets) {
    userGraph_ = accessOf(sheets, sheets ? sheets->arm().dof() : 0);
    setup_ = false;
}

void SensorBasedPlanner::setGraph(std::shared_ptr<const Graph> graph,
                                  std::function<Eigen::VectorXd(VertexId)> configuration,
                                  std::function<VertexId(const Eigen::VectorXd&)> nearest, int dof) {
    if (!graph || !configuration || !nearest)
        throw ompl::Exception(getName() + ": setGraph needs a graph and both maps");
    // Any graph's ids are checked as the search reads them (CheckedGraph); its configurations are
    // checked by VertexStates.
    userGraph_ = GraphAccess{std::make_shared<CheckedGraph>(std::move(graph), getName()), std::move(configuration),
                             std::move(nearest), dof};
    setup_ = false;
}

}  // namespace sensorplan
