#include "sensorplan/kinematics/ScaraArm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sensorplan/core/Text.h"

namespace sensorplan {

ScaraArm::ScaraArm(const ScaraParameters& parameters) : p_(parameters) {
    if (!std::isfinite(p_.a1) || p_.a1 <= 0.0)
        throw std::invalid_argument("ScaraArm: a1 is " + formatNumber(p_.a1) + ", must be positive and finite");
    if (!std::isfinite(p_.a2) || p_.a2 <= 0.0)
        throw std::invalid_argument("ScaraArm: a2 is " + formatNumber(p_.a2) + ", must be positive and finite");
    p_.theta1.validate("ScaraArm: theta1");
    p_.theta2.validate("ScaraArm: theta2");
    p_.z.validate("ScaraArm: z");
    if (p_.z.continuous) throw std::invalid_argument("ScaraArm: z is a prismatic joint and cannot be continuous");
    p_.wrist.validate("ScaraArm: wrist");
    if (!p_.base.matrix().allFinite()) throw std::invalid_argument("ScaraArm: base has a non-finite entry");
}

bool ScaraArm::withinLimits(const Eigen::Vector4d& q) const {
    return p_.theta1.contains(q[0]) && p_.theta2.contains(q[1]) && p_.z.contains(q[2]) && p_.wrist.contains(q[3]);
}

std::vector<Eigen::Isometry3d> ScaraArm::linkFrames(const Eigen::Vector4d& q) const {
    std::vector<Eigen::Isometry3d> frames;
    Eigen::Isometry3d t = p_.base;
    t.rotate(Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()));
    frames.push_back(t);
    t.translate(Eigen::Vector3d(p_.a1, 0.0, 0.0));
    t.rotate(Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitZ()));
    frames.push_back(t);
    t.translate(Eigen::Vector3d(p_.a2, 0.0, q[2]));
    frames.push_back(t);
    t.rotate(Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitZ()));
    frames.push_back(t);
    return frames;
}

Eigen::Isometry3d ScaraArm::endEffector(const Eigen::Vector4d& q) const {
    return linkFrames(q).back();
}

std::vector<ScaraSolution> ScaraArm::inverse(const Eigen::Vector3d& position, double yaw) const {
    std::vector<ScaraSolution> out;
    const Eigen::Vector3d local = p_.base.inverse() * position;
    const std::optional<double> z = p_.z.contains(local.z()) ? std::optional<double>(local.z()) : std::nullopt;
    if (!z || !std::isfinite(yaw)) return out;
    for (const TwoLinkSolution& s : solveTwoLink(p_.a1, p_.a2, local.head<2>())) {
        const std::optional<double> t2 = p_.theta2.fitAngle(s.theta2);
        if (!t2) continue;
        // At the base (a1 = a2, r = 0) theta1 is free: take the allowed value closest to 0.
        const std::optional<double> t1 =
            s.theta1Free
                ? std::optional<double>(p_.theta1.continuous ? 0.0 : std::clamp(0.0, p_.theta1.lo, p_.theta1.hi))
                : p_.theta1.fitAngle(s.theta1);
        if (!t1) continue;
        const std::optional<double> w = p_.wrist.fitAngle(yaw - *t1 - *t2);
        if (!w) continue;
        out.push_back(ScaraSolution{Eigen::Vector4d(*t1, *t2, std::clamp(*z, p_.z.lo, p_.z.hi), *w), s.elbow});
    }
    return out;
}

SerialChain ScaraArm::toSerialChain() const {
    std::vector<Joint> joints(4);
    joints[0].name = "theta1";
    joints[0].limits = p_.theta1;
    joints[1].name = "theta2";
    joints[1].origin.translate(Eigen::Vector3d(p_.a1, 0.0, 0.0));
    joints[1].limits = p_.theta2;
    joints[2].name = "z";
    joints[2].type = JointType::Prismatic;
    joints[2].origin.translate(Eigen::Vector3d(p_.a2, 0.0, 0.0));
    joints[2].limits = p_.z;
    joints[3].name = "wrist";
    joints[3].limits = p_.wrist;
    return SerialChain(std::move(joints), p_.base);
}

}  // namespace sensorplan
