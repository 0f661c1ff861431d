#include "sensorplan/cspace/JointLattice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "sensorplan/core/Text.h"

namespace sensorplan {
namespace {

std::string stepsText(const std::vector<int>& steps) {
    std::string s;
    for (std::size_t i = 0; i < steps.size(); ++i) s += (i ? " x " : "") + std::to_string(steps[i]);
    return s;
}

/// The lattice's ids as digits (built before the constructor's checks; a bad radix is replaced by
/// 1 there so that the checks, not MixedRadixIds, name the error).
MixedRadixIds digitsOf(const std::vector<JointLimits>& limits, const std::vector<int>& steps) {
    std::vector<std::uint32_t> radices;
    std::vector<bool> wraps;
    long double product = 1;
    for (std::size_t j = 0; j < steps.size(); ++j) {
        const int s = steps[j] >= 1 ? steps[j] : 1;
        product *= s;
        radices.push_back(product < 0x1p62L ? static_cast<std::uint32_t>(s) : 1u);
        wraps.push_back(j < limits.size() && limits[j].continuous);
    }
    if (wraps.size() != radices.size()) wraps.clear();
    return MixedRadixIds(radices, wraps);
}

}  // namespace

JointLattice::JointLattice(std::vector<JointLimits> limits, int steps)
    : JointLattice(limits, std::vector<int>(limits.size(), steps)) {}

JointLattice::JointLattice(std::vector<JointLimits> limits, std::vector<int> steps)
    : limits_(std::move(limits)), steps_(std::move(steps)), radix_(digitsOf(limits_, steps_)) {
    if (limits_.empty()) throw std::invalid_argument("JointLattice: no joints");
    if (limits_.size() != steps_.size())
        throw std::invalid_argument("JointLattice: " + std::to_string(steps_.size()) + " step counts for " +
                                    std::to_string(limits_.size()) + " joints");
    for (std::size_t j = 0; j < limits_.size(); ++j) {
        const std::string field = "JointLattice: joint " + std::to_string(j);
        limits_[j].validate(field);
        if (steps_[j] < 2)
            throw std::invalid_argument(field + ": steps is " + std::to_string(steps_[j]) + ", must be >= 2");
        if (!limits_[j].continuous && !(limits_[j].lo < limits_[j].hi))
            throw std::invalid_argument(field + ": a lattice needs lo < hi, got [" + formatNumber(limits_[j].lo) +
                                        ", " + formatNumber(limits_[j].hi) + "]");
        spacing_.push_back(limits_[j].continuous ? kTwoPi / steps_[j]
                                                 : (limits_[j].hi - limits_[j].lo) / (steps_[j] - 1));
        stride_.push_back(idBound_);
        const std::uint64_t s = static_cast<std::uint64_t>(steps_[j]);
        if (idBound_ > (kIdLimit - 1) / s)
            throw std::invalid_argument("JointLattice: lattice too large: steps " + stepsText(steps_) +
                                        " give at least 2^62 vertices");
        idBound_ *= s;
    }
}

std::optional<std::uint64_t> JointLattice::vertexCount() const {
    if (idBound_ <= kEnumerableLimit) return idBound_;
    return std::nullopt;
}

std::vector<int> JointLattice::indices(VertexId v) const {
    std::vector<int> out(steps_.size());
    for (std::size_t j = 0; j < steps_.size(); ++j) out[j] = static_cast<int>(radix_.digit(v, j));
    return out;
}

VertexId JointLattice::id(const std::vector<int>& indices) const {
    if (indices.size() != steps_.size())
        throw std::invalid_argument("JointLattice::id: " + std::to_string(indices.size()) + " indices for " +
                                    std::to_string(steps_.size()) + " joints");
    VertexId v = 0;
    for (std::size_t j = 0; j < steps_.size(); ++j) {
        if (indices[j] < 0 || indices[j] >= steps_[j])
            throw std::invalid_argument("JointLattice::id: index " + std::to_string(indices[j]) + " of joint " +
                                        std::to_string(j) + " is outside [0, " + std::to_string(steps_[j]) + ")");
        v += static_cast<std::uint64_t>(indices[j]) * stride_[j];
    }
    return v;
}

double JointLattice::value(int j, int i) const {
    const std::size_t k = static_cast<std::size_t>(j);
    if (!limits_.at(k).continuous && i == steps_[k] - 1) return limits_[k].hi;  // exact upper limit
    return limits_[k].lo + i * spacing_[k];
}

Eigen::VectorXd JointLattice::configuration(VertexId v) const {
    Eigen::VectorXd q(dof());
    for (std::size_t j = 0; j < steps_.size(); ++j)
        q[static_cast<Eigen::Index>(j)] = value(static_cast<int>(j), static_cast<int>(radix_.digit(v, j)));
    return q;
}

VertexId JointLattice::nearest(const Eigen::VectorXd& q) const {
    if (q.size() != dof())
        throw std::invalid_argument("JointLattice::nearest: configuration has " + std::to_string(q.size()) +
                                    " values, the lattice " + std::to_string(dof()) + " joints");
    if (!q.allFinite()) throw std::invalid_argument("JointLattice::nearest: configuration has a non-finite value");
    VertexId v = 0;
    for (std::size_t j = 0; j < steps_.size(); ++j) {
        const double x = q[static_cast<Eigen::Index>(j)];
        const JointLimits& l = limits_[j];
        long i;
        if (l.continuous) {
            const double t = std::fmod(x - l.lo, kTwoPi);
            i = std::lround((t < 0 ? t + kTwoPi : t) / spacing_[j]) % steps_[j];
        } else {
            i = std::lround((std::clamp(x, l.lo, l.hi) - l.lo) / spacing_[j]);
            i = std::clamp<long>(i, 0, steps_[j] - 1);
        }
        v += static_cast<std::uint64_t>(i) * stride_[j];
    }
    return v;
}

void JointLattice::appendJoint(VertexId v, std::size_t j, std::uint64_t i, bool plusFirst,
                               std::vector<VertexId>& out) const {
    const std::uint64_t s = static_cast<std::uint64_t>(steps_[j]);
    const std::uint64_t stride = stride_[j];
    VertexId plus = kNoVertex, minus = kNoVertex;
    if (limits_[j].continuous) {
        plus = i + 1 < s ? v + stride : v - i * stride;
        minus = i > 0 ? v - stride : v + (s - 1) * stride;
        if (minus == plus) minus = kNoVertex;
    } else {
        if (i + 1 < s) plus = v + stride;
        if (i > 0) minus = v - stride;
    }
    if (!plusFirst) std::swap(plus, minus);
    if (plus != kNoVertex) out.push_back(plus);
    if (minus != kNoVertex) out.push_back(minus);
}

void JointLattice::neighbors(VertexId v, std::vector<VertexId>& out) const {
    out.clear();
    if (!lineTo_.empty()) return neighborsAlongLine(v, out);
    // The graph order, as tight as before alongLine() existed (the hot path of every search).
    for (std::size_t j = 0; j < steps_.size(); ++j) {
        const std::uint64_t s = static_cast<std::uint64_t>(steps_[j]);
        const std::uint64_t i = radix_.digit(v, j);
        const std::uint64_t stride = stride_[j];
        if (limits_[j].continuous) {
            const VertexId plus = i + 1 < s ? v + stride : v - i * stride;
            const VertexId minus = i > 0 ? v - stride : v + (s - 1) * stride;
            out.push_back(plus);
            if (minus != plus) out.push_back(minus);
        } else {
            if (i + 1 < s) out.push_back(v + stride);
            if (i > 0) out.push_back(v - stride);
        }
    }
}

std::int64_t JointLattice::stepsTo(std::size_t j, std::int64_t i, std::int64_t target) const {
    std::int64_t d = target - i;
    if (limits_[j].continuous) {
        const std::int64_t s = steps_[j];
        if (d < 0) d += s;      // [0, s)
        if (2 * d > s) d -= s;  // the short way round; + when half way
    }
    return d;
}

void JointLattice::neighborsAlongLine(VertexId v, std::vector<VertexId>& out) const {
    // At most 62 joints: every joint has 2 or more values and the ids stay below 2^62.
    constexpr std::size_t kMaxJoints = 64;
    const std::size_t n = steps_.size();
    // (Not zeroed: only the first n are read.) A joint's share left is left / total as the
    // fraction num / den, compared by cross-multiplication (exact: equal shares tie): a joint with
    // nothing to cover is 1 / 0 (ahead of all) when off its value, 0 / 1 when on it.
    std::array<std::uint32_t, kMaxJoints> digit;
    std::array<std::int64_t, kMaxJoints> left, num, den;
    std::array<std::uint8_t, kMaxJoints> order;
    for (std::size_t j = 0; j < n; ++j) {
        digit[j] = radix_.digit(v, j);
        left[j] = stepsTo(j, digit[j], lineTo_[j]);
        const std::int64_t a = left[j] < 0 ? -left[j] : left[j];
        const std::int64_t total = lineSteps_[j];
        num[j] = total > 0 ? a : (a > 0 ? 1 : 0);
        den[j] = total > 0 ? total : (a > 0 ? 0 : 1);
        // Insertion by share, largest first; equal shares keep joint order.
        std::size_t k = j;
        for (; k > 0 && num[order[k - 1]] * den[j] < num[j] * den[order[k - 1]]; --k) order[k] = order[k - 1];
        order[k] = static_cast<std::uint8_t>(j);
    }
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t j = order[k];
        appendJoint(v, j, digit[j], left[j] >= 0, out);
    }
}

