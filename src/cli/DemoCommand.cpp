/// @file `sensorplan demo`: the main job. On the bundled default scene the arm cleans (cover-goal)
/// with OSP and P-DFS and reaches a goal with OSP, P-DFS and OMPL's RRTConnect and PRM; then the
/// thesis's grid agents run side by side on the bundled room map. One table each; pictures and a
/// JSON record go to the output folder.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "Command.h"
#include "DataPath.h"
#include "GridReport.h"
#include "Output.h"
#include "ScenePicture.h"
#include "SceneRun.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/scene/SceneOracle.h"
#include "sensorplan/viz/GridPicture.h"

namespace sensorplan::cli {

namespace {

namespace fs = std::filesystem;

/// One row of the arm table.
struct ArmRow {
    std::string planner;
    std::string problem;
    std::string result;
    std::uint64_t moves = 0, failed = 0, motionChecks = 0, stateChecks = 0;
    double seconds = 0;
    double coverage = -1;  ///< % of the reachable cells, cover-goal only
    std::string checker;   ///< how the row sensed (ArmRunRecord::checker)
    std::string picture;
};

class DemoCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* sub = app.add_subcommand(
            "demo",
            "The main job: an arm cleans and reaches a goal in the default scene (OSP, P-DFS, RRTConnect, PRM), "
            "then the grid agents on the room map");
        sub->add_option("--scene", scene_, "Scene file or bundled scene name")->default_val("2link-boxes");
        sub->add_option("--out", out_, "Folder for the pictures and demo.json")
            ->default_val("demo-output")
            ->check(nonEmptyPath());
        sub->add_option("--time", time_, "Time limit for each of OMPL's planners, seconds (> 0)")->default_val(5.0);
        sub->footer(
            "environments/ is found next to the executable (../../environments), or where SENSORPLAN_DATA points.\n"
            "Pictures: <out>/arm-*.png (task space and the two IK sheets of a 2-link arm) and <out>/grid-*.png.");
        return sub;
    }

    int run() override {
        checkedSeconds("--time", time_);
        std::error_code ec;
        fs::create_directories(out_, ec);
        if (ec || !fs::is_directory(out_)) throw InputError("--out " + out_ + ": cannot create the folder");
        const std::string json = (fs::path(out_) / "demo.json").string();
        checkOutputPath("demo.json", json);  // before the runs, not after them
        nlohmann::ordered_json record;
        record["arm"] = armPart();
        record["grid"] = gridPart();
        writeOutputFile("demo.json", json, [&](std::ostream& out) { out << record.dump(2) << '\n'; });
        std::cout << "\nOutput: " << json << " and the pictures listed above, in " << fs::absolute(out_).string()
                  << "\n";
        return std::cout ? 0 : 1;
    }

