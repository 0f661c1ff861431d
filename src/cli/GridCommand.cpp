/// @file `sensorplan grid`: one sensor-based run on a Moving AI grid map.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>

#include "Command.h"
#include "GridReport.h"
#include "MemoryBudget.h"
#include "OptionValue.h"
#include "Output.h"
#include "Progress.h"
#include "ProofBound.h"
#include "Viewer.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/eval/Report.h"
#include "sensorplan/search/MarkingKind.h"
#include "sensorplan/viz/GridPicture.h"

namespace sensorplan::cli {

namespace {

/// `sensorplan grid --map FILE --algorithm A --start X,Y [--goal X,Y]... [--json] [--log-moves]`.
/// The agent knows only the grid's size; every move it tries is checked against the map file
/// (a GridSensor), as the thesis's ch. 7 grid experiments do.
class GridCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        std::string algorithms;
        for (GridAlgorithm a : gridAlgorithms())
            algorithms += std::string("  ") + toString(a) + std::string(20 - std::string(toString(a)).size(), ' ') +
                          describe(a) + "\n";
        sub_ = app.add_subcommand("grid", "Sensor-based search or coverage on a Moving AI grid map (.map file)");
        sub_->add_option("--map", map_, "Moving AI map file ('.', 'G', 'S' passable, anything else blocked)")
            ->required();
        sub_->add_option("--algorithm", algorithm_,
                         "One of: osp pdfs dfs cover-osp cover-pdfs cover-pdfs-forget "
                         "cell-closing dstar-lite (see below)")
            ->required();
        sub_->add_option("--start", start_, "Start cell X,Y (x = column, y = row, both from 0)")->required();
        goalOption_ = sub_->add_option("--goal", goals_,
                                       "Goal cell X,Y; repeat for a goal set (reaching any one ends the run). "
                                       "Required by osp, pdfs, dfs; refused by the coverage algorithms");
        markingOption_ = sub_->add_option("--marking", marking_,
                                          std::string("How marks are kept: ") + markingKindNames() + " (default " +
                                              toString(kDefaultMarking) +
                                              ": focused LPA*/D* Lite toward the agent until its heuristic stops "
                                              "pruning, then the ch. 6 incremental wavefront; scratch: a full BFS "
                                              "after every change; every marking makes the same moves); not for "
                                              "cell-closing or dstar-lite");
        preferenceOption_ = sub_->add_option("--preference", preference_,
                                             "cell-closing tie-break: r-f-l-b (default), n-s-w-e or random");
        seedOption_ =
            sub_->add_option("--seed", seed_, "Seed of --preference random: an integer 0..2^64-1 (default 1)");
        timeOption_ = sub_->add_option("--time", time_,
                                       "Time limit of the run, seconds (> 0, at most 1e6; default: none, the run ends "
                                       "at the goal, with a proof, or when coverage is done; stopped: true when it "
                                       "ends the run)");
        proveOption_ =
            sub_->add_option("--prove-unreachable", prove_,
                             std::string(kProveUnreachableHelp) + "; cover-osp, cover-pdfs and cover-pdfs-forget only");
        sub_->add_flag("--json", json_, "Print one JSON document instead of the summary");
        sub_->add_flag("--log-moves", logMoves_, "Also list every attempted move (JSON: \"attempts\")");
        sub_->add_option("--picture", picture_,
                         "Also draw the exploration (grid, obstacles, closed edges found, path, visit counts, start, "
                         "goal) to FILE.png or FILE.svg")
            ->check(nonEmptyPath());
        sub_->add_option("--viewer", viewer_,
                         "Also write FILE.html (after the result is printed): one self-contained page that plays the "
                         "run back, one frame per trajectory entry (blocked cells, the agent, cells visited, failed "
                         "moves; hover a cell for its coordinates and visits)")
            ->check(nonEmptyPath());
        addMemoryOption(*sub_, memory_);
        sub_->footer(
            "Algorithms:\n" + algorithms +
            "\nJSON fields: algorithm, map, width, height, start [x,y], goals [[x,y]...], problem, marking, reached\n"
            "(find-goal; null for coverage), unreachable (the algorithm proved no further goal reachable), stopped,\n"
            "goals_reached, covered (distinct cells visited, start included), reachable (ORACLE figure: cells\n"
            "reachable from the start by BFS on the true map, which the agent never sees), moves (successful\n"
            "traversals), failed_moves, marks, plan_seconds (computation only), trajectory [[x,y]...] (every cell\n"
            "occupied, start first), attempts [{from,to,ok}...] (with --log-moves); cell-closing adds preference,\n"
            "seed, closed_cells, unreachable_cells, unexplored_doors, stop (doors-exhausted, no-candidate, trapped);\n"
            "dstar-lite adds expansions (vertices expanded), its marks are the g and rhs values it wrote and its\n"
            "marking is none; the coverage algorithms add cleaning_moves (the moves made when the last new cell was\n"
            "visited) and proving_moves (the moves after it), and the cover-* agents prove_unreachable (\"all\" or\n"
            "the bound N, none: 0) and unproved_cells (cells given up under the bound and never visited).\n"
            "A one-line progress indicator (moves, failed moves, marks, cells, seconds) is drawn on stderr when\n"
            "stderr is a terminal (SENSORPLAN_PROGRESS=1 forces it, =0 turns it off).\n"
            "Errors (bad map, option or value) go to stderr with exit code 2.");
        return sub_;
    }

