#include "sensorplan/kinematics/JointLimits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sensorplan/core/Text.h"

namespace sensorplan {

bool JointLimits::contains(double value, double tolerance) const {
    if (!std::isfinite(value)) return false;
    if (continuous) return true;
    return value >= lo - tolerance && value <= hi + tolerance;
}

std::optional<double> JointLimits::fitAngle(double angle) const {
    if (!std::isfinite(angle)) return std::nullopt;
    const double w = wrapAngle(angle);
    if (continuous) return w;
    if (contains(w)) return std::clamp(w, lo, hi);
    // Representatives w + 2 pi k inside [lo, hi] (limits wider than (-pi, pi], e.g. [0, 2 pi]).
    const double kLo = std::ceil((lo - kLimitTolerance - w) / kTwoPi);
    const double kHi = std::floor((hi + kLimitTolerance - w) / kTwoPi);
    if (kLo > kHi) return std::nullopt;
    // The representative closest to w is the k of smallest magnitude in [kLo, kHi].
    const double k = kLo > 0 ? kLo : (kHi < 0 ? kHi : 0.0);
    const double candidate = w + k * kTwoPi;
    if (!contains(candidate)) return std::nullopt;
    return std::clamp(candidate, lo, hi);
}

void JointLimits::validate(const std::string& field) const {
    if (std::isnan(lo)) throw std::invalid_argument(field + ": lower limit is nan");
    if (std::isnan(hi)) throw std::invalid_argument(field + ": upper limit is nan");
    if (continuous) {
        if (!std::isfinite(lo))
            throw std::invalid_argument(field + ": origin of a continuous joint must be finite, got " +
                                        formatNumber(lo));
        return;
    }
    if (!std::isfinite(lo) || !std::isfinite(hi))
        throw std::invalid_argument(field + ": limits must be finite, got [" + formatNumber(lo) + ", " +
                                    formatNumber(hi) + "] (use a continuous joint for no stops)");
    if (lo > hi)
        throw std::invalid_argument(field + ": lower limit " + formatNumber(lo) + " exceeds upper limit " +
                                    formatNumber(hi));
}

bool withinLimits(const std::vector<JointLimits>& limits, const Eigen::VectorXd& q) {
    if (q.size() != static_cast<Eigen::Index>(limits.size())) return false;
    for (std::size_t i = 0; i < limits.size(); ++i)
        if (!limits[i].contains(q[static_cast<Eigen::Index>(i)])) return false;
    return true;
}

Eigen::VectorXd jointDifference(const std::vector<JointLimits>& limits, const Eigen::VectorXd& from,
                                const Eigen::VectorXd& to) {
    if (from.size() != to.size() || static_cast<std::size_t>(from.size()) != limits.size())
        throw std::invalid_argument("jointDifference: sizes disagree (" + std::to_string(limits.size()) +
                                    " joints, configurations of " + std::to_string(from.size()) + " and " +
                                    std::to_string(to.size()) + ")");
    Eigen::VectorXd d = to - from;
    for (Eigen::Index i = 0; i < d.size(); ++i)
        if (limits[static_cast<std::size_t>(i)].continuous) d[i] = wrapAngle(d[i]);
    return d;
}

double jointDistance(const std::vector<JointLimits>& limits, const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
    return jointDifference(limits, from, to).norm();
}

Eigen::VectorXd interpolateJoints(const std::vector<JointLimits>& limits, const Eigen::VectorXd& from,
                                  const Eigen::VectorXd& to, double t) {
    Eigen::VectorXd q = from + t * jointDifference(limits, from, to);
    for (Eigen::Index i = 0; i < q.size(); ++i)
        if (limits[static_cast<std::size_t>(i)].continuous) q[i] = wrapAngle(q[i]);
    return q;
}

}  // namespace sensorplan
