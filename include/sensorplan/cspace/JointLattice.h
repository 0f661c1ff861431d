#pragma once
/// @file An implicit N-D regular lattice over joint space: the graph of the OMPL-facing planners.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/cspace/ConfigurationGraph.h"
#include "sensorplan/graph/MixedRadixIds.h"
#include "sensorplan/kinematics/JointLimits.h"

namespace sensorplan {

/// A regular lattice over the joint ranges of an N-joint arm, held implicitly: construction is
/// O(N) and no per-vertex data is stored, so a 6-DOF lattice of 32 steps per joint (2^30
/// vertices) costs nothing until explored. Joint j has steps_j >= 2 values:
///  - bounded joint: lo + i (hi - lo) / (steps - 1), i = 0..steps-1 (both limits included); the
///    lattice stops at the limits (no neighbour past them);
///  - continuous joint: lo + i 2 pi / steps, covering [lo, lo + 2 pi) without a duplicate; the
///    lattice wraps (value steps-1 and value 0 are neighbours, moving the short way round).
/// Vertex id: mixed radix, joint 0 least significant: id = i_0 + s_0 (i_1 + s_1 (i_2 + ...)).
/// Neighbours, in this order (the graph order): joint 0 +1, joint 0 -1, joint 1 +1, joint 1 -1, ...
/// (up to 2N; missing at a bound; on a continuous joint of 2 steps the +1 and -1 neighbour coincide
/// and is listed once), or along a line when the lattice is alongLine(). Every agent breaks its ties
/// in this order (Graph::neighbors), so on a lattice, where most steps toward a goal tie under the
/// L1 metric, it is the path's policy. Every edge is the straight motion jointDifference(limits(), q(u), q(v)).
/// Final: mixedRadixIds() promises the bound is the digits' distance, which a derived class could break.
class JointLattice final : public ConfigurationGraph {
  public:
    /// vertexCount() is reported (and vertices() allowed) up to this many vertices.
    static constexpr std::uint64_t kEnumerableLimit = std::uint64_t{1} << 26;
    /// Products of steps at or above this are refused.
    static constexpr std::uint64_t kIdLimit = std::uint64_t{1} << 62;

    /// @param limits one per joint (validated; bounded joints need lo < hi)
    /// @param steps one per joint, each >= 2
    /// @throws std::invalid_argument naming the joint and value for bad limits or steps, a size
    ///         mismatch, no joints, or "lattice too large" (naming the steps) when the product of
    ///         the steps reaches kIdLimit.
    JointLattice(std::vector<JointLimits> limits, std::vector<int> steps);
    /// The same number of steps on every joint.
    JointLattice(std::vector<JointLimits> limits, int steps);

    const std::vector<int>& steps() const { return steps_; }
    /// Lattice spacing of joint @p j (rad or m).
    double spacing(int j) const { return spacing_.at(static_cast<std::size_t>(j)); }

    /// Per-joint indices of @p v. @pre isVertex(v)
    std::vector<int> indices(VertexId v) const;
    /// The vertex of per-joint indices. @throws std::invalid_argument for a wrong size or an index out of range
    VertexId id(const std::vector<int>& indices) const;
    /// Joint value of index @p i on joint @p j.
    double value(int j, int i) const;

    /// This lattice with its neighbours listed along the straight line in joint space from @p from
    /// to @p to (the one RRTConnect's connect tries first; the OMPL planners' `tie_order` =
    /// straight), a Bresenham-like interleaving of the joints: at vertex v the joints come in order
    /// of the share of their from-to difference (in steps, the short way round on continuous joints)
    /// still left at v, largest first; a joint with none to cover comes first when v is off its
    /// value, last when on it; equal shares keep joint order. Each joint's step toward @p to comes
    /// before its step away (+1 first when it is on its value, or half way round). Only the order
    /// changes: the same vertices, edges and bound. @pre isVertex(from), isVertex(to)
    /// @throws std::invalid_argument when @p from or @p to is not a vertex
    JointLattice alongLine(VertexId from, VertexId to) const;
    /// True when neighbors() lists along a line (alongLine()).
    bool ordersAlongLine() const { return !lineTo_.empty(); }

    // ConfigurationGraph (taskGroups: the enumerating one; @throws std::logic_error above kEnumerableLimit)
    int dof() const override { return static_cast<int>(limits_.size()); }
    const std::vector<JointLimits>& limits() const override { return limits_; }
    /// Configuration of @p v; continuous joints in [lo, lo + 2 pi). @pre isVertex(v)
    Eigen::VectorXd configuration(VertexId v) const override;
    /// The vertex closest to @p q joint by joint: bounded joints clamped into range, continuous
    /// joints wrapped. @throws std::invalid_argument for a wrong size or non-finite values
    VertexId nearest(const Eigen::VectorXd& q) const override;

    // Graph
    void neighbors(VertexId v, std::vector<VertexId>& out) const override;
    std::uint64_t idBound() const override { return idBound_; }
    std::optional<std::uint64_t> vertexCount() const override;
    bool isVertex(VertexId v) const override { return v < idBound_; }
    /// L1 over joint indices; on a continuous joint the short way round.
    std::uint64_t distanceLowerBound(VertexId a, VertexId b) const override;
    /// The ids' digits (joint indices): distanceLowerBound() is exactly their L1 distance.
    const MixedRadixIds* mixedRadixIds() const override;
    /// @throws std::logic_error when vertexCount() is std::nullopt
    void vertices(std::vector<VertexId>& out) const override;
    /// "[i0, i1, ...]".
    std::string describe(VertexId v) const override;
    /// Three or more joints and more than kDenseIds ids.
    bool scatteredIds() const override { return dof() >= 3 && idBound_ > kDenseIds; }
    /// Lattices up to this many ids keep dense per-vertex tables whatever their joints.
    static constexpr std::uint64_t kDenseIds = std::uint64_t{1} << 16;

  private:
    std::vector<JointLimits> limits_;
    std::vector<int> steps_;
    std::vector<double> spacing_;
    std::vector<std::uint64_t> stride_;
    std::uint64_t idBound_ = 1;
    MixedRadixIds radix_;  // the same digits: steps_, continuous joints wrapping
    // alongLine(): the line's end (digits) and each joint's steps from its start to it; empty: graph order.
    std::vector<std::int64_t> lineTo_;
    std::vector<std::int64_t> lineSteps_;

    /// Signed steps from index @p i to @p target on joint @p j, the short way round on a continuous
    /// joint (+ when half way round).
    std::int64_t stepsTo(std::size_t j, std::int64_t i, std::int64_t target) const;
    /// Appends joint @p j's neighbours of @p v (digit @p i), the + one first when @p plusFirst.
    void appendJoint(VertexId v, std::size_t j, std::uint64_t i, bool plusFirst, std::vector<VertexId>& out) const;
    void neighborsAlongLine(VertexId v, std::vector<VertexId>& out) const;
};

/// A lattice of about @p steps values per joint over @p limits, shifted so that @p q is a vertex:
/// a continuous joint's circle of values starts at q; a bounded joint keeps the spacing
/// (hi - lo) / (steps - 1) but its values are shifted so one falls on q, those outside the limits
/// dropped (so it may have one value fewer), as long as two or more remain (else it is left as it
/// was, as is a joint whose q is outside its limits or not finite). The rule of the OMPL planner's
/// `anchor_lattice`. @throws std::invalid_argument as the JointLattice constructor, or for a q of
/// the wrong size
JointLattice anchoredLattice(std::vector<JointLimits> limits, std::vector<int> steps, const Eigen::VectorXd& q);

}  // namespace sensorplan
