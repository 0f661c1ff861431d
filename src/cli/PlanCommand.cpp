/// @file `sensorplan plan`: find-goal for an arm in a scene file (thesis ch. 4.5, 5).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>

#include "Command.h"
#include "Output.h"
#include "Progress.h"
#include "SceneRun.h"
#include "sensorplan/core/Error.h"

namespace sensorplan::cli {

namespace {

/// `sensorplan plan --scene FILE [--planner OSP|PDFS|DFS] [--marking incremental|scratch|focused] [--json]`.
/// The arm knows its own kinematics and the task grid, not the obstacles: every motion it tries is
/// checked against the scene's meshes by CollisionWorld::motionFree at the scene's resolution (the
/// check OMPL's planners and `benchmark` make through ArmMotionValidator), and it stops at the goal
/// or when it has proved the goal unreachable. OMPL's planners run on the same scene (runArm).
class PlanCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        sub_ = app.add_subcommand("plan", "Find-goal for an arm in a scene file (the thesis's agents, ch. 5)");
        options_.declare(*sub_,
                         "OSP (default), PDFS, DFS or DStarLite (D* Lite, OSP's baseline), or one of OMPL's RRT, "
                         "RRTConnect, PRM, LazyPRM, RRTstar, EST, "
                         "KPIECE1; case does not matter");
        timeOption_ = sub_->add_option("--time", time_,
                                       "Time limit, seconds (> 0, at most 1e6): OMPL's planners 10 unless given; "
                                       "OSP, PDFS, DFS and DStarLite run until they reach the goal or prove it "
                                       "unreachable unless given (stopped: true when it ends the run)")
                          ->default_val(10.0);
        seedOption_ = declareSeedOption(*sub_, seed_);
        sub_->footer(
            "The goal is the scene's goal: every arm solution of its task cell is a goal vertex (one goal group).\n"
            "Exit code 0 when the run ends, whether the goal was reached (reached: true) or proved unreachable\n"
            "(unreachable: true, also exit 0); 2 for bad input (scene file, option or value), with the message\n"
            "on stderr.\n"
            "JSON fields: scene, name, planner, problem, marking, arm, graph, vertices, start_vertex, reached,\n"
            "unreachable, stopped, goals_reached, moves (successful traversals), failed_moves (contacts),\n"
            "marks, state_checks (configurations the scene's FCL world checked during the run: each goal\n"
            "vertex once, then the states of every motion tried), motion_checks (edges tried, each one\n"
            "CollisionWorld::motionFree at the scene's resolution, the check OMPL's planners make too),\n"
            "plan_seconds (computation only), wall_seconds (with sensing), visited_vertices, joint_names (one\n"
            "per trajectory column), start_configuration (the scene's start as written: the arm moves from it\n"
            "to the start vertex by a checked straight motion), trajectory (joint vectors of every vertex\n"
            "occupied, start vertex first, moves + 1 of them).\n"
            "OMPL's planners (same scene, same FCL world and motion check) print: scene, name,\n"
            "planner, problem, reached (exact solution), approximate, unreachable (always false: a sampling\n"
            "planner cannot prove it), stopped (time limit), seed (of OMPL's random numbers: --seed, or the one\n"
            "drawn afresh when none is given; passing it as --seed repeats the run), state_checks, motion_checks,\n"
            "plan_seconds, path_length, joint_names, start_configuration, trajectory (the path's states,\n"
            "start_configuration first).\n"
            "--seed: without it each run draws a fresh seed (std::random_device), so sampling planners differ from\n"
            "run to run. With\n"
            "it, planners that stop at their first solution (RRT, RRTConnect, EST, KPIECE1, LazyPRM) repeat\n"
            "exactly; RRTstar (runs until --time) and PRM (grows its roadmap in a second thread) still depend\n"
            "on timing. OSP, PDFS, DFS and DStarLite draw no random numbers: every run is the same.\n"
            "OSP, PDFS, DFS and DStarLite draw a one-line progress indicator (moves, failed moves, marks, seconds)\n"
            "on stderr when stderr is a terminal (SENSORPLAN_PROGRESS=1 forces it, =0 turns it off).");
        return sub_;
    }

    int run() override {
        seedOmpl(seedOption_, seed_);  // before anything of OMPL's exists
        ArmRunSpec spec;
        spec.kind = ProblemKind::FindGoal;
        spec.planner = parseScenePlanner(options_.planner, spec.kind);
        // The value is checked whenever it is given, whichever planner runs.
        checkedSeconds("--time", time_);
        if (spec.planner.sensorBased()) {
            spec.marking = parseMarkingOption(options_.marking);
            if (timeOption_->count() > 0) spec.timeLimit = time_;
        } else {
            spec.timeLimit = time_;
        }
        const Scene scene = options_.loadScene(spec);
        options_.prepareRun(scene, spec);
        ProgressLine progress("plan " + spec.planner.name(), 0, spec.planner.sensorBased());
        spec.progress = progress.counters();
        const ArmRunRecord record = runArm(scene, spec);  // the run: frame 3 from main (docs/ARCHITECTURE.md)
        progress.finish();
        return options_.print(scene, record);
    }

  private:
    CLI::App* sub_ = nullptr;
    CLI::Option* timeOption_ = nullptr;
    SceneRunOptions options_;
    double time_ = 10.0;
    CLI::Option* seedOption_ = nullptr;
    std::uint32_t seed_ = 0;
};

}  // namespace

std::unique_ptr<Command> makePlanCommand() {
    return std::make_unique<PlanCommand>();
}

}  // namespace sensorplan::cli