  private:
    /// Part 1: the arm rows on the scene, their table, their JSON.
    nlohmann::ordered_json armPart() {
        (void)dataDirectory();  // a bad SENSORPLAN_DATA is reported as such, before anything runs
        const Scene scene = loadSceneArgument(scene_);
        scene.requireEnumeratedCells("demo (its cover-goal rows and oracle)");
        const std::string& path = scene.path();
        const std::uint64_t reachable = reachableCells(scene);  // the oracle, for coverage %
        const std::vector<ArmRow> rows = runArmRows(scene, reachable);
        const std::string& checker = rows.front().checker;  // every row's (runArmRows checks)

        const std::string& description = scene.description();  // optional in a scene file
        std::cout << "sensorplan demo\n\n1. Arm: " << scene.name() << " (" << path << ")\n"
                  << (description.empty() ? std::string() : "   " + description + "\n")
                  << "   The arm knows nothing of the obstacles; it learns them from the motions that fail.\n"
                  << "   cover-goal: clean every task cell it can reach (" << reachable
                  << " cells by the oracle); find-goal: reach the goal cell with any arm solution.\n"
                  << "   Every row senses through one checker: " << checker << ".\n\n";
        printArmTable(rows);
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const ArmRow& r : rows) out.push_back(armRowJson(r));
        std::cout
            << "\nmoves: successful traversals of the graph (OMPL's planners do not move the arm while planning);\n"
               "failed: motions that met an obstacle; motions / states: motion and state checks made during the\n"
               "run (OMPL's: during solve(), as `sensorplan benchmark` counts them), by the one check above;\n"
               "seconds: the whole run, sensing included; coverage: task cells cleaned / cells reachable.\n";
        for (const ArmRow& r : rows)
            if (!r.picture.empty()) std::cout << "picture: " << r.picture << '\n';
        return out;
    }

    /// Cover-goal with OSP and PDFS, then (when the scene has a goal) find-goal with OSP, PDFS,
    /// RRTConnect and PRM. Every row senses alike (runArm): CollisionWorld::motionFree at the scene's
    /// resolution, through ArmSensor for the agents and ArmMotionValidator for OMPL's planners.
    std::vector<ArmRow> runArmRows(const Scene& scene, std::uint64_t reachable) const {
        struct Run {
            ProblemKind kind;
            const char* planner;
        };
        std::vector<Run> runs = {{ProblemKind::CoverGoal, "OSP"}, {ProblemKind::CoverGoal, "PDFS"}};
        if (scene.hasGoal())
            for (const char* p : {"OSP", "PDFS", "RRTConnect", "PRM"}) runs.push_back({ProblemKind::FindGoal, p});
        std::vector<ArmRow> rows;
        for (const Run& run : runs) {
            ArmRunSpec spec;
            spec.kind = run.kind;
            spec.planner = parseScenePlanner(run.planner, run.kind);
            if (!spec.planner.sensorBased()) spec.timeLimit = time_;
            const ArmRunRecord r = runArm(scene, spec);
            ArmRow row = armRow(r, reachable);
            // Cannot happen: every run senses through CollisionWorld::motionFree.
            if (!rows.empty() && row.checker != rows.front().checker)
                throw std::logic_error("demo: the rows sense differently: " + rows.front().checker + " vs " +
                                       row.checker);
            if (const SheetGraph* sheets = scene.sheetGraph(); r.sensorBased() && sheets && sheets->arm().dof() == 2) {
                row.picture = (fs::path(out_) / ("arm-" + row.problem + "-" + toLower(row.planner) + ".png")).string();
                drawScenePicture(scene, r, row.picture);
            }
            rows.push_back(row);
        }
        return rows;
    }

    /// The table row of run @p r; @p reachable cells (the oracle's) make cover-goal's coverage.
    static ArmRow armRow(const ArmRunRecord& r, std::uint64_t reachable) {
        const bool cover = r.spec.kind == ProblemKind::CoverGoal;
        ArmRow row;
        row.planner = r.spec.planner.name();
        row.problem = toString(r.spec.kind);
        if (r.sensorBased())
            row.result = cover ? (r.coveredCells == reachable ? "covered all" : "partial")
                               : (r.result.reached                        ? "reached"
                                  : r.result.unreachable || r.goalRefused ? "unreachable"
                                                                          : "stopped");
        else
            row.result = r.exact ? "reached" : r.approximate ? "approximate" : "timed out";
        row.moves = r.result.moves;
        row.failed = r.sensorBased() ? r.result.failedMoves : r.invalidMotions;
        row.motionChecks = r.motionChecks;
        row.stateChecks = r.stateChecks;
        row.seconds = r.wallSeconds;
        row.checker = r.checker;
        if (cover) row.coverage = 100.0 * r.coveredCells / std::max<std::uint64_t>(1, reachable);
        return row;
    }

    static void printArmTable(const std::vector<ArmRow>& rows) {
        char line[256];
        std::snprintf(line, sizeof line, "%-11s %-10s %-12s %7s %7s %8s %9s %9s %9s\n", "planner", "problem", "result",
                      "moves", "failed", "motions", "states", "seconds", "coverage");
        std::cout << line << std::string(92, '-') << '\n';
        for (const ArmRow& r : rows) {
            const std::string cov = r.coverage < 0 ? "-" : formatFixed(r.coverage, 1) + "%";
            const std::string moves = r.planner == "RRTConnect" || r.planner == "PRM" ? "-" : std::to_string(r.moves);
            std::snprintf(line, sizeof line, "%-11s %-10s %-12s %7s %7llu %8llu %9llu %9.4f %9s\n", r.planner.c_str(),
                          r.problem.c_str(), r.result.c_str(), moves.c_str(), static_cast<unsigned long long>(r.failed),
                          static_cast<unsigned long long>(r.motionChecks),
                          static_cast<unsigned long long>(r.stateChecks), r.seconds, cov.c_str());
            std::cout << line;
        }
    }

    static nlohmann::ordered_json armRowJson(const ArmRow& r) {
        return {{"planner", r.planner},
                {"problem", r.problem},
                {"result", r.result},
                {"moves", r.moves},
                {"failed_moves", r.failed},
                {"motion_checks", r.motionChecks},
                {"state_checks", r.stateChecks},
                {"seconds", r.seconds},
                {"checker", r.checker},
                {"coverage_percent", r.coverage < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(r.coverage)},
                {"picture", r.picture}};
    }

    nlohmann::ordered_json gridPart() {
        const std::string path = (fs::path(dataDirectory()) / "maps" / "room-32-32-4.map").string();
        const MovingAiMap map = MovingAiMap::load(path);
        const GridCell start{1, 1}, goal{30, 30};
        std::cout << "\n2. Grid: the thesis's agents on " << path << " (" << map.width() << " x " << map.height()
                  << "); they know only the grid's size.\n"
                  << "   find-goal: from " << start.x << "," << start.y << " to " << goal.x << "," << goal.y
                  << "; cover-goal: visit every cell reachable from " << start.x << "," << start.y << ".\n\n";
        char line[256];
        std::snprintf(line, sizeof line, "%-18s %-10s %-12s %8s %8s %9s %10s %10s\n", "algorithm", "problem", "result",
                      "moves", "failed", "marks", "seconds", "covered");
        std::cout << line << std::string(92, '-') << '\n';
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (GridAlgorithm a : gridAlgorithms()) {
            if (a == GridAlgorithm::DStarLite) continue;  // the thesis's agents only; D* Lite is `grid`'s baseline
            GridRunSpec spec;
            spec.algorithm = a;
            spec.start = start;
            spec.logMoves = true;  // the pictures draw the closed edges
            if (isFindGoal(a)) spec.goals = {goal};
            const GridRunReport r = runGrid(map, spec);
            const bool findGoal = isFindGoal(a);
            const SearchResult& res = r.result;
            const char* outcome = findGoal ? (res.reached ? "reached" : (res.unreachable ? "unreachable" : "failed"))
                                           : (res.covered == r.reachable ? "covered all" : "partial");
            const std::string covered = std::to_string(res.covered) + "/" + std::to_string(r.reachable);
            std::snprintf(line, sizeof line, "%-18s %-10s %-12s %8llu %8llu %9s %10.6f %10s\n", toString(a),
                          sensorplan::toString(problemKind(a)), outcome, static_cast<unsigned long long>(res.moves),
                          static_cast<unsigned long long>(res.failedMoves),
                          a == GridAlgorithm::CellClosing ? "-" : std::to_string(res.marks).c_str(), res.planSeconds,
                          covered.c_str());
            std::cout << line;
            const std::string picture = (fs::path(out_) / (std::string("grid-") + toString(a) + ".png")).string();
            viz::GridPictureOptions o;
            if (findGoal) o.goals = {map.grid().id(goal.x, goal.y)};
            o.title = std::string(toString(a)) + " on " + fs::path(path).filename().string();
            viz::drawGridExploration(map.grid(), res, o, picture);
            out.push_back({{"algorithm", toString(a)},
                           {"result", outcome},
                           {"moves", res.moves},
                           {"failed_moves", res.failedMoves},
                           {"marks", res.marks},
                           {"plan_seconds", res.planSeconds},
                           {"covered", res.covered},
                           {"reachable", r.reachable},
                           {"picture", picture}});
        }
        std::cout << "\nmoves = successful traversals (back-steps included); failed = moves into a wall; marks =\n"
                     "mark assignments (incremental marking); covered = distinct cells visited / cells reachable\n"
                     "(reachable: BFS on the true map, an oracle figure the agents never see).\n"
                     "pictures: "
                  << (fs::path(out_) / "grid-<algorithm>.png").string() << '\n';
        return out;
    }

    std::string scene_ = "2link-boxes";
    std::string out_ = "demo-output";
    double time_ = 5.0;
};

}  // namespace

std::unique_ptr<Command> makeDemoCommand() {
    return std::make_unique<DemoCommand>();
}

}  // namespace sensorplan::cli
