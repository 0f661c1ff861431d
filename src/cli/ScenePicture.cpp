#include "ScenePicture.h"

#include <algorithm>

#include "TaskSpace.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/collision/CrossSection.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/viz/Image.h"
#include "sensorplan/viz/SheetPicture.h"
#include "sensorplan/viz/TaskPicture.h"

namespace sensorplan::cli {
namespace {

constexpr std::size_t kPosesAlong = 4;  // arm poses drawn between the start and the end

std::vector<viz::OutlineEdge> outlineAt(const Scene& scene, double z) {
    std::vector<viz::OutlineEdge> out;
    for (const SectionEdge& e : crossSection(scene.world(), z)) out.push_back({e.ends, e.obstacle});
    return out;
}

/// The arm at @p q seen from above: base, every joint, the tool point.
viz::TaskPicture::Pose pose(const Scene& scene, const Eigen::VectorXd& q, viz::TaskPicture::Pose::Kind kind) {
    viz::TaskPicture::Pose p;
    p.kind = kind;
    p.points = armOutline(scene, q);
    return p;
}

viz::TaskPicture taskPicture(const Scene& scene, const ArmRunRecord& report) {
    const TaskGrid& grid = scene.taskGrid();
    viz::TaskPicture p;
    p.title = runTitle(scene, report);
    p.origin = grid.origin();
    p.cellSize = grid.cellSize();
    p.cols = grid.width();
    p.rows = grid.height();
    if (scene.cellsEnumerated()) {  // else (cells computed on first ask) every cell is drawn as mapped
        p.mapped.resize(grid.cellCount());
        for (std::size_t c = 0; c < grid.cellCount(); ++c) p.mapped[c] = scene.cellMapped(c) ? 1 : 0;
    }
    p.sectionZ = scene.taskHeight();
    p.obstacleEdges = outlineAt(scene, p.sectionZ);
    const TaskGoal goal = taskGoal(scene, report);
    p.goalCell = goal.cell;
    p.goalPoint = goal.point;

    std::vector<Eigen::VectorXd> states;  // what the arm (or the planner's path) went through
    if (report.sensorBased()) {
        p.visits.assign(grid.cellCount(), 0);
        for (VertexId v : report.result.trajectory) {
            states.push_back(scene.configuration(v));
            if (const auto c = scene.cell(v)) ++p.visits[*c];
        }
        for (const Attempt& a : report.result.attempts)
            if (!a.ok) p.failed.push_back(scene.toolPoint(scene.configuration(a.to)).head<2>());
        p.pathLabel = "tool path";
        p.caption = agentRunCaption(report);
    } else {
        for (const Eigen::VectorXd& q : report.path) {
            const Eigen::VectorXd full = fullConfiguration(scene, q);
            if (states.empty()) {
                states.push_back(full);
            } else {
                const Eigen::VectorXd from = states.back();  // a copy: interpolate() grows states
                interpolateMotion(scene, from, full, kDrawnMotionStep, states);
            }
        }
        p.pathLabel = report.spec.planner.name() + "'s path";
        p.caption = report.spec.planner.name() + ": " +
                    (report.exact         ? "exact solution"
                     : report.approximate ? "approximate solution"
                                          : "no solution") +
                    (report.path.empty() ? std::string()
                                         : ", " + std::to_string(report.path.size()) + " states, length " +
                                               formatNumber(report.pathLength, 4) + " in joint space") +
                    ", " + std::to_string(report.motionChecks) + " motion checks";
    }
    for (const Eigen::VectorXd& q : states) p.toolPath.push_back(scene.toolPoint(q).head<2>());
    if (report.sensorBased()) {  // the run starts at the start's vertex: the written start and its motion there too
        const StartConnection start = startConnection(scene);
        if (start.moves) {
            p.poses.push_back(pose(scene, start.written, viz::TaskPicture::Pose::Kind::Written));
            p.startMotion = start.toolPath;
        }
    }
    if (!states.empty()) {
        p.poses.push_back(pose(scene, states.front(), viz::TaskPicture::Pose::Kind::Start));
        for (std::size_t k = 1; k <= kPosesAlong && states.size() > 2; ++k)
            p.poses.push_back(
                pose(scene, states[k * (states.size() - 1) / (kPosesAlong + 1)], viz::TaskPicture::Pose::Kind::Along));
        if (states.size() > 1) p.poses.push_back(pose(scene, states.back(), viz::TaskPicture::Pose::Kind::End));
    } else {
        p.poses.push_back(pose(scene, scene.start(), viz::TaskPicture::Pose::Kind::Start));
    }
    return p;
}

}  // namespace

void checkPicturePath(const std::string& path) {
    try {
        viz::imageFormatOf(path);
    } catch (const InputError& e) {
        throw InputError(std::string("--picture: ") + e.what());
    }
}

void drawScenePicture(const Scene& scene, const ArmRunRecord& report, const std::string& path) {
    try {
        const SheetGraph* sheets = scene.sheetGraph();
        if (sheets != nullptr && scene.armType() == ArmType::Planar && sheets->arm().dof() == 2 &&
            report.sensorBased()) {
            viz::SheetPictureOptions o;
            o.title = runTitle(scene, report);
            if (report.spec.kind == ProblemKind::FindGoal && scene.hasGoal()) o.goalCell = scene.goal().cell;
            o.outline = outlineAt(scene, 0.0);  // a planar arm lives in z = 0
            o.collides = [&scene](const Eigen::VectorXd& q) { return !scene.world().stateValid(q); };
            viz::drawSheetExploration(*sheets, report.result, o, path);
            return;
        }
        viz::drawTaskPicture(taskPicture(scene, report), path);
    } catch (const InputError& e) {
        throw InputError(std::string("--picture: ") + e.what());
    }
}

}  // namespace sensorplan::cli
