#include "SceneRun.h"

#include "sensorplan/viz/SheetPicture.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <stdexcept>

#include "DataPath.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/planners/PlannerRegistry.h"

namespace sensorplan::cli {

std::string parseScenePlanner(const std::string& name, ProblemKind kind) {
    if (const PlannerEntry* e = findPlanner(name); e && e->accepts(kind)) return e->name;
    throw InputError("--planner \"" + name + "\": unknown planner for " +
                     (kind == ProblemKind::FindGoal ? "plan" : "cover") + "; accepted: " + plannerNameList(kind) +
                     " (case does not matter)");
}

std::string resolveScenePath(const std::string& scene) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(scene, ec) || scene.find('/') != std::string::npos) return scene;
    // A bare name: try the bundled scenes, else report the path as given (Scene::load names it).
    try {
        const fs::path dir = dataDirectory();
        for (const fs::path& candidate : {dir / scene, dir / (scene + ".yaml")})
            if (fs::is_regular_file(candidate, ec)) return candidate.string();
    } catch (const InputError&) {
    }
    return scene;
}

namespace {

std::string sensorBasedNames() {
    std::string names;
    for (const PlannerEntry& e : plannerRegistry())
        if (e.sensorBased) names += (names.empty() ? "" : ", ") + e.name;
    return names;
}

}  // namespace

void printSummary(std::ostream& out, const SceneRunReport& report, const Scene& scene) {
    if (!report.sensorBased) {
        out << "scene " << scene.name() << " (" << scene.path() << "): " << report.spec.planner
            << (report.exact         ? " reached the goal"
                : report.approximate ? " found only an approximate path"
                                     : " found no path")
            << " in " << report.planSeconds << " s\n"
            << "state checks " << report.stateChecks << ", motion checks " << report.motionChecks << ", path length "
            << report.pathLength << "\n"
            << "sensing: " << report.checker << '\n';
        return;
    }
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    const SearchResult& r = report.result;
    out << "scene " << scene.name() << " (" << scene.path() << "): " << toString(scene.armType()) << " arm, "
        << scene.dof() << " joints, " << toString(scene.graphType()) << " graph of " << scene.vertexCount()
        << " vertices\n";
    out << report.spec.planner << ' ' << (find ? "find-goal" : "cover-goal") << ": ";
    if (find)
        out << (r.reached ? "goal reached"
                : r.unreachable && report.goalRefused
                    ? "goal proved unreachable: no goal configuration is free (checked before moving)"
                : r.unreachable      ? "goal proved unreachable: no path on this graph"
                : report.goalRefused ? "goal refused: no goal configuration connects to the graph"
                                     : "stopped");
    else
        out << "covered " << report.coveredCells << " task cells"
            << (report.reachableCells ? " of " + std::to_string(*report.reachableCells) + " reachable (oracle)" : "")
            << (r.stopped ? ", stopped" : "");
    out << '\n';
    char line[512];
    std::snprintf(line, sizeof line,
                  "moves %llu, failed moves %llu, marks %llu, motion checks %llu, state checks %llu\n"
                  "plan %.6f s (computation), %.6f s with sensing\n"
                  "sensing: %s\n",
                  static_cast<unsigned long long>(r.moves), static_cast<unsigned long long>(r.failedMoves),
                  static_cast<unsigned long long>(r.marks), static_cast<unsigned long long>(report.motionChecks),
                  static_cast<unsigned long long>(report.stateChecks), r.planSeconds, report.wallSeconds,
                  report.checker.c_str());
    out << line;
}

MarkingKind parseMarkingOption(const std::string& marking) {
    try {
        return parseMarkingKind(marking);
    } catch (const std::invalid_argument& e) {
        throw InputError("--marking \"" + marking + "\": " + e.what());
    }
}

void printSceneRun(std::ostream& out, const SceneRunReport& report, const Scene& scene, ReportFormat format) {
    if (format == ReportFormat::Json)
        out << (report.sensorBased ? toJson(report, scene) : toOmplJson(report, scene)).dump() << '\n';
    else
        printSummary(out, report, scene);
}

void drawScenePicture(const Scene& scene, const SceneRunReport& report, const std::string& path) {
    const SheetGraph* sheets = scene.sheetGraph();
    if (sheets == nullptr || sheets->arm().dof() != 2)
        throw InputError("--picture " + path + ": pictures are drawn for 2-link arms on sheet graphs only; " +
                         scene.path() + " is not one");
    if (!report.sensorBased)
        throw InputError("--picture " + path + ": pictures draw the runs of the sensor-based planners (" +
                         sensorBasedNames() + "), not " + report.spec.planner + "'s");
    viz::SheetPictureOptions o;
    o.title = scene.name() + ": " + report.spec.planner +
              (report.spec.kind == ProblemKind::CoverGoal ? " cover-goal" : " find-goal");
    if (report.spec.kind == ProblemKind::FindGoal && scene.hasGoal()) o.goalCell = scene.goal().cell;
    for (std::size_t i = 0; i < scene.world().obstacleCount(); ++i) {
        const fcl::AABBd& box = scene.world().obstacle(i).getAABB();
        o.footprints.emplace_back(Eigen::Vector2d(box.min_[0], box.min_[1]), Eigen::Vector2d(box.max_[0], box.max_[1]));
    }
    o.collides = [&scene](const Eigen::VectorXd& q) { return !scene.world().stateValid(q); };
    viz::drawSheetExploration(*sheets, report.result, o, path);
}

void SceneRunOptions::declare(CLI::App& sub, const std::string& plannerHelp) {
    sub.add_option("--scene", scene, "Scene file (YAML, see environments/README.md) or a bundled scene name")
        ->required();
    sub.add_option("--planner", planner, plannerHelp);
    sub.add_option("--marking", marking,
                   "incremental (ch. 6, default), scratch or focused (LPA*/D* Lite toward the agent)");
    sub.add_flag("--json", json, "Print one JSON document instead of the summary");
    sub.add_option("--picture", picture,
                   "Also draw the run to FILE.png or FILE.svg: task space and both IK sheets (2-link arms)");
}

Scene SceneRunOptions::loadScene(const SceneRunSpec& spec) const {
    Scene loaded = Scene::load(resolveScenePath(scene));
    for (const std::string& w : loaded.warnings()) std::cerr << "warning: " << w << "\n";
    if (spec.kind == ProblemKind::FindGoal && !loaded.hasGoal())
        throw InputError(loaded.path() + ": the scene has no goal; plan needs one (cover does not)");
    return loaded;
}

int SceneRunOptions::runAndPrint(const Scene& loaded, const SceneRunSpec& spec) const {
    const SceneRunReport report = runScene(loaded, spec);
    if (!picture.empty()) drawScenePicture(loaded, report, picture);
    printSceneRun(std::cout, report, loaded, json ? ReportFormat::Json : ReportFormat::Summary);
    std::cout.flush();
    return std::cout ? 0 : 1;
}

}  // namespace sensorplan::cli
