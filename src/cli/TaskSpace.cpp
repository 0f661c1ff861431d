#include "TaskSpace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sensorplan/core/Angles.h"

namespace sensorplan::cli {

Eigen::VectorXd fullConfiguration(const Scene& scene, const Eigen::VectorXd& q) {
    if (q.size() == scene.dof()) return q;
    const std::vector<int>& active = scene.activeJoints();
    if (q.size() != static_cast<Eigen::Index>(active.size()))
        throw std::logic_error("fullConfiguration: a state of " + std::to_string(q.size()) + " values for an arm of " +
                               std::to_string(scene.dof()) + " joints");
    Eigen::VectorXd full = scene.start();
    for (std::size_t k = 0; k < active.size(); ++k) full[active[k]] = q[static_cast<Eigen::Index>(k)];
    return full;
}

std::vector<Eigen::Vector2d> armOutline(const Scene& scene, const Eigen::VectorXd& q) {
    std::vector<Eigen::Vector2d> points;
    points.push_back(scene.chain().base().translation().head<2>());
    for (const Eigen::Isometry3d& frame : scene.chain().linkFrames(q)) points.push_back(frame.translation().head<2>());
    points.push_back(scene.toolPoint(q).head<2>());
    return points;
}

void interpolateMotion(const Scene& scene, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step,
                       std::vector<Eigen::VectorXd>& out) {
    Eigen::VectorXd d = b - a;
    for (int j = 0; j < d.size(); ++j)
        if (scene.limits()[static_cast<std::size_t>(j)].continuous) d[j] = std::remainder(d[j], kTwoPi);
    const int steps = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / step)));
    for (int k = 1; k <= steps; ++k) out.push_back(a + d * (double(k) / steps));
}

StartConnection startConnection(const Scene& scene) {
    StartConnection c;
    c.written = scene.start();
    c.vertex = scene.configuration(scene.startVertex());
    c.moves = (c.written - c.vertex).cwiseAbs().maxCoeff() > 1e-9;
    std::vector<Eigen::VectorXd> states{c.written};
    if (c.moves) interpolateMotion(scene, c.written, c.vertex, kDrawnMotionStep, states);
    for (const Eigen::VectorXd& q : states) c.toolPath.push_back(scene.toolPoint(q).head<2>());
    return c;
}

std::string runTitle(const Scene& scene, const ArmRunRecord& report) {
    return scene.name() + ": " + report.spec.planner.name() + " " + toString(report.spec.kind);
}

TaskGoal taskGoal(const Scene& scene, const ArmRunRecord& report) {
    TaskGoal g;
    if (report.spec.kind != ProblemKind::FindGoal || !scene.hasGoal()) return g;
    if (scene.goal().kind == SceneGoal::Kind::TaskPoint)
        g.cell = scene.goal().cell;
    else
        g.point = scene.toolPoint(scene.goal().joints).head<2>();
    return g;
}

std::string agentRunCaption(const ArmRunRecord& report) {
    const SearchResult& r = report.result;
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    return std::to_string(r.moves) + " moves, " + std::to_string(r.failedMoves) + " failed, " +
           std::to_string(report.coveredCells) + " task cells cleaned" +
           (report.reachableCells ? " of " + std::to_string(*report.reachableCells) + " reachable" : "") +
           (r.reached               ? "; goal reached"
            : r.unreachable && find ? "; goal proved unreachable"
            : r.stopped             ? "; stopped"
                                    : "");
}

}  // namespace sensorplan::cli
