#include "sensorplan/kinematics/PlanarArm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sensorplan/core/Text.h"

namespace sensorplan {

const char* toString(Elbow elbow) {
    return elbow == Elbow::Up ? "up" : "down";
}

std::vector<TwoLinkSolution> solveTwoLink(double a1, double a2, const Eigen::Vector2d& g) {
    std::vector<TwoLinkSolution> out;
    const double r2 = g.squaredNorm();
    double c2 = (r2 - a1 * a1 - a2 * a2) / (2.0 * a1 * a2);
    constexpr double kSlack = 1e-12;
    if (!(c2 <= 1.0 + kSlack && c2 >= -1.0 - kSlack)) return out;  // also rejects NaN
    c2 = std::clamp(c2, -1.0, 1.0);
    const double s2 = std::sqrt(std::max(0.0, 1.0 - c2 * c2));
    const bool atBase = std::sqrt(r2) <= kSlack * (a1 + a2);
    const double aim = atBase ? 0.0 : std::atan2(g.y(), g.x());
    for (Elbow elbow : {Elbow::Up, Elbow::Down}) {
        const double s = elbow == Elbow::Up ? -s2 : s2;
        TwoLinkSolution sol;
        sol.elbow = elbow;
        // atan2(s2 >= 0, c2) is in [0, pi]: the folded pose (c2 = -1) is theta2 = -pi up, +pi down.
        sol.theta2 = elbow == Elbow::Up ? -std::atan2(s2, c2) : std::atan2(s2, c2);
        sol.theta1Free = atBase;
        sol.theta1 = atBase ? 0.0 : wrapAngle(aim - std::atan2(a2 * s, a1 + a2 * c2));
        out.push_back(sol);
    }
    return out;
}

PlanarArm::PlanarArm(std::vector<double> lengths, std::vector<JointLimits> limits, const Eigen::Vector2d& base)
    : lengths_(std::move(lengths)), limits_(std::move(limits)), base_(base) {
    if (lengths_.empty()) throw std::invalid_argument("PlanarArm: the arm has no links");
    for (std::size_t i = 0; i < lengths_.size(); ++i)
        if (!std::isfinite(lengths_[i]) || lengths_[i] <= 0.0)
            throw std::invalid_argument("PlanarArm: length of link " + std::to_string(i) + " is " +
                                        formatNumber(lengths_[i]) + ", must be positive and finite");
    if (limits_.empty()) limits_.assign(lengths_.size(), JointLimits::unlimited());
    if (limits_.size() != lengths_.size())
        throw std::invalid_argument("PlanarArm: " + std::to_string(limits_.size()) + " joint limits for " +
                                    std::to_string(lengths_.size()) + " links");
    for (std::size_t i = 0; i < limits_.size(); ++i) limits_[i].validate("PlanarArm: joint " + std::to_string(i));
    if (!base_.allFinite())
        throw std::invalid_argument("PlanarArm: base (" + formatNumber(base_.x()) + ", " + formatNumber(base_.y()) +
                                    ") is not finite");
}

double PlanarArm::reach() const {
    double sum = 0.0;
    for (double a : lengths_) sum += a;
    return sum;
}

bool PlanarArm::withinLimits(const Eigen::VectorXd& q) const {
    return sensorplan::withinLimits(limits_, q);
}

void PlanarArm::checkSize(const Eigen::VectorXd& q) const {
    if (q.size() != dof())
        throw std::invalid_argument("PlanarArm: configuration has " + std::to_string(q.size()) + " values, the arm " +
                                    std::to_string(dof()) + " joints");
}

std::vector<Eigen::Vector2d> PlanarArm::jointPositions(const Eigen::VectorXd& q) const {
    checkSize(q);
    std::vector<Eigen::Vector2d> points;
    points.reserve(lengths_.size() + 1);
    Eigen::Vector2d p = base_;
    points.push_back(p);
    double angle = 0.0;
    for (std::size_t i = 0; i < lengths_.size(); ++i) {
        angle += q[static_cast<Eigen::Index>(i)];
        p += lengths_[i] * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        points.push_back(p);
    }
    return points;
}

Eigen::Vector2d PlanarArm::endEffector(const Eigen::VectorXd& q) const {
    return jointPositions(q).back();
}

std::vector<Eigen::Isometry3d> PlanarArm::linkFrames(const Eigen::VectorXd& q) const {
    const std::vector<Eigen::Vector2d> points = jointPositions(q);
    std::vector<Eigen::Isometry3d> frames;
    frames.reserve(lengths_.size());
    double angle = 0.0;
    for (std::size_t i = 0; i < lengths_.size(); ++i) {
        angle += q[static_cast<Eigen::Index>(i)];
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translate(Eigen::Vector3d(points[i].x(), points[i].y(), 0.0));
        t.rotate(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
        frames.push_back(t);
    }
    return frames;
}

SerialChain PlanarArm::toSerialChain() const {
    std::vector<Joint> joints;
    for (std::size_t i = 0; i < lengths_.size(); ++i) {
        Joint j;
        j.name = "joint" + std::to_string(i);
        j.type = JointType::Revolute;
        j.axis = Eigen::Vector3d::UnitZ();
        j.origin = Eigen::Isometry3d::Identity();
        if (i > 0) j.origin.translate(Eigen::Vector3d(lengths_[i - 1], 0.0, 0.0));
        j.limits = limits_[i];
        joints.push_back(j);
    }
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translate(Eigen::Vector3d(base_.x(), base_.y(), 0.0));
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.translate(Eigen::Vector3d(lengths_.back(), 0.0, 0.0));
    return SerialChain(std::move(joints), base, tool);
}

double PlanarArm::phiValue(int phiIndex, int phiSamples) {
    if (phiSamples < 1)
        throw std::invalid_argument("PlanarArm: phi samples must be >= 1, got " + std::to_string(phiSamples));
    return kTwoPi * static_cast<double>(phiIndex) / static_cast<double>(phiSamples);
}

Eigen::Vector2d PlanarArm::wristPoint(const Eigen::Vector2d& p, double phi) const {
    if (dof() != 3)
        throw std::logic_error("PlanarArm::wristPoint: the arm has " + std::to_string(dof()) + " links, not 3");
    return p - lengths_[2] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
}

namespace {

/// The allowed value of a free theta1 closest to 0 such that, for a 3-link arm, theta3 = phi -
/// theta1 - theta2 also fits its limits (mod 2 pi).
std::optional<double> chooseFreeTheta1(const JointLimits& l1, const JointLimits* l3, double rest) {
    auto closestToZero = [](double lo, double hi) { return std::clamp(0.0, lo, hi); };
    const double lo1 = l1.continuous ? -kPi : l1.lo, hi1 = l1.continuous ? kPi : l1.hi;
    if (l3 == nullptr || l3->fullTurn()) return closestToZero(lo1, hi1);
    // theta1 in [rest - hi3, rest - lo3] + 2 pi k, intersected with joint 1's range.
    const double aLo = rest - l3->hi, aHi = rest - l3->lo;
    const int kMin = std::max(-8, static_cast<int>(std::floor((lo1 - aHi) / kTwoPi)) - 1);
    const int kMax = std::min(8, static_cast<int>(std::ceil((hi1 - aLo) / kTwoPi)) + 1);
    std::optional<double> best;
    for (int k = kMin; k <= kMax; ++k) {
        const double lo = std::max(lo1, aLo + kTwoPi * k), hi = std::min(hi1, aHi + kTwoPi * k);
        if (lo > hi) continue;
        const double c = closestToZero(lo, hi);
        if (!best || std::abs(c) < std::abs(*best)) best = c;
    }
    return best;
}

}  // namespace

std::optional<Eigen::VectorXd> PlanarArm::fit(const TwoLinkSolution& s, double phi) const {
    const std::optional<double> t2 = limits_[1].fitAngle(s.theta2);
    if (!t2) return std::nullopt;
    std::optional<double> t1;
    if (s.theta1Free)
        t1 = chooseFreeTheta1(limits_[0], dof() == 3 ? &limits_[2] : nullptr, phi - *t2);
    else
        t1 = limits_[0].fitAngle(s.theta1);
    if (!t1) return std::nullopt;
    Eigen::VectorXd q(dof());
    q[0] = *t1;
    q[1] = *t2;
    if (dof() == 3) {
        const std::optional<double> t3 = limits_[2].fitAngle(phi - *t1 - *t2);
        if (!t3) return std::nullopt;
        q[2] = *t3;
    }
    return q;
}

void PlanarArm::checkInverse(int phiSamples) const {
    if (dof() != 2 && dof() != 3)
        throw std::logic_error(
            "PlanarArm::inverse: inverse kinematics is available for 2- and 3-link arms, this arm has " +
            std::to_string(dof()) + " links");
    if (phiSamples < 1)
        throw std::invalid_argument("PlanarArm: phi samples must be >= 1, got " + std::to_string(phiSamples));
}

std::vector<PlanarIkSolution> PlanarArm::inverse(const Eigen::Vector2d& p, int phiSamples) const {
    checkInverse(phiSamples);
    std::vector<PlanarIkSolution> out;
    const int phis = dof() == 3 ? phiSamples : 1;
    for (int k = 0; k < phis; ++k) {
        const double phi = dof() == 3 ? phiValue(k, phiSamples) : 0.0;
        const Eigen::Vector2d g = (dof() == 3 ? wristPoint(p, phi) : p) - base_;
        for (const TwoLinkSolution& s : solveTwoLink(lengths_[0], lengths_[1], g)) {
            std::optional<Eigen::VectorXd> q = fit(s, phi);
            if (q) out.push_back(PlanarIkSolution{std::move(*q), s.elbow, k});
        }
    }
    return out;
}

std::optional<Eigen::VectorXd> PlanarArm::inverse(const Eigen::Vector2d& p, Elbow elbow, int phiIndex,
                                                  int phiSamples) const {
    checkInverse(phiSamples);
    if (phiIndex < 0 || phiIndex >= (dof() == 3 ? phiSamples : 1))
        throw std::invalid_argument("PlanarArm::inverse: phi index " + std::to_string(phiIndex) + " out of range");
    const double phi = dof() == 3 ? phiValue(phiIndex, phiSamples) : 0.0;
    const Eigen::Vector2d g = (dof() == 3 ? wristPoint(p, phi) : p) - base_;
    for (const TwoLinkSolution& s : solveTwoLink(lengths_[0], lengths_[1], g))
        if (s.elbow == elbow) return fit(s, phi);
    return std::nullopt;
}

}  // namespace sensorplan
