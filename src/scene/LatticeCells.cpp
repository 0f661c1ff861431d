#include "LatticeCells.h"

#include <atomic>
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
};

/// linkFrames' step for joint @p w at value @p i: t * origin, then the joint's motion. Eigen's
/// Transform::rotate multiplies the linear part by the rotation's matrix, so passing the matrix
/// AngleAxis::toRotationMatrix made beforehand gives the same numbers as passing the AngleAxis.
Eigen::Isometry3d step(const Eigen::Isometry3d& t, const WalkJoint& w, std::size_t i) {
    Eigen::Isometry3d next = t * w.joint->origin;
    if (w.joint->type == JointType::Revolute)
        next.rotate(w.rotations[i]);
    else
        next.translate(w.shifts[i]);
    return next;
}

}  // namespace

std::vector<std::uint32_t> latticeToolCells(
    const SerialChain& chain, const JointLattice& lattice, const std::vector<int>& active, const Eigen::VectorXd& held,
    const std::function<std::optional<std::size_t>(const Eigen::Vector3d&)>& cellOfTool, unsigned threads) {
    const std::size_t dof = static_cast<std::size_t>(chain.dof());
    if (held.size() != chain.dof() || active.size() != static_cast<std::size_t>(lattice.dof()))
        throw std::invalid_argument("latticeToolCells: " + std::to_string(held.size()) + " held values and " +
                                    std::to_string(active.size()) + " active joints for a " + std::to_string(dof) +
                                    "-joint chain and a " + std::to_string(lattice.dof()) + "-joint lattice");
    std::vector<WalkJoint> walk(dof);
    for (std::size_t j = 0; j < dof; ++j) walk[j].joint = &chain.joints()[j];
    std::vector<double> values;
    std::uint64_t stride = 1;
    for (std::size_t k = 0; k < active.size(); ++k) {
        const int j = active[k];
        if (j < 0 || static_cast<std::size_t>(j) >= dof || walk[static_cast<std::size_t>(j)].stride != 0)
            throw std::invalid_argument("latticeToolCells: active joint " + std::to_string(j) +
                                        " is not a joint "
                                        "of the chain, or named twice");
        WalkJoint& w = walk[static_cast<std::size_t>(j)];
        w.stride = stride;
        const int steps = lattice.steps()[k];
        for (int i = 0; i < steps; ++i) {
            const double v = lattice.value(static_cast<int>(k), i);
            if (w.joint->type == JointType::Revolute)
                w.rotations.push_back(Eigen::AngleAxisd(v, w.joint->axis).toRotationMatrix());
            else
                w.shifts.push_back(v * w.joint->axis);
        }
        stride *= static_cast<std::uint64_t>(steps);
    }
    for (std::size_t j = 0; j < dof; ++j) {
        WalkJoint& w = walk[j];
        if (w.count() != 0) continue;
        const double v = held[static_cast<Eigen::Index>(j)];
        if (w.joint->type == JointType::Revolute)
            w.rotations.push_back(Eigen::AngleAxisd(v, w.joint->axis).toRotationMatrix());
        else
            w.shifts.push_back(v * w.joint->axis);
    }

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

    const std::size_t tasks = walk[split].count();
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
    return cells;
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