JointLattice JointLattice::alongLine(VertexId from, VertexId to) const {
    if (!isVertex(from) || !isVertex(to))
        throw std::invalid_argument("JointLattice::alongLine: " + std::to_string(isVertex(from) ? to : from) +
                                    " is not a vertex (ids below " + std::to_string(idBound_) + ")");
    JointLattice out = *this;
    out.lineTo_.assign(steps_.size(), 0);
    out.lineSteps_.assign(steps_.size(), 0);
    for (std::size_t j = 0; j < steps_.size(); ++j) {
        out.lineTo_[j] = radix_.digit(to, j);
        out.lineSteps_[j] = std::abs(stepsTo(j, radix_.digit(from, j), out.lineTo_[j]));
    }
    return out;
}

std::uint64_t JointLattice::distanceLowerBound(VertexId a, VertexId b) const {
    return radix_.distance(a, b);
}

const MixedRadixIds* JointLattice::mixedRadixIds() const {
    return &radix_;
}

void JointLattice::vertices(std::vector<VertexId>& out) const {
    if (!vertexCount())
        throw std::logic_error("JointLattice::vertices: " + std::to_string(idBound_) +
                               " vertices are too many to enumerate");
    out.resize(static_cast<std::size_t>(idBound_));
    for (VertexId v = 0; v < idBound_; ++v) out[static_cast<std::size_t>(v)] = v;
}

