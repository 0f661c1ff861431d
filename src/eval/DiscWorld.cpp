#include "sensorplan/eval/DiscWorld.h"
#include "sensorplan/core/Text.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace sensorplan::eval {

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

DiscWorld::DiscWorld(PlanarArm arm, std::vector<Disc> discs) : arm_(std::move(arm)), discs_(std::move(discs)) {}

bool DiscWorld::collides(const Eigen::VectorXd& q) const {
    if (discs_.empty()) return false;
    const std::vector<Eigen::Vector2d> joints = arm_.jointPositions(q);
    for (const Disc& d : discs_)
        for (std::size_t i = 0; i + 1 < joints.size(); ++i)
            if (segmentDistance(d.centre, joints[i], joints[i + 1]) <= d.radius) return true;
    return false;
}

bool DiscWorld::motionFree(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double step) const {
    if (!(step > 0.0)) throw std::invalid_argument("DiscWorld::motionFree: step " + formatNumber(step) + " <= 0");
    if (discs_.empty()) return true;
    const Eigen::VectorXd delta = jointDifference(arm_.limits(), from, to);
    const double largest = delta.cwiseAbs().maxCoeff();
    const int n = std::max(1, static_cast<int>(std::ceil(largest / step)));
    for (int k = 0; k <= n; ++k) {
        // Sample k of n and sample n - k of the reverse motion are the same pose.
        const Eigen::VectorXd q = 2 * k <= n
                                      ? interpolateJoints(arm_.limits(), from, to, static_cast<double>(k) / n)
                                      : interpolateJoints(arm_.limits(), to, from, static_cast<double>(n - k) / n);
        if (collides(q)) return false;
    }
    return true;
}

SheetDiscSensor::SheetDiscSensor(const SheetGraph& graph, const DiscWorld& world, double step) : graph_(graph) {
    if (!(step > 0.0)) throw std::invalid_argument("SheetDiscSensor: step " + formatNumber(step) + " <= 0");
    const std::size_t n = static_cast<std::size_t>(graph.idBound());
    free_.resize(n);
    std::vector<Eigen::VectorXd> q(n);
    for (std::size_t v = 0; v < n; ++v) {
        q[v] = graph.configuration(v);
        free_[v] = world.collides(q[v]) ? 0 : 1;
    }
    std::vector<VertexId> nbrs;
    offsets_.assign(n + 1, 0);
    for (std::size_t v = 0; v < n; ++v) {
        offsets_[v] = targets_.size();
        graph.neighbors(v, nbrs);
        for (VertexId w : nbrs) {
            targets_.push_back(w);
            open_.push_back(0);
        }
    }
    offsets_[n] = targets_.size();
    // Each undirected edge is evaluated once (from its lower end) and written to both directions.
    for (std::size_t v = 0; v < n; ++v)
        for (std::uint64_t i = offsets_[v]; i < offsets_[v + 1]; ++i) {
            const VertexId w = targets_[i];
            if (w < v) continue;
            const bool ok = free_[v] && free_[w] && world.motionFree(q[v], q[w], step);
            open_[i] = ok;
            for (std::uint64_t j = offsets_[w]; j < offsets_[w + 1]; ++j)
                if (targets_[j] == v) open_[j] = ok;
            if (!ok) ++closedEdges_;
        }
}

bool SheetDiscSensor::passable(VertexId u, VertexId v) const {
    if (u >= free_.size()) return false;
    for (std::uint64_t i = offsets_[u]; i < offsets_[u + 1]; ++i)
        if (targets_[i] == v) return open_[i] != 0;
    return false;
}

void SheetDiscSensor::trueNeighbors(VertexId v, std::vector<VertexId>& out) const {
    out.clear();
    for (std::uint64_t i = offsets_[v]; i < offsets_[v + 1]; ++i)
        if (open_[i]) out.push_back(targets_[i]);
}

std::vector<char> SheetDiscSensor::reachable(VertexId start) const {
    std::vector<char> seen(free_.size(), 0);
    if (start >= free_.size() || !free_[start]) return seen;
    std::vector<VertexId> queue{start}, nbrs;
    seen[start] = 1;
    for (std::size_t i = 0; i < queue.size(); ++i) {
        trueNeighbors(queue[i], nbrs);
        for (VertexId w : nbrs)
            if (!seen[w]) {
                seen[w] = 1;
                queue.push_back(w);
            }
    }
    return seen;
}

