#pragma once
/// @file The thesis's joint-space graph of a planar 2- or 3-link arm: IK sheets over a task grid (ch. 4.3-4.5).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sensorplan/cspace/ConfigurationGraph.h"
#include "sensorplan/cspace/TaskGrid.h"
#include "sensorplan/kinematics/PlanarArm.h"

namespace sensorplan {

/// When SheetGraph joins the two elbows near the inner workspace boundary (eq. 4.5).
enum class InnerCrossEdges {
    Auto,    ///< only when joints 1 and 2 turn all the way round (JointLimits::fullTurn), as the thesis
    Always,  ///< whenever both vertices exist
    Never,
};

/// Tunables of SheetGraph. Every field has the thesis's value by default.
struct SheetGraphOptions {
    /// 3-link arms: tool angles phi = 2 pi k / phiSamples (thesis: 8, i.e. 0, pi/4, ..., 7 pi/4); >= 1.
    int phiSamples = PlanarArm::kDefaultPhiSamples;
    /// Eq. 4.4: outer cross edges where outerRingFraction (a1 + a2) <= r <= a1 + a2; in [0, 1].
    double outerRingFraction = 0.8;
    /// Eq. 4.5: inner cross edges where |a1 - a2| <= r <= innerRingFactor |a1 - a2|; >= 1.
    double innerRingFactor = 1.5;
    InnerCrossEdges innerEdges = InnerCrossEdges::Auto;
    /// rad, > 0. A same-sheet or phi edge whose motion (jointDifference) moves some joint by more
    /// than this is left out and counted in droppedEdgeCount(): it would not be a local motion
    /// but a sweep across the joint range (see the class comment). Cross edges are exempt.
    double maxJointStep = kPi;
};

/// Joint-space graph of a planar 2- or 3-link arm over a task grid (thesis ch. 4.3, 4.4).
///
/// Sheets: one per IK branch. 2 links: elbow up and elbow down (fig. 4-3). 3 links: 2 x
/// phiSamples sheets, one per (phi, elbow) (fig. 4-8, table 4.1). A vertex is a (task cell,
/// sheet) pair whose IK solution at the cell centre lies inside the joint limits; ids are dense,
/// 0..n-1, cell-major (cell index, then phi, then elbow Up before Down).
///
/// Edges (every edge the straight joint motion jointDifference(arm.limits(), q(u), q(v))):
///  - same sheet: between vertices whose cells are 4-adjacent;
///  - cross (elbow) edges, same cell and phi, Up <-> Down, where r = |G - base| satisfies eq. 4.4,
///    or eq. 4.5 (see InnerCrossEdges); G is the task point (2 links) or the wrist point
///    P - a3 (cos phi, sin phi) (3 links, eq. 4.7);
///  - phi edges (3 links), same cell and elbow, phi index k <-> k +- 1 mod phiSamples.
/// Neighbour order (the agents' tie-break): on the same sheet task x + 1, y + 1, x - 1, y - 1
/// (TaskGrid::neighbors), then the other elbow, then phi + 1, then phi - 1.
///
/// Continuity: configurations are fitted into the limits (JointLimits::fitAngle), so a
/// continuous joint's value jumps from +pi to -pi across a line in task space; the edge there is
/// kept, because its motion is the wrapped difference. A bounded joint whose range reaches a full
/// turn (e.g. [-pi, pi] with stops) has the same jump but cannot move the short way: such edges
/// move a joint by nearly 2 pi and are dropped by maxJointStep -- the sheet is cut along that
/// line. With the thesis's limits [-2 pi/3, 2 pi/3] no edge is dropped.
class SheetGraph : public ConfigurationGraph {
  public:
    /// Largest number of vertices accepted.
    static constexpr std::uint64_t kMaxVertices = std::uint64_t{1} << 26;

    /// Per-vertex data.
    struct VertexInfo {
        std::size_t cell = 0;
        int phiIndex = 0;  ///< 0 for 2-link arms
        Elbow elbow = Elbow::Up;
    };

    /// @throws std::invalid_argument for an arm that is not 2- or 3-link, bad options (naming the
    ///         field and value) or more than kMaxVertices vertices.
    SheetGraph(const TaskGrid& grid, const PlanarArm& arm, const SheetGraphOptions& options = {});

    const TaskGrid& grid() const { return grid_; }
    const PlanarArm& arm() const { return arm_; }
    const SheetGraphOptions& options() const { return options_; }

    /// 2 for a 2-link arm, 2 * phiSamples for a 3-link arm.
    int sheetCount() const { return sheetCount_; }
    int phiCount() const { return sheetCount_ / 2; }
    /// Sheet number of (phi index, elbow): 2 * phiIndex + elbow.
    static int sheetIndex(int phiIndex, Elbow elbow) { return 2 * phiIndex + static_cast<int>(elbow); }

