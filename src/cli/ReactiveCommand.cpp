/// @file `sensorplan reactive`: the chapter 3 reactive controller on a SCARA scene (figs. 3-3, 3-4).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "Command.h"
#include "DataPath.h"
#include "ScenePicture.h"
#include "SceneRun.h"
#include "TaskSpace.h"
#include "Viewer.h"
#include "Viewer3d.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/collision/CrossSection.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/reactive/ReactiveController.h"
#include "sensorplan/reactive/ReactiveOracle.h"
#include "sensorplan/viz/TaskPicture.h"

namespace sensorplan::cli {

namespace {

using nlohmann::ordered_json;

struct ReactiveReport {
    ReactiveOptions options;
    ReactiveResult result;
    ReactiveReachability oracle;
};

std::string title(const Scene& scene) {
    return scene.name() + ": reactive controller (ch. 3), cell-closing coverage";
}

std::string caption(const ReactiveReport& r) {
    return std::to_string(r.result.coveredCells) + " of " + std::to_string(r.oracle.cells) +
           " reachable cells covered, at most " + std::to_string(r.result.maxVisits) + " visits to a cell, " +
           std::to_string(r.result.contacts) + " contacts, path " + formatNumber(r.result.pathLength, 4) +
           " m, ended by " + r.result.terminatedBy;
}

ordered_json toJson(const Scene& scene, const ReactiveReport& r) {
    const ReactiveResult& x = r.result;
    ordered_json j;
    j["scene"] = scene.name();
    j["scene_file"] = scene.path();
    j["control_rate"] = r.options.controlRate;
    j["seed"] = r.options.seed;
    j["grid"] = {{"cols", scene.taskGrid().width()},
                 {"rows", scene.taskGrid().height()},
                 {"cell_size", scene.taskGrid().cellSize()}};
    j["covered_cells"] = x.coveredCells;
    j["reachable_cells"] = r.oracle.cells;
    j["max_visits"] = x.maxVisits;
    j["visits"] = x.visits;
    j["contacts"] = x.contacts;
    j["path_length"] = x.pathLength;
    j["control_steps"] = x.controlSteps;
    j["terminated_by"] = x.terminatedBy;
    j["moves"] = x.plan.moves;
    j["failed_moves"] = x.plan.failedMoves;
    j["closed_cells"] = x.plan.closedCells;
    j["unexplored_doors"] = x.plan.unexploredDoors;
    j["start_cell"] = x.startCell;
    j["end_cell"] = x.endCell;
    return j;
}

void printSummary(std::ostream& out, const Scene& scene, const ReactiveReport& r) {
    const ReactiveResult& x = r.result;
    out << "scene " << scene.name() << " (" << scene.path() << "): reactive controller at "
        << formatNumber(r.options.controlRate) << " Hz, " << scene.taskGrid().width() << " x "
        << scene.taskGrid().height() << " cells of " << formatNumber(scene.taskGrid().cellSize()) << " m\n"
        << "covered " << x.coveredCells << " of " << r.oracle.cells << " reachable cells (oracle); ended by "
        << x.terminatedBy << "\n";
    std::vector<std::uint64_t> histogram(x.maxVisits + 1, 0);
    for (std::uint32_t v : x.visits) ++histogram[v];
    out << "visits per cell:";
    for (std::size_t k = 1; k < histogram.size(); ++k) out << ' ' << k << "x " << histogram[k];
    out << "\n";
    char line[256];
    std::snprintf(line, sizeof line, "moves %llu, failed %llu, contacts %llu, path %.3f m, control steps %llu\n",
                  static_cast<unsigned long long>(x.plan.moves), static_cast<unsigned long long>(x.plan.failedMoves),
                  static_cast<unsigned long long>(x.contacts), x.pathLength,
                  static_cast<unsigned long long>(x.controlSteps));
    out << line;
}

std::vector<Eigen::Vector2d> outline(const Scene& scene, const Eigen::Vector4d& q) {
    return armOutline(scene, Eigen::VectorXd(q));
}

void drawPicture(const Scene& scene, const ReactiveReport& r, const std::string& path) {
    const TaskGrid& grid = scene.taskGrid();
    viz::TaskPicture p;
    p.title = title(scene);
    p.caption = caption(r);
    p.origin = grid.origin();
    p.cellSize = grid.cellSize();
    p.cols = grid.width();
    p.rows = grid.height();
    p.visits = r.result.visits;
    p.visitNumbers = true;
    p.mapped.assign(r.oracle.withinReach.begin(), r.oracle.withinReach.end());
    p.sectionZ = scene.taskHeight();
    for (const SectionEdge& e : crossSection(scene.world(), p.sectionZ))
        p.obstacleEdges.push_back({e.ends, e.obstacle});
    p.toolPath = r.result.toolPath;
    p.failed = r.result.contactPoints;
    p.failedLabel = "contact (where the tool halted)";
    p.poses.push_back({outline(scene, r.result.startConfiguration), viz::TaskPicture::Pose::Kind::Start});
    p.poses.push_back({outline(scene, r.result.endConfiguration), viz::TaskPicture::Pose::Kind::End});
    try {
        viz::drawTaskPicture(p, path);
    } catch (const InputError& e) {
        throw InputError(std::string("--picture: ") + e.what());
    }
}

/// The viewer's data in the form sceneViewerData gives it: one frame per cell Plan entered, the
/// tool's path since the frame before, the failed moves with their target cell's centre.
ordered_json viewerData(const Scene& scene, const ReactiveReport& r) {
    const TaskGrid& grid = scene.taskGrid();
    const ReactiveResult& x = r.result;
    ordered_json j;
    j["kind"] = "scene";
    j["title"] = title(scene);
    j["planner"] = "reactive";
    j["problem"] = toString(ProblemKind::CoverGoal);
    j["cleans"] = true;
    addSceneFrame(j, scene, [&](std::size_t c) { return r.oracle.withinReach[c] != 0; });
    j["goal_cell"] = nullptr;
    j["goal_point"] = nullptr;
    j["start_arm"] = viewerPoints(outline(scene, x.startConfiguration));
    ordered_json arms = ordered_json::array(), traces = ordered_json::array(), cells = ordered_json::array();
    ordered_json failed = ordered_json::array();
    std::vector<Eigen::VectorXd> configurations;  // per frame, for the 3-D view
    // Frame 1: the walk from the start configuration to the start cell's centre.
    std::size_t from = 0;
    const auto frame = [&](const Eigen::Vector4d& q, std::size_t cell, std::size_t pathEnd) {
        const std::size_t begin = from == 0 ? 0 : from - 1;  // overlap one point so the trace is continuous
        arms.push_back(viewerPoints(outline(scene, q)));
        configurations.emplace_back(q);
        traces.push_back(viewerPoints(std::vector<Eigen::Vector2d>(x.toolPath.begin() + static_cast<long>(begin),
                                                                   x.toolPath.begin() + static_cast<long>(pathEnd))));
        cells.push_back(cell);
        from = pathEnd;
    };
    frame(x.startConfiguration, x.startCell, x.startPathEnd);
    for (const ReactiveMove& m : x.moves) {
        if (m.ok) {
            frame(m.configuration, m.to, m.pathEnd);
        } else {
            failed.push_back(arms.size());
            for (const auto& xy : viewerPoints({grid.center(m.to)})) failed.push_back(xy);
        }
    }
    j["caption"] = caption(r);
    j["arms"] = std::move(arms);
    j["traces"] = std::move(traces);
    j["cells"] = std::move(cells);
    j["failed"] = std::move(failed);
    addView3d(j, scene, x.startConfiguration, configurations);
    return j;
}

/// `sensorplan reactive --scene FILE [--json] [--picture FILE] [--viewer FILE] [--seed N] [--rate HZ]`.
class ReactiveCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        sub_ = app.add_subcommand(
            "reactive",
            "The ch. 3 reactive controller: a SCARA covers its task grid by force sensing alone (figs. 3-3, 3-4)");
        sub_->add_option("--scene", scene_,
                         "SCARA scene file (YAML) or a bundled scene name (scara-empty: fig. 3-3, scara-buckets: "
                         "fig. 3-4)")
            ->required();
        sub_->add_flag("--json", json_, "Print one JSON document instead of the summary");
        sub_->add_option("--picture", picture_,
                         "Also draw FILE.png or FILE.svg: visit counts per cell, the tool's path, the contacts")
            ->check(nonEmptyPath());
        sub_->add_option("--viewer", viewer_,
                         "Also write FILE.html: a self-contained page playing the run back, one frame per cell entered")
            ->check(nonEmptyPath());
        sub_->add_option("--seed", seed_, "Seed of the force noise and of Wander (default 1)")
            ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{4294967295u}));
        sub_->add_option("--rate", rate_, "Control rate in Hz (default 300, as the lab ran)")
            ->check(finiteRange(1.0, 100000.0));
        sub_->footer(
            "Exit code 0 when the run ends; 2 for bad input (scene file, option or value).\n"
            "JSON fields: covered_cells (cells the tool entered), reachable_cells (ORACLE: BFS over the true cell\n"
            "grid from the start cell, computed apart from the controller), max_visits, visits (per cell, index\n"
            "y * cols + x), contacts (force above the threshold), path_length (m, the tool in the task plane),\n"
            "control_steps, terminated_by (\"doors\": the unexplored-door counter reached 0; \"no-candidate\",\n"
            "\"trapped\" or \"steps\" otherwise), moves, failed_moves, closed_cells, unexplored_doors. See\n"
            "docs/REACTIVE.md for the reading of the thesis (rates, stiffness, threshold, Halt, suppression).");
        return sub_;
    }

    int run() override {
        if (!picture_.empty()) checkPicturePath(picture_);
        if (!viewer_.empty()) checkViewerPath(viewer_);
        const Scene scene = loadSceneArgument(scene_);
        ReactiveReport report;
        report.options.seed = seed_;
        report.options.sensor.seed = seed_;
        report.options.controlRate = rate_;
        report.oracle = reactiveReachability(scene);
        report.result = ReactiveController(scene, report.options).run();
        if (json_)
            std::cout << toJson(scene, report).dump() << '\n';
        else
            printSummary(std::cout, scene, report);
        std::cout.flush();
        if (!picture_.empty()) drawPicture(scene, report, picture_);
        if (!viewer_.empty()) writeViewer(viewer_, viewerData(scene, report));
        return std::cout ? 0 : 1;
    }

  private:
    CLI::App* sub_ = nullptr;
    std::string scene_;
    std::string picture_;
    std::string viewer_;
    bool json_ = false;
    std::uint64_t seed_ = 1;
    double rate_ = 300.0;
};

}  // namespace

std::unique_ptr<Command> makeReactiveCommand() {
    return std::make_unique<ReactiveCommand>();
}

}  // namespace sensorplan::cli
