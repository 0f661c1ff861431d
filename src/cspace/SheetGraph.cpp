#include "sensorplan/cspace/SheetGraph.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sensorplan/core/Text.h"

namespace sensorplan {

SheetGraph::SheetGraph(const TaskGrid& grid, const PlanarArm& arm, const SheetGraphOptions& options)
    : grid_(grid), arm_(arm), options_(options) {
    checkArmAndOptions();
    const int phis = arm_.dof() == 3 ? options_.phiSamples : 1;
    sheetCount_ = 2 * phis;
    const std::size_t cells = grid_.cellCount();
    if (static_cast<std::uint64_t>(cells) * static_cast<std::uint64_t>(sheetCount_) > kMaxVertices)
        throw std::invalid_argument("SheetGraph: " + std::to_string(cells) + " task cells x " +
                                    std::to_string(sheetCount_) + " sheets exceeds the limit of " +
                                    std::to_string(kMaxVertices) + " vertices");
    const std::vector<JointLimits>& lim = arm_.limits();
    innerEnabled_ = options_.innerEdges == InnerCrossEdges::Always ||
                    (options_.innerEdges == InnerCrossEdges::Auto && lim[0].fullTurn() && lim[1].fullTurn());
    addVertices(phis);
    addEdges(phis);
}

void SheetGraph::checkArmAndOptions() const {
    if (arm_.dof() != 2 && arm_.dof() != 3)
        throw std::invalid_argument("SheetGraph: the arm has " + std::to_string(arm_.dof()) +
                                    " links; sheet graphs exist for 2- and 3-link planar arms");
    if (options_.phiSamples < 1)
        throw std::invalid_argument("SheetGraph: phiSamples is " + std::to_string(options_.phiSamples) +
                                    ", must be >= 1");
    if (!(options_.outerRingFraction >= 0.0 && options_.outerRingFraction <= 1.0))
        throw std::invalid_argument("SheetGraph: outerRingFraction is " + formatNumber(options_.outerRingFraction) +
                                    ", must be in [0, 1]");
    if (!(options_.innerRingFactor >= 1.0) || std::isinf(options_.innerRingFactor))
        throw std::invalid_argument("SheetGraph: innerRingFactor is " + formatNumber(options_.innerRingFactor) +
                                    ", must be finite and >= 1");
    if (!(options_.maxJointStep > 0.0))
        throw std::invalid_argument("SheetGraph: maxJointStep is " + formatNumber(options_.maxJointStep) +
                                    ", must be positive");
}

void SheetGraph::addVertices(int phis) {
    // Cell-major, then sheet (phi, elbow), as PlanarArm::inverse orders its solutions.
    const std::size_t S = static_cast<std::size_t>(sheetCount_);
    const std::size_t cells = grid_.cellCount();
    const int dof = arm_.dof();
    slot_.assign(cells * S, kNoVertex);
    for (std::size_t c = 0; c < cells; ++c) {
        for (const PlanarIkSolution& s : arm_.inverse(grid_.center(c), phis)) {
            const std::size_t sheet = static_cast<std::size_t>(sheetIndex(s.phiIndex, s.elbow));
            slot_[c * S + sheet] = info_.size();
            info_.push_back(VertexInfo{c, s.phiIndex, s.elbow});
            for (int j = 0; j < dof; ++j) q_.push_back(s.q[j]);
        }
    }
}

void SheetGraph::addEdges(int phis) {
    const std::size_t S = static_cast<std::size_t>(sheetCount_);
    const int dof = arm_.dof();
    const double a1 = arm_.length(0), a2 = arm_.length(1);
    // Eq. 4.4 / 4.5 on r = |G - base|, with the same relative slack as the IK's reach test.
    const double outer = a1 + a2, inner = std::abs(a1 - a2), slack = 1e-12 * (a1 + a2);
    auto ringRadius = [&](VertexId v) {
        const Eigen::Vector2d p = point(v);
        const Eigen::Vector2d g = dof == 3 ? arm_.wristPoint(p, phi(v)) : p;
        return (g - arm_.base()).norm();
    };

    offsets_.assign(info_.size() + 1, 0);
    std::vector<std::size_t> cellNeighbors;
    for (VertexId v = 0; v < info_.size(); ++v) {
        offsets_[v] = adjacency_.size();
        const VertexInfo& vi = info_[v];
        const std::size_t own = static_cast<std::size_t>(sheetIndex(vi.phiIndex, vi.elbow));
        auto addLocal = [&](VertexId w, std::uint64_t& counter) {
            if (w == kNoVertex) return;
            if (local(v, w)) {
                adjacency_.push_back(w);
                if (v < w) ++counter;
            } else if (v < w) {
                ++dropped_;
            }
        };
        grid_.neighbors(vi.cell, cellNeighbors);
        for (std::size_t nc : cellNeighbors) addLocal(slot_[nc * S + own], sheetEdges_);

        const Elbow other = vi.elbow == Elbow::Up ? Elbow::Down : Elbow::Up;
        const VertexId partner = slot_[vi.cell * S + static_cast<std::size_t>(sheetIndex(vi.phiIndex, other))];
        if (partner != kNoVertex) {
            const double r = ringRadius(v);
            const bool eq44 = r <= outer + slack && r >= options_.outerRingFraction * outer - slack;
            const bool eq45 = innerEnabled_ && r >= inner - slack && r <= options_.innerRingFactor * inner + slack;
            if (eq44 || eq45) {
                adjacency_.push_back(partner);
                if (v < partner) {
                    ++crossEdges_;
                    if (eq44) ++outerCross_;
                    if (eq45) ++innerCross_;
                }
            }
        }

        if (phis >= 2) {
            const int up = (vi.phiIndex + 1) % phis, down = (vi.phiIndex + phis - 1) % phis;
            addLocal(slot_[vi.cell * S + static_cast<std::size_t>(sheetIndex(up, vi.elbow))], phiEdges_);
            if (down != up)
                addLocal(slot_[vi.cell * S + static_cast<std::size_t>(sheetIndex(down, vi.elbow))], phiEdges_);
        }
    }
    offsets_[info_.size()] = adjacency_.size();
}

bool SheetGraph::local(VertexId u, VertexId v) const {
    const Eigen::VectorXd d = jointDifference(arm_.limits(), configuration(u), configuration(v));
    return d.cwiseAbs().maxCoeff() <= options_.maxJointStep;
}

Eigen::VectorXd SheetGraph::configuration(VertexId v) const {
    const std::size_t dof = static_cast<std::size_t>(arm_.dof());
    return Eigen::Map<const Eigen::VectorXd>(q_.data() + static_cast<std::size_t>(v) * dof,
                                             static_cast<Eigen::Index>(dof));
}

double SheetGraph::phi(VertexId v) const {
    return arm_.dof() == 3 ? PlanarArm::phiValue(phiIndex(v), phiCount()) : 0.0;
}

VertexId SheetGraph::vertexAt(std::size_t cell, int phiIndex, Elbow elbow) const {
    checkCell(cell);
    if (phiIndex < 0 || phiIndex >= phiCount()) return kNoVertex;
    return slot_[cell * static_cast<std::size_t>(sheetCount_) + static_cast<std::size_t>(sheetIndex(phiIndex, elbow))];
}

void SheetGraph::checkCell(std::size_t cell) const {
    if (cell >= grid_.cellCount())
        throw std::out_of_range("SheetGraph: task cell " + std::to_string(cell) + " is outside the " +
                                std::to_string(grid_.width()) + " x " + std::to_string(grid_.height()) + " grid");
}

std::vector<VertexId> SheetGraph::group(std::size_t cell) const {
    checkCell(cell);
    std::vector<VertexId> out;
    const std::size_t S = static_cast<std::size_t>(sheetCount_);
    for (std::size_t s = 0; s < S; ++s)
        if (slot_[cell * S + s] != kNoVertex) out.push_back(slot_[cell * S + s]);
    return out;
}

TaskGroups SheetGraph::taskGroups() const {
    TaskGroups groups(grid_.cellCount(), info_.size());
    for (VertexId v = 0; v < info_.size(); ++v) groups.add(v, info_[v].cell);  // cell-major ids: id order per cell
    return groups;
}

std::optional<TaskGroups> SheetGraph::taskGroups(const TaskMap&, std::size_t cellCount, const std::function<bool()>&,
                                                 unsigned) const {
    if (cellCount != grid_.cellCount())
        throw std::invalid_argument("SheetGraph::taskGroups: " + std::to_string(cellCount) +
                                    " cells asked of a graph over " + std::to_string(grid_.cellCount()));
    return taskGroups();
}

VertexId SheetGraph::nearest(const Eigen::VectorXd& q) const {
    if (q.size() != arm_.dof())
        throw std::invalid_argument("SheetGraph::nearest: configuration has " + std::to_string(q.size()) +
                                    " values, the arm " + std::to_string(arm_.dof()) + " joints");
    if (!q.allFinite()) throw std::invalid_argument("SheetGraph::nearest: configuration has a non-finite value");
    VertexId best = kNoVertex;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (VertexId v = 0; v < info_.size(); ++v) {
        const double d = jointDifference(arm_.limits(), q, configuration(v)).squaredNorm();
        if (d < bestDistance) {
            bestDistance = d;
            best = v;
        }
    }
    return best;
}

void SheetGraph::neighbors(VertexId v, std::vector<VertexId>& out) const {
    out.assign(adjacency_.begin() + static_cast<std::ptrdiff_t>(offsets_[v]),
               adjacency_.begin() + static_cast<std::ptrdiff_t>(offsets_[v + 1]));
}

void SheetGraph::vertices(std::vector<VertexId>& out) const {
    out.resize(info_.size());
    for (VertexId v = 0; v < out.size(); ++v) out[v] = v;
}

std::string SheetGraph::describe(VertexId v) const {
    if (!isVertex(v)) return "invalid vertex " + std::to_string(v);
    const VertexInfo& i = info(v);
    std::string s = grid_.describe(i.cell);
    if (arm_.dof() == 3) s += " phi " + std::to_string(i.phiIndex);
    return s + " " + toString(i.elbow);
}

}  // namespace sensorplan
