/// @file `sensorplan demo`: the main job. Until the arm scenes exist it compares the thesis's
/// agents side by side on the bundled room map.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "Command.h"
#include "DataPath.h"
#include "GridRun.h"

namespace sensorplan::cli {

namespace {

/// Runs OSP, P-DFS and DFS from a fixed start to a fixed goal on environments/maps/room-32-32-4.map,
/// then one coverage run of each coverage algorithm from the same start, and prints one table.
class DemoCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        CLI::App* sub = app.add_subcommand(
            "demo", "The main job: OSP, P-DFS and DFS side by side on the bundled room map (find-goal and coverage)");
        sub->footer(
            "The map is environments/maps/room-32-32-4.map; environments/ is found next to the executable\n"
            "(../../environments), or where SENSORPLAN_DATA points.");
        return sub;
    }

    int run() override {
        const std::string path = (std::filesystem::path(dataDirectory()) / "maps" / "room-32-32-4.map").string();
        const MovingAiMap map = MovingAiMap::load(path);
        const Cell start{1, 1}, goal{30, 30};

        std::vector<GridRunReport> reports;
        for (GridAlgorithm a : gridAlgorithms()) {
            GridRunSpec spec;
            spec.algorithm = a;
            spec.start = start;
            if (isFindGoal(a)) spec.goals = {goal};
            reports.push_back(runGrid(map, spec));
        }

        std::cout << "sensorplan demo: sensor-based search on " << path << " (" << map.width() << " x " << map.height()
                  << ")\n"
                  << "The agents know only the grid's size and learn walls by trying moves.\n"
                  << "find-goal: from " << start.x << "," << start.y << " to " << goal.x << "," << goal.y
                  << "; cover-goal: visit every cell reachable from " << start.x << "," << start.y << ".\n\n";
        char line[256];
        std::snprintf(line, sizeof line, "%-18s %-10s %-12s %8s %8s %9s %10s %10s\n", "algorithm", "problem", "result",
                      "moves", "failed", "marks", "seconds", "covered");
        std::cout << line << std::string(92, '-') << '\n';
        for (const GridRunReport& r : reports) {
            const bool findGoal = isFindGoal(r.spec.algorithm);
            const CellClosingResult& res = r.result;
            const char* outcome = findGoal ? (res.reached ? "reached" : (res.unreachable ? "unreachable" : "failed"))
                                           : (res.covered == r.reachable ? "covered all" : "partial");
            const std::string covered = std::to_string(res.covered) + "/" + std::to_string(r.reachable);
            std::snprintf(line, sizeof line, "%-18s %-10s %-12s %8llu %8llu %9s %10.6f %10s\n",
                          toString(r.spec.algorithm), findGoal ? "find-goal" : "cover-goal", outcome,
                          static_cast<unsigned long long>(res.moves), static_cast<unsigned long long>(res.failedMoves),
                          r.spec.algorithm == GridAlgorithm::CellClosing ? "-" : std::to_string(res.marks).c_str(),
                          res.planSeconds, covered.c_str());
            std::cout << line;
        }
        std::cout << "\nmoves = successful traversals (back-steps included); failed = moves into a wall; marks =\n"
                     "mark assignments (incremental marking); covered = distinct cells visited / cells reachable\n"
                     "(reachable: BFS on the true map, an oracle figure the agents never see).\n";
        return std::cout ? 0 : 1;
    }
};

}  // namespace

std::unique_ptr<Command> makeDemoCommand() {
    return std::make_unique<DemoCommand>();
}

}  // namespace sensorplan::cli