    int run() override {
        GridRunSpec spec;
        const std::optional<GridAlgorithm> algorithm = gridAlgorithmNamed(algorithm_);
        if (!algorithm)
            throw InputError("--algorithm \"" + algorithm_ + "\": unknown algorithm; expected one of " +
                             gridAlgorithmNames());
        spec.algorithm = *algorithm;
        spec.start = parseCell(start_, "--start");
        for (const std::string& g : goals_) spec.goals.push_back(parseCell(g, "--goal"));
        const bool cellClosing = spec.algorithm == GridAlgorithm::CellClosing;
        if (markingOption_->count() > 0) {
            if (cellClosing)
                throw InputError("--marking " + marking_ + ": cell-closing keeps no marks; drop --marking");
            if (spec.algorithm == GridAlgorithm::DStarLite)
                throw InputError("--marking " + marking_ +
                                 ": dstar-lite keeps its own g and rhs values, not marks; drop --marking");
            spec.marking = optionValue("--marking", marking_, parseMarkingKind(marking_));
        }
        if (preferenceOption_->count() > 0) {
            if (!cellClosing)
                throw InputError("--preference " + preference_ + ": only cell-closing takes a preference, not " +
                                 algorithm_);
            spec.preference = optionValue("--preference", preference_, parsePreference(preference_));
        }
        if (seedOption_->count() > 0 && !(cellClosing && spec.preference == Preference::Random))
            throw InputError("--seed " + seed_ + ": only --algorithm cell-closing --preference random takes a seed");
        if (seedOption_->count() > 0) spec.seed = optionValue("--seed", seed_, eval::parseSeed(seed_));
        // The picture draws the closed edges found, the viewer the failed moves.
        spec.logMoves = logMoves_ || !picture_.empty() || !viewer_.empty();
        if (timeOption_->count() > 0) spec.timeLimit = checkedSeconds("--time", time_);
        if (proveOption_->count() > 0)
            spec.provingBudget = optionValue("--prove-unreachable", prove_, parseProveUnreachable(prove_));
        if (!picture_.empty()) {
            const std::string ext = picture_.size() > 4 ? picture_.substr(picture_.size() - 4) : "";
            if (ext != ".png" && ext != ".svg")
                throw InputError("--picture " + picture_ + ": the file name must end in .png or .svg");
        }
        if (!viewer_.empty()) checkViewerPath(viewer_);

        const MovingAiMap map = MovingAiMap::load(map_);
        const std::uint64_t cells = map.grid().idBound();
        requireWithinMemory(algorithm_ + " on " + map_ + " (" + std::to_string(cells) + " cells)",
                            estimateGridRunBytes(spec.algorithm, cells, json_, spec.logMoves, logMoves_), memory_);
        // Cell closing counts no goals: its line shows no cells.
        ProgressLine progress("grid " + algorithm_,
                              isFindGoal(spec.algorithm) || cellClosing ? 0 : passableCells(map.grid()));
        spec.progress = progress.counters();
        GridRunReport report = runGrid(map, spec);
        progress.finish();
        report.spec.progress = nullptr;  // the counters end with the line
        if (!picture_.empty()) {
            viz::GridPictureOptions o;
            for (const GridCell& g : spec.goals) o.goals.push_back(map.grid().id(g.x, g.y));
            o.title = algorithm_ + " on " + map_;
            viz::drawGridExploration(map.grid(), report.result, o, picture_);
        }
        report.spec.logMoves = logMoves_;  // the attempts are printed only when asked for
        if (json_) {
            writeJson(std::cout, report, map);
            std::cout << '\n';
        } else {
            printSummary(std::cout, report, map);
        }
        std::cout.flush();
        // The result first: a viewer that cannot be written must not lose it.
        if (!viewer_.empty()) writeViewer(viewer_, gridViewerData(report, map, algorithm_ + " on " + map_));
        return std::cout ? 0 : 1;
    }

  private:
    /// The cells a coverage covers at most: the map's passable ones.
    static std::uint64_t passableCells(const GridGraph& grid) {
        std::uint64_t count = 0;
        for (VertexId v = 0; v < grid.idBound(); ++v) count += grid.blocked(v) ? 0 : 1;
        return count;
    }

    CLI::App* sub_ = nullptr;
    CLI::Option* timeOption_ = nullptr;
    double time_ = 0.0;
    CLI::Option* goalOption_ = nullptr;
    CLI::Option* markingOption_ = nullptr;
    CLI::Option* preferenceOption_ = nullptr;
    CLI::Option* seedOption_ = nullptr;
    CLI::Option* proveOption_ = nullptr;
    std::string prove_ = "all";
    std::string map_;
    std::string picture_;
    std::string viewer_;
    std::string algorithm_;
    std::string start_;
    std::vector<std::string> goals_;
    std::string marking_ = toString(kDefaultMarking);
    std::string preference_ = "r-f-l-b";
    std::string seed_ = "1";
    bool json_ = false;
    bool logMoves_ = false;
    std::uint64_t memory_ = 0;
};

}  // namespace

std::unique_ptr<Command> makeGridCommand() {
    return std::make_unique<GridCommand>();
}

}  // namespace sensorplan::cli