std::size_t SheetDiscSensor::freeVertexCount() const {
    return static_cast<std::size_t>(std::count(free_.begin(), free_.end(), 1));
}

PlanarArm thesisArm(const ArmWorldSpec& spec) {
    const JointLimits limits = JointLimits::bounded(-spec.jointLimit, spec.jointLimit);
    return PlanarArm({spec.link1, spec.link2}, {limits, limits});
}

TaskGrid thesisTaskGrid(const ArmWorldSpec& spec) {
    return TaskGrid::centredOn(Eigen::Vector2d::Zero(), spec.gridSide, spec.gridSide, spec.cellSize);
}

std::vector<Disc> randomDiscs(const ArmWorldSpec& spec, const SheetGraph& graph, Rng& rng) {
    const double half = 0.5 * spec.gridSide * spec.cellSize;
    const double f = rng.uniform(0.0, spec.maxClosedFraction);
    const auto target = static_cast<std::size_t>(std::llround(f * static_cast<double>(graph.edgeCount())));
    const PlanarArm arm = thesisArm(spec);
    std::vector<Disc> discs;
    std::size_t closed = 0;
    while (closed < target && static_cast<int>(discs.size()) < spec.maxDiscs) {
        Disc d;
        do {
            d.centre = Eigen::Vector2d(rng.uniform(-half, half), rng.uniform(-half, half));
            d.radius = rng.uniform(spec.minRadius, spec.maxRadius);
        } while (d.centre.norm() - d.radius < spec.baseClearance);
        discs.push_back(d);
        closed = SheetDiscSensor(graph, DiscWorld(arm, discs), spec.motionStep).closedEdgeCount();
    }
    return discs;
}

namespace {

VertexId randomFreeVertex(const SheetDiscSensor& sensor, std::size_t n, Rng& rng) {
    std::vector<VertexId> free;
    for (VertexId v = 0; v < n; ++v)
        if (sensor.free(v)) free.push_back(v);
    return free.empty() ? kNoVertex : free[rng.below(free.size())];
}

}  // namespace

ArmFindProblem randomArmFindProblem(const ArmWorldSpec& spec, const SheetGraph& graph, Rng& rng) {
    std::vector<std::size_t> cells;  // task cells with at least one vertex
    for (std::size_t c = 0; c < graph.grid().cellCount(); ++c)
        if (!graph.group(c).empty()) cells.push_back(c);
    if (cells.size() < 2) throw std::invalid_argument("randomArmFindProblem: fewer than two reachable task cells");
    const PlanarArm arm = thesisArm(spec);
    constexpr std::size_t kMaxDraws = 100000;
    for (std::size_t rejected = 0; rejected < kMaxDraws; ++rejected) {
        ArmFindProblem p;
        p.discs = randomDiscs(spec, graph, rng);
        const DiscWorld world(arm, p.discs);
        const SheetDiscSensor sensor(graph, world, spec.motionStep);
        p.start = randomFreeVertex(sensor, static_cast<std::size_t>(graph.idBound()), rng);
        p.goalCell = cells[rng.below(cells.size())];
        if (p.start == kNoVertex || graph.cell(p.start) == p.goalCell) continue;
        const std::vector<char> reach = sensor.reachable(p.start);
        bool ok = false;
        for (VertexId v : graph.group(p.goalCell)) ok = ok || reach[v];
        if (!ok) continue;
        p.rejectedDraws = rejected;
        return p;
    }
    throw std::runtime_error("randomArmFindProblem: no problem with a reachable goal in " + std::to_string(kMaxDraws) +
                             " draws");
}

ArmCoverProblem randomArmCoverProblem(const ArmWorldSpec& spec, const SheetGraph& graph, Rng& rng) {
    const PlanarArm arm = thesisArm(spec);
    for (;;) {
        ArmCoverProblem p;
        p.discs = randomDiscs(spec, graph, rng);
        const DiscWorld world(arm, p.discs);
        const SheetDiscSensor sensor(graph, world, spec.motionStep);
        p.start = randomFreeVertex(sensor, static_cast<std::size_t>(graph.idBound()), rng);
        if (p.start != kNoVertex) return p;
    }
}

}  // namespace sensorplan::eval
