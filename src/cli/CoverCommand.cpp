/// @file `sensorplan cover`: cover-goal (cleaning) for an arm in a scene file (thesis ch. 4.5, 7.4.5).
#include <CLI/CLI.hpp>
#include <iostream>

#include "Command.h"
#include "SceneRun.h"

namespace sensorplan::cli {

namespace {

/// `sensorplan cover --scene FILE [--planner OSP|PDFS|PDFS-FORGET] [--json]`: every task cell is a goal
/// group (a CoverageGoal through OMPL, sensed as `plan` senses); the arm visits cells until it has
/// proved no further cell reachable.
class CoverCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        sub_ = app.add_subcommand("cover", "Cover (clean) the reachable task cells of a scene file (ch. 4.5, 7.4.5)");
        sub_->add_option("--scene", scene_, "Scene file (YAML, see environments/README.md) or a bundled scene name")
            ->required();
        sub_->add_option("--planner", planner_, "OSP (default), PDFS or PDFS-FORGET; case does not matter");
        sub_->add_option("--marking", marking_,
                         "incremental (ch. 6, default), scratch or focused (LPA*/D* Lite toward the agent)");
        sub_->add_flag("--no-oracle", noOracle_, "Skip the reachability oracle (reachable_cells: null)");
        sub_->add_flag("--json", json_, "Print one JSON document instead of the summary");
        sub_->add_option("--picture", picture_,
                         "Also draw the run to FILE.png or FILE.svg: task space and both IK sheets (2-link arms)");
        sub_->footer(
            "Exit code 0 when the run ends; 2 for bad input (scene file, option or value).\n"
            "JSON fields: as `plan --json` (reached is null), plus covered_cells (distinct task cells the tool\n"
            "visited, start included), reachable_cells (ORACLE: cells reachable from the start by BFS on the\n"
            "true graph, every edge collision-checked -- the arm never knows this) and mapped_cells (cells\n"
            "that some graph vertex maps onto).");
        return sub_;
    }

    int run() override {
        SceneRunSpec spec;
        spec.kind = ProblemKind::CoverGoal;
        spec.planner = parseScenePlanner(planner_, spec.kind);
        spec.marking = parseMarkingOption(marking_);
        spec.oracle = !noOracle_;
        const Scene scene = Scene::load(resolveScenePath(scene_));
        const SceneRunReport report = runScene(scene, spec);
        if (!picture_.empty()) drawScenePicture(scene, report, picture_);
        printSceneRun(std::cout, report, scene, json_);
        std::cout.flush();
        return std::cout ? 0 : 1;
    }

  private:
    CLI::App* sub_ = nullptr;
    std::string picture_;
    std::string scene_;
    std::string planner_ = "OSP";
    std::string marking_ = "incremental";
    bool noOracle_ = false;
    bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> makeCoverCommand() {
    return std::make_unique<CoverCommand>();
}

}  // namespace sensorplan::cli
