#include "sensorplan/kinematics/SerialChain.h"

#include <cmath>
#include <stdexcept>

#include "sensorplan/core/Text.h"

namespace sensorplan {
namespace {

std::string vectorText(const Eigen::Vector3d& v) {
    return "(" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + ")";
}

void checkRigid(const Eigen::Isometry3d& t, const std::string& field) {
    if (!t.matrix().allFinite()) throw std::invalid_argument(field + ": transform has a non-finite entry");
    const Eigen::Matrix3d r = t.linear();
    const double err = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (err > 1e-6 || r.determinant() < 0)
        throw std::invalid_argument(field + ": rotation is not a proper rotation (orthonormality error " +
                                    formatNumber(err) + ", determinant " + formatNumber(r.determinant()) + ")");
}

}  // namespace

SerialChain::SerialChain(std::vector<Joint> joints, const Eigen::Isometry3d& base, const Eigen::Isometry3d& tool)
    : joints_(std::move(joints)), base_(base), tool_(tool) {
    if (joints_.empty()) throw std::invalid_argument("SerialChain: the chain has no joints");
    checkRigid(base_, "SerialChain: base");
    checkRigid(tool_, "SerialChain: tool");
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        Joint& j = joints_[i];
        const std::string field =
            "SerialChain: joint " + std::to_string(i) + (j.name.empty() ? std::string() : " '" + j.name + "'");
        if (!j.axis.allFinite()) throw std::invalid_argument(field + ": axis " + vectorText(j.axis) + " is not finite");
        const double n = j.axis.norm();
        if (n < 1e-9) throw std::invalid_argument(field + ": axis " + vectorText(j.axis) + " has zero length");
        j.axis /= n;
        checkRigid(j.origin, field + ": origin");
        j.limits.validate(field + ": limits");
        if (j.type == JointType::Prismatic && j.limits.continuous)
            throw std::invalid_argument(field + ": a prismatic joint cannot be continuous");
        limits_.push_back(j.limits);
    }
}

SerialChain SerialChain::fromDh(const std::vector<DhRow>& rows, const Eigen::Isometry3d& base,
                                const Eigen::Isometry3d& tool) {
    std::vector<Joint> joints;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const DhRow& r = rows[i];
        for (double v : {r.alpha, r.a, r.d, r.theta})
            if (!std::isfinite(v))
                throw std::invalid_argument("SerialChain: DH row " + std::to_string(i) + " has a non-finite value " +
                                            formatNumber(v));
        Joint j;
        j.name = "dh" + std::to_string(i);
        j.type = r.type;
        j.axis = Eigen::Vector3d::UnitZ();
        j.origin = Eigen::Isometry3d::Identity();
        j.origin.rotate(Eigen::AngleAxisd(r.alpha, Eigen::Vector3d::UnitX()));
        j.origin.translate(Eigen::Vector3d(r.a, 0.0, r.d));
        j.origin.rotate(Eigen::AngleAxisd(r.theta, Eigen::Vector3d::UnitZ()));
        j.limits = r.limits;
        joints.push_back(j);
    }
    return SerialChain(std::move(joints), base, tool);
}

bool SerialChain::withinLimits(const Eigen::VectorXd& q) const {
    return sensorplan::withinLimits(limits_, q);
}

void SerialChain::checkSize(const Eigen::VectorXd& q) const {
    if (q.size() != dof())
        throw std::invalid_argument("SerialChain: configuration has " + std::to_string(q.size()) +
                                    " values, the chain " + std::to_string(dof()) + " joints");
}

std::vector<Eigen::Isometry3d> SerialChain::linkFrames(const Eigen::VectorXd& q) const {
    checkSize(q);
    std::vector<Eigen::Isometry3d> frames;
    frames.reserve(joints_.size());
    Eigen::Isometry3d t = base_;
    for (std::size_t i = 0; i < joints_.size(); ++i) {
        const Joint& j = joints_[i];
        t = t * j.origin;
        const double v = q[static_cast<Eigen::Index>(i)];
        if (j.type == JointType::Revolute)
            t.rotate(Eigen::AngleAxisd(v, j.axis));
        else
            t.translate(v * j.axis);
        frames.push_back(t);
    }
    return frames;
}

Eigen::Isometry3d SerialChain::endEffector(const Eigen::VectorXd& q) const {
    return linkFrames(q).back() * tool_;
}

}  // namespace sensorplan