    // --- per-vertex data. @pre isVertex(v)
    const VertexInfo& info(VertexId v) const { return info_[static_cast<std::size_t>(v)]; }
    std::size_t cell(VertexId v) const { return info(v).cell; }
    int phiIndex(VertexId v) const { return info(v).phiIndex; }
    Elbow elbow(VertexId v) const { return info(v).elbow; }
    int sheet(VertexId v) const { return sheetIndex(info(v).phiIndex, info(v).elbow); }
    /// Task point (the cell centre), m.
    Eigen::Vector2d point(VertexId v) const { return grid_.center(cell(v)); }
    /// 3-link: tool angle phi of the vertex's sheet, rad; 2-link: 0.
    double phi(VertexId v) const;

    /// The vertex of @p cell on a sheet, or kNoVertex when that IK solution does not exist.
    VertexId vertexAt(std::size_t cell, int phiIndex, Elbow elbow) const;

    /// Goal group of a task cell (ch. 4.5): every vertex mapping onto @p cell, in id order
    /// (possibly empty). @throws std::out_of_range for a cell outside the grid.
    /// A cell whose group is empty is out of reach of every arm solution.
    std::vector<VertexId> group(std::size_t cell) const;
    /// Every task cell's group (cell order): the cover-goal goals are GoalSet::fromGroups(taskGroups().groups()).
    TaskGroups taskGroups() const;

    // ConfigurationGraph: the arm's joints and limits.
    int dof() const override { return arm_.dof(); }
    const std::vector<JointLimits>& limits() const override { return arm_.limits(); }
    /// Joint configuration, rad (size arm().dof()).
    Eigen::VectorXd configuration(VertexId v) const override;
    /// The vertex whose configuration is closest to @p q (jointDistance: continuous joints
    /// wrapped), ties to the lower id; kNoVertex for an empty graph.
    /// @throws std::invalid_argument when q.size() != arm().dof() or q is not finite
    VertexId nearest(const Eigen::VectorXd& q) const override;
    /// The vertices' own cells, taskGroups(): each vertex is an IK solution at its cell's centre,
    /// so @p map is not called. @throws std::invalid_argument when @p cellCount is not the grid's
    std::optional<TaskGroups> taskGroups(const TaskMap& map, std::size_t cellCount,
                                         const std::function<bool()>& shouldStop = {},
                                         unsigned threads = 1) const override;

    // --- edge statistics (each undirected edge counted once)
    std::uint64_t edgeCount() const { return adjacency_.size() / 2; }
    std::uint64_t sheetEdgeCount() const { return sheetEdges_; }
    std::uint64_t crossEdgeCount() const { return crossEdges_; }
    /// Cross edges satisfying eq. 4.4 / eq. 4.5 (an edge satisfying both counts in both).
    std::uint64_t outerCrossEdgeCount() const { return outerCross_; }
    std::uint64_t innerCrossEdgeCount() const { return innerCross_; }
    std::uint64_t phiEdgeCount() const { return phiEdges_; }
    /// Same-sheet and phi edges left out by maxJointStep.
    std::uint64_t droppedEdgeCount() const { return dropped_; }
    /// True when eq. 4.5 edges are made (InnerCrossEdges resolved).
    bool innerEdgesEnabled() const { return innerEnabled_; }

    // Graph
    void neighbors(VertexId v, std::vector<VertexId>& out) const override;
    std::uint64_t idBound() const override { return info_.size(); }
    std::optional<std::uint64_t> vertexCount() const override { return info_.size(); }
    bool isVertex(VertexId v) const override { return v < info_.size(); }
    void vertices(std::vector<VertexId>& out) const override;
    /// "(x, y) up" (2 links) or "(x, y) phi 3 down" (3 links).
    std::string describe(VertexId v) const override;

  private:
    /// @throws std::invalid_argument as the constructor
    void checkArmAndOptions() const;
    /// The IK solutions at every cell centre, on @p phis tool angles (1 for 2 links).
    void addVertices(int phis);
    /// Same-sheet, cross and phi edges (CSR), with their counts.
    void addEdges(int phis);
    bool local(VertexId u, VertexId v) const;
    void checkCell(std::size_t cell) const;

    TaskGrid grid_;
    PlanarArm arm_;
    SheetGraphOptions options_;
    int sheetCount_ = 2;
    bool innerEnabled_ = false;
    std::vector<VertexInfo> info_;
    std::vector<double> q_;               // dof values per vertex
    std::vector<VertexId> slot_;          // cell * sheetCount + sheet -> vertex or kNoVertex
    std::vector<std::uint64_t> offsets_;  // CSR adjacency
    std::vector<VertexId> adjacency_;
    std::uint64_t sheetEdges_ = 0, crossEdges_ = 0, outerCross_ = 0, innerCross_ = 0, phiEdges_ = 0, dropped_ = 0;
};

}  // namespace sensorplan