std::string JointLattice::describe(VertexId v) const {
    if (!isVertex(v)) return "invalid vertex " + std::to_string(v);
    std::string s = "[";
    const std::vector<int> idx = indices(v);
    for (std::size_t j = 0; j < idx.size(); ++j) s += (j ? ", " : "") + std::to_string(idx[j]);
    return s + "]";
}

JointLattice anchoredLattice(std::vector<JointLimits> limits, std::vector<int> steps, const Eigen::VectorXd& q) {
    if (static_cast<std::size_t>(q.size()) != limits.size() || steps.size() != limits.size())
        throw std::invalid_argument("anchoredLattice: " + std::to_string(q.size()) + " anchor values and " +
                                    std::to_string(steps.size()) + " step counts for " + std::to_string(limits.size()) +
                                    " joints");
    for (std::size_t j = 0; j < limits.size(); ++j) {
        JointLimits& l = limits[j];
        const double s = q[static_cast<Eigen::Index>(j)];
        if (!std::isfinite(s) || steps[j] < 2) continue;
        if (l.continuous) {
            l = JointLimits::unlimited(s);
            continue;
        }
        if (s < l.lo || s > l.hi || !(l.hi > l.lo)) continue;
        const double h = (l.hi - l.lo) / (steps[j] - 1);
        const double below = std::floor((s - l.lo) / h + 1e-9);
        const double above = std::floor((l.hi - s) / h + 1e-9);
        const int count = static_cast<int>(below + above) + 1;
        if (count < 2) continue;
        l = JointLimits::bounded(std::max(l.lo, s - below * h), std::min(l.hi, s + above * h));
        steps[j] = count;
    }
    return JointLattice(std::move(limits), std::move(steps));
}

}  // namespace sensorplan
