#include "sensorplan/reactive/ToolMotion.h"

#include <limits>
#include <stdexcept>

namespace sensorplan {

namespace {
ScaraArm withFreeWrist(const ScaraArm& arm) {
    ScaraParameters p = arm.parameters();
    p.wrist = JointLimits::unlimited();
    return ScaraArm(p);
}
}  // namespace

ToolMotion::ToolMotion(const ScaraArm& arm, const Eigen::Vector4d& start)
    : arm_(withFreeWrist(arm)), wrist_(start[3]), height_(arm.endEffector(start).translation().z()) {
    if (!arm.withinLimits(start)) throw std::invalid_argument("ToolMotion: the start is outside the arm's limits");
    // The elbow of the start: the IK solution nearest to it.
    const Eigen::Vector3d at = arm.endEffector(start).translation();
    double best = std::numeric_limits<double>::infinity();
    elbow_ = Elbow::Up;
    for (const ScaraSolution& s : arm_.inverse(at, 0.0)) {
        const double d = (s.q.head<2>() - start.head<2>()).norm();
        if (d < best) {
            best = d;
            elbow_ = s.elbow;
        }
    }
    if (!std::isfinite(best))
        throw std::invalid_argument("ToolMotion: no IK solution at the start's own tool position");
}

std::optional<Eigen::Vector4d> ToolMotion::solve(const Eigen::Vector2d& p) const {
    for (const ScaraSolution& s : arm_.inverse(Eigen::Vector3d(p.x(), p.y(), height_), 0.0)) {
        if (s.elbow != elbow_) continue;
        Eigen::Vector4d q = s.q;
        q[3] = wrist_;
        return q;
    }
    return std::nullopt;
}

Eigen::Vector2d ToolMotion::tool(const Eigen::Vector4d& q) const {
    return arm_.endEffector(q).translation().head<2>();
}

}  // namespace sensorplan
