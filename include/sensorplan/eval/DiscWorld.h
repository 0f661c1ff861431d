#pragma once
/// @file Disc obstacles in the task plane of a planar arm, and the arm's sensor on a SheetGraph (figs. 7-22, 7-23).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/cspace/SheetGraph.h"
#include "sensorplan/eval/Random.h"
#include "sensorplan/kinematics/PlanarArm.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan::eval {

/// A round obstacle in the arm's plane (m).
struct Disc {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0.0;
};

/// Distance from @p p to the segment a-b.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Collision of a planar arm with discs, in the simplest geometry that serves ch. 7.4.6: each
/// link is the segment between consecutive joints (no thickness); it collides with a disc when
/// the segment comes within the disc's radius of its centre (touching counts).
class DiscWorld {
  public:
    DiscWorld(PlanarArm arm, std::vector<Disc> discs);

    const PlanarArm& arm() const { return arm_; }
    const std::vector<Disc>& discs() const { return discs_; }

    /// True when some link at configuration @p q touches a disc.
    bool collides(const Eigen::VectorXd& q) const;

    /// True when the straight joint motion from @p from to @p to (interpolateJoints) is free: it
    /// is sampled at t = k / n, k = 0..n, with n the least number of steps that moves no joint by
    /// more than @p step (rad) between samples. Symmetric: (a, b) and (b, a) sample the same poses.
    /// @pre step > 0
    bool motionFree(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double step) const;

  private:
    PlanarArm arm_;
    std::vector<Disc> discs_;
};

/// The arm's trial motions on a SheetGraph among discs (the "force sensor" of ch. 2.3 in
/// simulation): a move u -> v succeeds iff DiscWorld::motionFree(q(u), q(v), step). Every edge is
/// evaluated once at construction, so the sensor doubles as the oracle (trueNeighbors).
class SheetDiscSensor : public Sensor {
  public:
    /// @param step rad, > 0: the motion sampling step of DiscWorld::motionFree
    /// @throws std::invalid_argument for step <= 0.
    SheetDiscSensor(const SheetGraph& graph, const DiscWorld& world, double step = 0.02);

    bool tryMove(VertexId from, VertexId to) override { return passable(from, to); }

    /// @pre u, v adjacent in the graph (otherwise false).
    bool passable(VertexId u, VertexId v) const;
    /// True when the configuration of @p v is collision-free.
    bool free(VertexId v) const { return free_[static_cast<std::size_t>(v)] != 0; }
    void trueNeighbors(VertexId v, std::vector<VertexId>& out) const;
    /// Vertices reachable from @p start over passable edges (1 = reachable).
    std::vector<char> reachable(VertexId start) const;
    std::size_t closedEdgeCount() const { return closedEdges_; }
    std::size_t freeVertexCount() const;

  private:
    const SheetGraph& graph_;
    std::vector<std::uint8_t> free_;
    std::vector<std::uint64_t> offsets_;  // same CSR order as graph_.neighbors
    std::vector<VertexId> targets_;
    std::vector<std::uint8_t> open_;
    std::size_t closedEdges_ = 0;
};

/// The thesis's arm of ch. 7.4.6 and its random obstacles.
struct ArmWorldSpec {
    int gridSide = 20;                    ///< task grid cells per side, base at the grid's centre
    double cellSize = 1.0;                ///< m; 20 cells of 1 m span the reach 5 + 5 each way
    double link1 = 5.0;                   ///< m
    double link2 = 5.0;                   ///< m
    double jointLimit = 2.0 * kPi / 3.0;  ///< rad; both joints within [-jointLimit, jointLimit]
    double maxClosedFraction = 0.4;       ///< target closed share f of the joint graph's edges ~ U[0, this]
    int maxDiscs = 200;                   ///< safety bound on the discs placed to reach the target
    double minRadius = 0.5;               ///< m
    double maxRadius = 1.5;               ///< m
    double baseClearance = 1.0;           ///< m: discs keep this far from the base (else link 1 is always hit)
    double motionStep = 0.02;             ///< rad, motion sampling step
};

/// The arm (links link1, link2; joint limits +-jointLimit; base at the origin).
PlanarArm thesisArm(const ArmWorldSpec& spec);
/// Its task grid: gridSide x gridSide cells of cellSize centred on the base.
TaskGrid thesisTaskGrid(const ArmWorldSpec& spec);

/// Discs for @p graph, drawn as the grid worlds are (GridWorldSpec): a target fraction f of the
/// joint graph's E edges is drawn uniformly from [0, maxClosedFraction]; discs (centre uniform in
/// the task grid's square, radius uniform in [minRadius, maxRadius], redrawn when closer than
/// baseClearance to the base) are added one by one until at least round(f E) edges are closed
/// (or maxDiscs are placed).
std::vector<Disc> randomDiscs(const ArmWorldSpec& spec, const SheetGraph& graph, Rng& rng);

/// A random arm find-goal problem with a reachable goal.
struct ArmFindProblem {
    std::vector<Disc> discs;
    VertexId start = kNoVertex;  ///< a collision-free vertex drawn uniformly
    std::size_t goalCell = 0;    ///< a task cell with at least one vertex, not the start's cell
    std::size_t rejectedDraws = 0;
};
/// Draws discs, a start among the free vertices and a goal cell among the cells with vertices,
/// and redraws all three until some vertex of the goal's group is reachable from the start.
/// @throws std::runtime_error after 100000 rejected draws.
ArmFindProblem randomArmFindProblem(const ArmWorldSpec& spec, const SheetGraph& graph, Rng& rng);

/// A random arm cover-goal problem: discs and a start among the free vertices (redrawn only when
/// no vertex is free).
struct ArmCoverProblem {
    std::vector<Disc> discs;
    VertexId start = kNoVertex;
};
ArmCoverProblem randomArmCoverProblem(const ArmWorldSpec& spec, const SheetGraph& graph, Rng& rng);

}  // namespace sensorplan::eval
