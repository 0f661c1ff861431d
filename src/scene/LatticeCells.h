#pragma once
/// @file Task cells of lattice vertices: all at once for a serial chain's lattice, link frame by link
/// frame (latticeToolCells), or one vertex at a time on first ask, memoised (LazyCells); and the
/// vertices whose tool may lie in a box, by a walk that drops what cannot reach it (latticeVerticesNear).
/// Scene loading maps each lattice vertex to the task cell under its tool (Scene::taskGroups); done
/// vertex by vertex that is forward kinematics of the whole chain per vertex, most of the load time
/// of the bundled arm scenes. Walking the lattice from the base joint outwards instead computes each
/// link frame once per setting of the joints before it, and each joint's rotation once per lattice
/// value. Not installed: Scene's own helper.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sensorplan/core/Types.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/kinematics/SerialChain.h"

namespace sensorplan::scene_detail {

/// latticeToolCells' value for a vertex whose tool is in no cell.
constexpr std::uint32_t kNoLatticeCell = 0xffffffffu;

/// The cell of each vertex id of @p lattice (kNoLatticeCell for none), as
/// `cellOfTool(chain.endEffector(q).translation())` gives it for the vertex's arm configuration q:
/// graph joint k is the chain's joint active[k], every other joint j is held at held[j]. The frames
/// are formed with the same operations, in the same order, as SerialChain::linkFrames, so the cells
/// are bit-for-bit those of the vertex-by-vertex map. Work is split over @p threads (1 = the calling
/// thread only); the result does not depend on their number. @p cellOfTool must be safe to call from
/// several threads and return cells below kNoLatticeCell; an exception it throws is rethrown.
/// @throws std::invalid_argument when active, held and the chain do not match
std::vector<std::uint32_t> latticeToolCells(
    const SerialChain& chain, const JointLattice& lattice, const std::vector<int>& active, const Eigen::VectorXd& held,
    const std::function<std::optional<std::size_t>(const Eigen::Vector3d&)>& cellOfTool, unsigned threads);

/// What latticeVerticesNear visited: the settings of the first joints it dropped (a prefix whose
/// rest of the chain cannot reach the box) and the whole settings (vertices) whose tool it formed.
struct NearWalkCount {
    std::uint64_t pruned = 0;
    std::uint64_t leaves = 0;
};

/// How far latticeVerticesNear may go: settings visited (leaves and cut prefixes), vertices found.
struct NearWalkLimits {
    std::uint64_t maxVisits = ~std::uint64_t{0};
    std::uint64_t maxNear = ~std::uint64_t{0};
};

/// The vertex ids of @p lattice (ascending) whose tool point lies in @p box (world frame) or within
/// rounding (1e-9 of the scene's scale) of it, the frames formed as latticeToolCells forms them
/// (active and held as there), without visiting every vertex: walking from the base joint out, the
/// settings of joints ..j-1 are dropped when joint j's origin is farther from the box than the rest of
/// the chain reaches (the later joints' origin offsets, the longest prismatic shifts and the tool's
/// offset; rotations keep lengths). So the result holds every vertex whose tool point the box holds,
/// for a caller to check exactly; its size and @p count, not the lattice's, give the cost. Work is
/// split over @p threads; the result does not depend on their number.
/// @throws std::invalid_argument when active, held and the chain do not match
/// @throws std::length_error (saying which) when the walk passes @p limits, checked every few thousand visits
std::vector<VertexId> latticeVerticesNear(const SerialChain& chain, const JointLattice& lattice,
                                          const std::vector<int>& active, const Eigen::VectorXd& held,
                                          const Eigen::AlignedBox3d& box, const NearWalkLimits& limits,
                                          unsigned threads, NearWalkCount* count = nullptr);

/// The task cells of a graph too large to map vertex by vertex at load: a vertex's cell is computed
/// on first ask (@p compute, e.g. forward kinematics of the vertex's configuration) and memoised, so
/// memory grows with the vertices asked about, not with the graph (about 40 bytes per vertex asked).
/// Safe to call from several threads at once (the memo is split into independently locked shards;
/// @p compute runs outside the lock, so it must be safe to call concurrently, as pure FK is).
class LazyCells {
  public:
    using Compute = std::function<std::optional<std::size_t>(VertexId)>;
    explicit LazyCells(Compute compute);
    /// The cell of @p v: compute(v) the first time, the memo afterwards.
    std::optional<std::size_t> cell(VertexId v) const;
    /// Vertices whose cell has been computed so far.
    std::size_t memoised() const;

  private:
    static constexpr std::size_t kShards = 64;
    static constexpr std::size_t kNone = ~std::size_t{0};
    struct Shard {
        std::mutex mutex;
        std::unordered_map<VertexId, std::size_t> cells;  // kNone: in no cell
    };
    Compute compute_;
    std::unique_ptr<Shard[]> shards_;
};

}  // namespace sensorplan::scene_detail
