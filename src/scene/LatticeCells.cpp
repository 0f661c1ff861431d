#include "LatticeCells.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace sensorplan::scene_detail {
namespace {

/// One joint of the walk: its lattice values' motions, precomputed, and its id stride.
struct WalkJoint {
    const Joint* joint = nullptr;
    std::vector<Eigen::Matrix3d> rotations;  // revolute: AngleAxis(value, axis) as a matrix
    std::vector<Eigen::Vector3d> shifts;     // prismatic: value * axis
    std::uint64_t stride = 0;                // id step of one lattice value (0: a held joint)
    std::size_t count() const { return joint->type == JointType::Revolute ? rotations.size() : shifts.size(); }
    /// The motion of value @p v, after the others.
    void add(double v) {
        if (joint->type == JointType::Revolute)
            rotations.push_back(Eigen::AngleAxisd(v, joint->axis).toRotationMatrix());
        else
            shifts.push_back(v * joint->axis);
    }
    /// How far the joint's motion can move a point off its origin: 0 for a revolute joint, the
    /// longest shift for a prismatic one.
    double reach() const {
        double r = 0.0;
        for (const Eigen::Vector3d& s : shifts) r = std::max(r, s.norm());
        return r;
    }
};

/// @p at (a frame times joint @p w's origin) moved by the joint at value @p i, as linkFrames does it.
Eigen::Isometry3d moved(Eigen::Isometry3d at, const WalkJoint& w, std::size_t i) {
    if (w.joint->type == JointType::Revolute)
        at.rotate(w.rotations[i]);
    else
        at.translate(w.shifts[i]);
    return at;
}

/// linkFrames' step for joint @p w at value @p i: t * origin, then the joint's motion. Eigen's
/// Transform::rotate multiplies the linear part by the rotation's matrix, so passing the matrix
/// AngleAxis::toRotationMatrix made beforehand gives the same numbers as passing the AngleAxis.
Eigen::Isometry3d step(const Eigen::Isometry3d& t, const WalkJoint& w, std::size_t i) {
    return moved(t * w.joint->origin, w, i);
}

/// The walk's joints of @p chain on @p lattice: graph joint k is chain joint active[k], the others
/// held at held[j] (one value each). @p who names the caller in the exception.
std::vector<WalkJoint> walkJoints(const SerialChain& chain, const JointLattice& lattice, const std::vector<int>& active,
                                  const Eigen::VectorXd& held, const std::string& who) {
    const std::size_t dof = static_cast<std::size_t>(chain.dof());
    if (held.size() != chain.dof() || active.size() != static_cast<std::size_t>(lattice.dof()))
        throw std::invalid_argument(who + ": " + std::to_string(held.size()) + " held values and " +
                                    std::to_string(active.size()) + " active joints for a " + std::to_string(dof) +
                                    "-joint chain and a " + std::to_string(lattice.dof()) + "-joint lattice");
    std::vector<WalkJoint> walk(dof);
    for (std::size_t j = 0; j < dof; ++j) walk[j].joint = &chain.joints()[j];
    std::uint64_t stride = 1;
    for (std::size_t k = 0; k < active.size(); ++k) {
        const int j = active[k];
        if (j < 0 || static_cast<std::size_t>(j) >= dof || walk[static_cast<std::size_t>(j)].stride != 0)
            throw std::invalid_argument(who + ": active joint " + std::to_string(j) +
                                        " is not a joint of the chain, or named twice");
        WalkJoint& w = walk[static_cast<std::size_t>(j)];
        w.stride = stride;
        const int steps = lattice.steps()[k];
        for (int i = 0; i < steps; ++i) w.add(lattice.value(static_cast<int>(k), i));
        stride *= static_cast<std::uint64_t>(steps);
    }
    for (std::size_t j = 0; j < dof; ++j)
        if (walk[j].count() == 0) walk[j].add(held[static_cast<Eigen::Index>(j)]);
    return walk;
}

/// Runs task(0) .. task(tasks - 1) on up to @p threads threads (the calling one among them); the
/// first exception a task throws stops the others from starting tasks and is rethrown.
void runTasks(std::size_t tasks, unsigned threads, const std::function<void(std::size_t)>& task) {
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto work = [&] {
        try {
            for (std::size_t t; !stop && (t = next.fetch_add(1)) < tasks;) task(t);
        } catch (...) {
            const std::lock_guard<std::mutex> lock(errorMutex);
            if (!error) error = std::current_exception();
            stop = true;
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < std::min<std::size_t>(threads, tasks); ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

}  // namespace

std::vector<std::uint32_t> latticeToolCells(
    const SerialChain& chain, const JointLattice& lattice, const std::vector<int>& active, const Eigen::VectorXd& held,
    const std::function<std::optional<std::size_t>(const Eigen::Vector3d&)>& cellOfTool, unsigned threads) {
    const std::size_t dof = static_cast<std::size_t>(chain.dof());
    const std::vector<WalkJoint> walk = walkJoints(chain, lattice, active, held, "latticeToolCells");

    std::vector<std::uint32_t> cells(static_cast<std::size_t>(lattice.idBound()), kNoLatticeCell);
    // The first joint with more than one value splits the work: each of its values is one task.
    std::size_t split = 0;
    while (split + 1 < dof && walk[split].count() == 1) ++split;
    Eigen::Isometry3d before = chain.base();
    for (std::size_t j = 0; j < split; ++j) before = step(before, walk[j], 0);

    const Eigen::Isometry3d& tool = chain.tool();
    // Depth-first over joints split+1.. with the frame of each prefix kept in frames[j].
    auto task = [&](std::size_t value) {
        std::vector<Eigen::Isometry3d> frames(dof);
        std::vector<std::size_t> index(dof, 0);
        frames[split] = step(before, walk[split], value);
        const std::uint64_t base = value * walk[split].stride;
        std::size_t j = split + 1;  // the joint whose frame is formed next
        std::uint64_t id = base;
        for (;;) {
            if (j == dof) {
                const std::optional<std::size_t> c = cellOfTool((frames[dof - 1] * tool).translation());
                if (c) cells[static_cast<std::size_t>(id)] = static_cast<std::uint32_t>(*c);
                // Next setting: advance the deepest joint that has values left, reset the ones after.
                std::size_t k = dof;
                bool advanced = false;
                while (!advanced && k > split + 1) {
                    --k;
                    id -= index[k] * walk[k].stride;
                    if (++index[k] < walk[k].count()) {
                        id += index[k] * walk[k].stride;
                        advanced = true;
                    } else {
                        index[k] = 0;
                    }
                }
                if (!advanced) return;  // every setting after split's value is done
                j = k;
            }
            frames[j] = step(frames[j - 1], walk[j], index[j]);
            ++j;
        }
    };

    runTasks(walk[split].count(), threads, task);
    return cells;
}

namespace {

/// latticeVerticesNear's depth-first walk below one value of its first moving joint.
struct NearWalk {
    const std::vector<WalkJoint>& walk;
    const Eigen::Isometry3d& tool;
    const Eigen::AlignedBox3d& box;
    const std::vector<double>& reach;  // reach[j]: how far the tool can be from joint j's origin
    double slack;
    const NearWalkLimits& limits;
    std::atomic<std::uint64_t>& visitsSpent;  // all parts' visits (leaves and cuts) and vertices found, flushed
    std::atomic<std::uint64_t>& nearSpent;
    std::vector<VertexId> near;
    NearWalkCount count;
    std::uint64_t unflushed = 0;  // visits since the last flush
    std::size_t nearFlushed = 0;

    /// Adds this part's visits and finds to the shared totals; throws when they pass the limits.
    void flush() {
        const std::uint64_t visits = visitsSpent += unflushed;
        const std::uint64_t found = nearSpent += near.size() - nearFlushed;
        unflushed = 0;
        nearFlushed = near.size();
        if (visits > limits.maxVisits)
            throw std::length_error("more than " + std::to_string(limits.maxVisits) +
                                    " joint settings lie within the chain's reach of the goal");
        if (found > limits.maxNear)
            throw std::length_error("more than " + std::to_string(limits.maxNear) + " vertices put the tool there");
    }
    void visited() {
        if (++unflushed == 4096) flush();
    }

    /// The settings of joints j.. after @p before, the frame of joints ..j-1 (vertex id so far @p id).
    void visit(std::size_t j, const Eigen::Isometry3d& before, std::uint64_t id) {
        if (j == walk.size()) {
            ++count.leaves;
            visited();
            if (box.exteriorDistance((before * tool).translation()) <= slack) near.push_back(id);
            return;
        }
        const Eigen::Isometry3d at = before * walk[j].joint->origin;
        if (box.exteriorDistance(at.translation()) > reach[j] + slack) {
            ++count.pruned;
            visited();
            return;
        }
        for (std::size_t i = 0; i < walk[j].count(); ++i) visit(j + 1, moved(at, walk[j], i), id + i * walk[j].stride);
    }
};

}  // namespace

std::vector<VertexId> latticeVerticesNear(const SerialChain& chain, const JointLattice& lattice,
                                          const std::vector<int>& active, const Eigen::VectorXd& held,
                                          const Eigen::AlignedBox3d& box, const NearWalkLimits& limits,
                                          unsigned threads, NearWalkCount* count) {
    const std::size_t dof = static_cast<std::size_t>(chain.dof());
    const std::vector<WalkJoint> walk = walkJoints(chain, lattice, active, held, "latticeVerticesNear");
    const Eigen::Isometry3d& tool = chain.tool();
    // reach[j] bounds |tool point - joint j's origin| over every setting of joints j..: rotations
    // keep lengths, so it is the later origins' offsets, the tool's and the longest prismatic shifts.
    std::vector<double> reach(dof + 1, 0.0);
    reach[dof] = tool.translation().norm();
    for (std::size_t j = dof; j-- > 0;)
        reach[j] =
            walk[j].reach() + (j + 1 < dof ? walk[j + 1].joint->origin.translation().norm() : 0.0) + reach[j + 1];
    // Rounding of the frames (a few ulps of the coordinates): the walk keeps what is that near. A
    // side may be unbounded (a planar arm's height band): its infinite coordinates give no scale.
    double scale = 1.0 + reach[0] + chain.base().translation().norm();
    for (const Eigen::Vector3d& corner : {box.min(), box.max()})
        for (const double x : corner)
            if (std::isfinite(x))
                scale = std::max(scale, 1.0 + reach[0] + chain.base().translation().norm() + std::abs(x));
    const double slack = 1e-9 * scale;

    std::size_t split = 0;  // the first joint with more than one value: each of its values is one task
    while (split + 1 < dof && walk[split].count() == 1) ++split;
    Eigen::Isometry3d before = chain.base();
    for (std::size_t j = 0; j < split; ++j) before = step(before, walk[j], 0);
    const Eigen::Isometry3d at = before * walk[split].joint->origin;
    std::vector<NearWalk> parts;
    parts.reserve(walk[split].count());
    std::atomic<std::uint64_t> visitsSpent{0}, nearSpent{0};
    for (std::size_t i = 0; i < walk[split].count(); ++i)
        parts.push_back({walk, tool, box, reach, slack, limits, visitsSpent, nearSpent, {}, {}});
    NearWalkCount total;
    if (box.exteriorDistance(at.translation()) <= reach[split] + slack)
        runTasks(parts.size(), threads, [&](std::size_t i) {
            parts[i].visit(split + 1, moved(at, walk[split], i), i * walk[split].stride);
            parts[i].flush();
        });
    else
        total.pruned = 1;
    std::vector<VertexId> near;
    for (const NearWalk& p : parts) {
        near.insert(near.end(), p.near.begin(), p.near.end());
        total.pruned += p.count.pruned;
        total.leaves += p.count.leaves;
    }
    std::sort(near.begin(), near.end());
    if (count) *count = total;
    return near;
}

LazyCells::LazyCells(Compute compute) : compute_(std::move(compute)), shards_(new Shard[kShards]) {}

std::optional<std::size_t> LazyCells::cell(VertexId v) const {
    Shard& shard = shards_[static_cast<std::size_t>((v * 0x9E3779B97F4A7C15ull) >> 58)];  // 64 shards
    {
        const std::lock_guard<std::mutex> lock(shard.mutex);
        if (const auto it = shard.cells.find(v); it != shard.cells.end())
            return it->second == kNone ? std::nullopt : std::optional<std::size_t>(it->second);
    }
    const std::optional<std::size_t> c = compute_(v);  // outside the lock: other threads go on meanwhile
    const std::lock_guard<std::mutex> lock(shard.mutex);
    shard.cells.emplace(v, c ? *c : kNone);
    return c;
}

std::size_t LazyCells::memoised() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < kShards; ++i) {
        const std::lock_guard<std::mutex> lock(shards_[i].mutex);
        n += shards_[i].cells.size();
    }
    return n;
}

}  // namespace sensorplan::scene_detail
