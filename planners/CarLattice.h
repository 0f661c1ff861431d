#pragma once
/// @file The lattice of a car's space (Dubins, Reeds-Shepp): a JointLattice's vertices over (x, y,
/// heading) joined by short car motions instead of one joint's step.
#include <array>
#include <limits>
#include <memory>
#include <vector>

#include "sensorplan/cspace/JointLattice.h"

namespace sensorplan {

/// The vertices and ids of @p lattice (x, y bounded, a continuous heading of kCarHeadings values),
/// each joined to the vertices a car reaches with one motion primitive: a step straight ahead, a
/// quarter turn left and one right (k steps ahead and k to the side, the heading turned by a
/// quarter), and the same three driven backwards (the reverses of the neighbours' forward ones,
/// so the topology stays undirected). "Ahead" is the vertex's heading rounded to a lattice axis.
/// Why: a joint lattice's neighbours move x or y alone or turn on the spot, motions a car makes
/// only with loops of about 2 pi r (Dubins) that hit any wall near, and its path of such steps was
/// 1.5-2x RRTConnect's on Reeds-Shepp (issue 26). With a spacing of about the turning radius over
/// k a quarter turn is one arc; k > 1 where the radius is large against the world
/// (LatticeSizing.h: carLatticeSize()), so that the world has cells enough across for its passages.
class CarLattice final : public ConfigurationGraph {
  public:
    /// @param lattice of three joints: x, y bounded, the heading continuous
    /// @param turningRadius the car's, for longestMotion()
    /// @param turnCells k: the steps a quarter turn goes ahead and aside
    /// @throws std::invalid_argument for another lattice or @p turnCells below 1
    CarLattice(std::shared_ptr<const JointLattice> lattice, double turningRadius, int turnCells = 1);

    /// Longer car motions than this between two neighbours are not the primitive the edge stands
    /// for (a forward-only car asked to back up drives a loop of 2 pi r + 1): the planner's sensor
    /// refuses them. kLongestMotion times the larger of the radius and the spacing: three quarter
    /// turns pass (a Dubins car's "back-left" is a turn of 3 pi / 2 the other way, and the one way
    /// out of room-3-boxes' start in bench/se2_defaults), full loops do not.
    double longestMotion() const { return longestMotion_; }
    static constexpr double kLongestMotion = 1.51 * 3.14159265358979323846;
    const JointLattice& lattice() const { return *lattice_; }
    int turnCells() const { return turnCells_; }

    // ConfigurationGraph: the lattice's
    int dof() const override { return lattice_->dof(); }
    const std::vector<JointLimits>& limits() const override { return lattice_->limits(); }
    Eigen::VectorXd configuration(VertexId v) const override { return lattice_->configuration(v); }
    VertexId nearest(const Eigen::VectorXd& q) const override { return lattice_->nearest(q); }

    // Graph. Neighbours in this order: ahead, ahead-left, ahead-right, back, back-left,
    // back-right, missing past the x and y bounds.
    void neighbors(VertexId v, std::vector<VertexId>& out) const override;
    std::uint64_t idBound() const override { return lattice_->idBound(); }
    std::optional<std::uint64_t> vertexCount() const override { return lattice_->vertexCount(); }
    bool isVertex(VertexId v) const override { return lattice_->isVertex(v); }
    void vertices(std::vector<VertexId>& out) const override { lattice_->vertices(out); }
    std::string describe(VertexId v) const override { return lattice_->describe(v); }
    bool scatteredIds() const override { return lattice_->scatteredIds(); }

  private:
    std::shared_ptr<const JointLattice> lattice_;
    std::vector<std::array<int, 2>> ahead_;  // per heading index: the step ahead in x and y indices
    double longestMotion_ = 0;
    int turnCells_ = 1;
};

/// @p graph's longestMotion() when it is a CarLattice, else no bound (infinity).
inline double longestCarMotion(const Graph* graph) {
    const auto* car = dynamic_cast<const CarLattice*>(graph);
    return car != nullptr ? car->longestMotion() : std::numeric_limits<double>::infinity();
}

}  // namespace sensorplan
