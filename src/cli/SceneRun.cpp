#include "SceneRun.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <ostream>
#include <random>
#include <stdexcept>

#include <ompl/util/RandomNumbers.h>

#include "ArmReport.h"
#include "Command.h"
#include "DataPath.h"
#include "MemoryBudget.h"
#include "OptionValue.h"
#include "ScenePicture.h"
#include "Viewer.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/search/MarkingKind.h"

namespace sensorplan::cli {

ArmPlanner parseScenePlanner(const std::string& name, ProblemKind kind) {
    if (const std::optional<ArmPlanner> planner = findArmPlanner(name, kind)) return *planner;
    // A known planner of the other problem kind (PDFS-FORGET covers only; RRT and the like find a
    // goal only): say which command runs it rather than calling it unknown.
    if (const PlannerEntry* known = findPlanner(name))
        throw InputError("--planner \"" + name + "\": " + known->name +
                         (kind == ProblemKind::FindGoal ? " is a cover-goal planner: it runs with `sensorplan cover`"
                                                        : " is a find-goal planner: it runs with `sensorplan plan`") +
                         "; accepted by " + (kind == ProblemKind::FindGoal ? "plan" : "cover") + ": " +
                         plannerNameList(kind) + " (case does not matter)");
    throw InputError("--planner \"" + name + "\": unknown planner for " +
                     (kind == ProblemKind::FindGoal ? "plan" : "cover") + "; accepted: " + plannerNameList(kind) +
                     " (case does not matter)");
}

CLI::Validator nonEmptyPath() {
    return CLI::Validator(
        [](std::string& s) { return s.empty() ? std::string("the file name is empty") : std::string(); }, "PATH");
}

CLI::Validator finiteRange(double lo, double hi) {
    const CLI::Range range(lo, hi);
    return CLI::Validator(
        [range, lo, hi](std::string& s) {
            double value = 0.0;
            if (CLI::detail::lexical_cast(s, value) && std::isnan(value))
                return "Value " + s + " is not a number (expected one from " + formatNumber(lo) + " to " +
                       formatNumber(hi) + ")";
            return range(s);
        },
        range.get_description());
}

Scene loadSceneArgument(const std::string& scene, const SceneLoadOptions& options, const std::string& option) {
    Scene loaded = Scene::load(resolveScenePath(scene, option), options);
    for (const std::string& w : loaded.warnings()) std::cerr << "warning: " << w << "\n";
    return loaded;
}

void printSummary(std::ostream& out, const ArmRunRecord& report, const Scene& scene) {
    if (!report.sensorBased()) {
        out << "scene " << scene.name() << " (" << scene.path() << "): " << report.spec.planner.name()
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
    out << report.spec.planner.name() << ' ' << toString(report.spec.kind) << ": ";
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
            << (r.stopped
                    ? ", stopped"
                    : "; " + std::to_string(scene.mappedCellCount() - report.coveredCells - report.unprovedCells) +
                          " of the " + std::to_string(scene.mappedCellCount()) + " mapped cells proved unreachable")
            << (report.unprovedCells > 0 ? ", " + std::to_string(report.unprovedCells) + " given up unproved" : "");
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
    return optionValue("--marking", marking, parseMarkingKind(marking));
}

void printSceneRun(std::ostream& out, const ArmRunRecord& report, const Scene& scene, ReportFormat format) {
    if (format == ReportFormat::Json)
        out << armRunJson(report, scene).dump() << '\n';
    else
        printSummary(out, report, scene);
}

CLI::Option* declareSeedOption(CLI::App& sub, std::uint32_t& seed) {
    return sub
        .add_option("--seed", seed,
                    "Seed of OMPL's random numbers (1..4294967295): the same seed repeats a sampling planner's run "
                    "(default: a fresh seed each run, reported as the JSON's seed)")
        ->check(CLI::Range(std::uint32_t{1}, std::uint32_t{4294967295u}));
}

std::uint32_t seedOmpl(const CLI::Option* option, std::uint32_t seed) {
    if (option == nullptr || option->count() == 0) {
        std::random_device device;
        seed = std::uniform_int_distribution<std::uint32_t>(1, std::numeric_limits<std::uint32_t>::max())(device);
    }
    ompl::RNG::setSeed(seed);
    return seed;
}

void SceneRunOptions::declare(CLI::App& sub, const std::string& plannerHelp) {
    sub.add_option("--scene", scene, "Scene file (YAML, see environments/README.md) or a bundled scene name")
        ->required();
    sub.add_option("--planner", planner, plannerHelp);
    sub.add_option("--marking", marking,
                   std::string("How marks are kept: ") + markingKindNames() + " (default " + toString(kDefaultMarking) +
                       ": focused LPA*/D* Lite toward the agent until its heuristic stops pruning, then the ch. 6 "
                       "incremental wavefront; every marking makes the same moves)");
    sub.add_flag("--json", json, "Print one JSON document instead of the summary");
    sub.add_option("--picture", picture,
                   "Also draw the run to FILE.png or FILE.svg (after the result is printed): the task space "
                   "(cells cleaned, obstacles cut at the task height, the tool's path, arm poses), and both IK "
                   "sheets for 2-link planar arms")
        ->check(nonEmptyPath());
    sub.add_option("--viewer", viewer,
                   "Also write FILE.html (after the result is printed): one self-contained page that plays the run "
                   "back frame by frame, one frame per trajectory entry (the task plane from above: cells cleaned, "
                   "obstacles, the arm, failed moves)")
        ->check(nonEmptyPath());
    sub.add_option("--viewer-mb", viewerMb,
                   "The --viewer page's size budget in MB (default 5): a longer run's page shows every failed move "
                   "and turn first, then frames evenly spaced, and says how many it left out")
        ->check(finiteRange(0.1, 10000.0));
    addMemoryOption(sub, memory);
}

Scene SceneRunOptions::loadScene(const ArmRunSpec& spec) const {
    Scene loaded = loadSceneArgument(scene);
    if (spec.kind == ProblemKind::FindGoal && !loaded.hasGoal())
        throw InputError(loaded.path() + ": the scene has no goal; plan needs one (cover does not)");
    if (spec.kind == ProblemKind::CoverGoal) loaded.requireEnumeratedCells("cover");
    return loaded;
}

void SceneRunOptions::prepareRun(const Scene& loaded, ArmRunSpec& spec) const {
    if (!picture.empty()) checkPicturePath(picture);
    if (!viewer.empty()) checkViewerPath(viewer);
    // A lattice whose task cells are computed on first ask costs what the search touches, which no
    // estimate knows before the run: its vertices are not counted here (the run itself is bounded by
    // --memory as it goes, ArmRunSpec::memoryBudgetBytes).
    const std::uint64_t vertices = loaded.vertexCount(), cells = loaded.taskGrid().cellCount();
    requireWithinMemory(
        loaded.path() + " (" + std::to_string(vertices) + " vertices, " + std::to_string(cells) + " task cells)",
        estimateSceneRunBytes(loaded.cellsEnumerated() ? vertices : 0, cells, spec.kind == ProblemKind::CoverGoal,
                              json),
        memory);
    spec.memoryLimitBytes = memory << 20;
}

int SceneRunOptions::print(const Scene& loaded, const ArmRunRecord& report) const {
    if (report.overMemory)
        std::cerr << "warning: the run stopped (stopped: true): its memory grew by " << (report.memoryGrownBytes >> 20)
                  << " MiB, more than --memory " << memory
                  << " MiB; raise --memory, or use fewer graph steps or the focused marking\n";
    // The result first: a picture that cannot be written must not lose it.
    printSceneRun(std::cout, report, loaded, json ? ReportFormat::Json : ReportFormat::Summary);
    std::cout.flush();
    if (!picture.empty()) drawScenePicture(loaded, report, picture);
    if (!viewer.empty()) writeViewer(viewer, sceneViewerData(loaded, report), static_cast<std::size_t>(viewerMb * 1e6));
    return std::cout ? 0 : 1;
}

}  // namespace sensorplan::cli
