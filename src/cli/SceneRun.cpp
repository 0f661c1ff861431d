#include "SceneRun.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <stdexcept>

#include "DataPath.h"
#include "ScenePicture.h"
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

void SceneRunOptions::declare(CLI::App& sub, const std::string& plannerHelp) {
    sub.add_option("--scene", scene, "Scene file (YAML, see environments/README.md) or a bundled scene name")
        ->required();
    sub.add_option("--planner", planner, plannerHelp);
    sub.add_option("--marking", marking,
                   "incremental (ch. 6, default), scratch or focused (LPA*/D* Lite toward the agent)");
    sub.add_flag("--json", json, "Print one JSON document instead of the summary");
    sub.add_option("--picture", picture,
                   "Also draw the run to FILE.png or FILE.svg (after the result is printed): the task space "
                   "(cells cleaned, obstacles cut at the task height, the tool's path, arm poses), and both IK "
                   "sheets for 2-link planar arms");
}

Scene SceneRunOptions::loadScene(const SceneRunSpec& spec) const {
    Scene loaded = Scene::load(resolveScenePath(scene));
    for (const std::string& w : loaded.warnings()) std::cerr << "warning: " << w << "\n";
    if (spec.kind == ProblemKind::FindGoal && !loaded.hasGoal())
        throw InputError(loaded.path() + ": the scene has no goal; plan needs one (cover does not)");
    return loaded;
}

int SceneRunOptions::runAndPrint(const Scene& loaded, const SceneRunSpec& spec) const {
    if (!picture.empty()) checkPicturePath(picture);
    const SceneRunReport report = runScene(loaded, spec);
    // The result first: a picture that cannot be written must not lose it.
    printSceneRun(std::cout, report, loaded, json ? ReportFormat::Json : ReportFormat::Summary);
    std::cout.flush();
    if (!picture.empty()) drawScenePicture(loaded, report, picture);
    return std::cout ? 0 : 1;
}

}  // namespace sensorplan::cli
