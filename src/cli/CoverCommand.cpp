/// @file `sensorplan cover`: cover-goal (cleaning) for an arm in a scene file (thesis ch. 4.5, 7.4.5).
#include <CLI/CLI.hpp>
#include <iostream>

#include "Command.h"
#include "OptionValue.h"
#include "Output.h"
#include "Progress.h"
#include "ProofBound.h"
#include "SceneRun.h"

namespace sensorplan::cli {

namespace {

/// `sensorplan cover --scene FILE [--planner OSP|PDFS|PDFS-FORGET|DStarLite] [--json]`: every task cell is a goal
/// group (sensed as `plan` senses); the arm visits cells until it has
/// proved no further cell reachable.
class CoverCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        sub_ = app.add_subcommand("cover", "Cover (clean) the reachable task cells of a scene file (ch. 4.5, 7.4.5)");
        options_.declare(*sub_, "OSP (default), PDFS, PDFS-FORGET or DStarLite; case does not matter");
        sub_->add_flag("--no-oracle", noOracle_, "Skip the reachability oracle (reachable_cells: null)");
        timeOption_ = sub_->add_option("--time", time_,
                                       "Time limit of the run, seconds (> 0, at most 1e6; default: none, the run "
                                       "ends when no further cell is reachable; stopped: true when it ends the run)");
        sub_->add_option("--prove-unreachable", prove_, kProveUnreachableHelp);
        sub_->footer(
            "Exit code 0 when the run ends; 2 for bad input (scene file, option or value).\n"
            "JSON fields: as `plan --json` (reached is null), plus covered_cells (distinct task cells the tool\n"
            "visited, start included), reachable_cells (ORACLE: cells reachable from the start by BFS on the\n"
            "true graph, every edge collision-checked -- the arm never knows this) and mapped_cells (cells\n"
            "that some graph vertex maps onto), unreachable_cells (mapped cells the finished run proved it cannot\n"
            "reach: mapped_cells - covered_cells - unproved_cells; null when stopped). unreachable is true when\n"
            "that count is above 0, as in grid's cover-* documents: the run covered every cell it could reach and\n"
            "proved the rest unreachable (the oracle's reachable_cells equals covered_cells then); it is not a\n"
            "failure. cleaning_moves: the moves made when the last new cell was covered; proving_moves: the moves\n"
            "after it (proving the cells left unreachable, or giving them up); prove_unreachable: \"all\" or the\n"
            "bound N (none: 0); unproved_cells: cells given up under that bound and not covered (0 with all).\n"
            "A one-line progress indicator (moves, failed moves, marks, cells, seconds) is drawn on stderr when\n"
            "stderr is a terminal (SENSORPLAN_PROGRESS=1 forces it, =0 turns it off).");
        return sub_;
    }

    int run() override {
        ArmRunSpec spec;
        spec.kind = ProblemKind::CoverGoal;
        spec.planner = parseScenePlanner(options_.planner, spec.kind);
        spec.marking = parseMarkingOption(options_.marking);
        spec.oracle = !noOracle_;
        spec.provingBudget = optionValue("--prove-unreachable", prove_, parseProveUnreachable(prove_));
        if (timeOption_->count() > 0) {
            checkedSeconds("--time", time_);
            spec.timeLimit = time_;
        }
        const Scene scene = options_.loadScene(spec);
        options_.prepareRun(scene, spec);
        ProgressLine progress("cover " + spec.planner.name(), scene.mappedCellCount());
        spec.progress = progress.counters();
        const ArmRunRecord record = runArm(scene, spec);  // the run: frame 3 from main (docs/ARCHITECTURE.md)
        progress.finish();
        return options_.print(scene, record);
    }

  private:
    CLI::App* sub_ = nullptr;
    CLI::Option* timeOption_ = nullptr;
    SceneRunOptions options_;
    bool noOracle_ = false;
    double time_ = 0.0;
    std::string prove_ = "all";
};

}  // namespace

std::unique_ptr<Command> makeCoverCommand() {
    return std::make_unique<CoverCommand>();
}

}  // namespace sensorplan::cli
