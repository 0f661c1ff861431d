/// @file `sensorplan plan`: find-goal for an arm in a scene file (thesis ch. 4.5, 5).
#include <CLI/CLI.hpp>
#include <iostream>

#include <ompl/base/MotionValidator.h>
#include <ompl/util/Console.h>
#include <nlohmann/json.hpp>

#include "Command.h"
#include "SceneRun.h"
#include "sensorplan/Error.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/SceneSetup.h"

namespace sensorplan::cli {

namespace {

/// `sensorplan plan --scene FILE [--planner OSP|PDFS|DFS] [--marking incremental|scratch] [--json]`.
/// The arm knows its own kinematics and the task grid, not the obstacles: every motion it tries is
/// checked against the scene's meshes (ArmSensor), and it stops at the goal or when it has proved the
/// goal unreachable.
class PlanCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        sub_ = app.add_subcommand("plan", "Find-goal for an arm in a scene file (the thesis's agents, ch. 5)");
        sub_->add_option("--scene", scene_, "Scene file (YAML, see environments/README.md) or a bundled scene name")
            ->required();
        sub_->add_option("--planner", planner_,
                         "OSP (default), PDFS or DFS, or one of OMPL's RRT, RRTConnect, PRM, LazyPRM, RRTstar, EST, "
                         "KPIECE1; case does not matter");
        sub_->add_option("--time", time_, "Time limit of OMPL's planners, seconds (> 0)")->default_val(10.0);
        sub_->add_option("--marking", marking_, "incremental (ch. 6, default) or scratch");
        sub_->add_flag("--json", json_, "Print one JSON document instead of the summary");
        sub_->add_option("--picture", picture_,
                         "Also draw the run to FILE.png or FILE.svg: task space and both IK sheets (2-link arms)");
        sub_->footer(
            "The goal is the scene's goal: every arm solution of its task cell is a goal vertex (one goal group).\n"
            "Exit code 0 when the run ends, whether the goal was reached (reached: true) or proved unreachable\n"
            "(unreachable: true, also exit 0); 2 for bad input (scene file, option or value), with the message\n"
            "on stderr.\n"
            "JSON fields: scene, name, planner, problem, marking, arm, graph, vertices, start_vertex, reached,\n"
            "unreachable, stopped, goals_reached, moves (successful traversals), failed_moves (contacts),\n"
            "marks, state_checks (configurations collision-checked), motion_checks (motions tried),\n"
            "plan_seconds (computation only), wall_seconds (with sensing), visited_vertices, trajectory\n"
            "(joint vectors of every vertex occupied, start first).\n"
            "OMPL's planners (same scene, same FCL world through an ArmValidityChecker) print: scene, name,\n"
            "planner, problem, reached (exact solution), approximate, unreachable (always false: a sampling\n"
            "planner cannot prove it), stopped (time limit), state_checks, motion_checks, plan_seconds,\n"
            "path_length, trajectory (the path's states).");
        return sub_;
    }

    int run() override {
        if (!isSensorBasedPlanner(planner_)) {
            if (isOmplPlanner(planner_)) return runOmpl();
            std::string known;
            for (const auto& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
            throw InputError("--planner \"" + planner_ + "\": unknown planner for plan; accepted: " + known +
                             " (case does not matter)");
        }
        SceneRunSpec spec;
        spec.kind = ProblemKind::FindGoal;
        spec.planner = parseScenePlanner(planner_, spec.kind);
        try {
            spec.marking = parseMarkingKind(marking_);
        } catch (const std::invalid_argument& e) {
            throw InputError("--marking \"" + marking_ + "\": " + e.what());
        }
        const Scene scene = Scene::load(resolveScenePath(scene_));
        if (!scene.hasGoal())
            throw InputError(scene.path() + ": the scene has no goal; plan needs one (cover does not)");
        spec.logAttempts = !picture_.empty();
        const SceneRunReport report = runScene(scene, spec);
        if (!picture_.empty()) drawScenePicture(scene, report, picture_);
        if (json_)
            std::cout << toJson(report, scene).dump() << '\n';
        else
            printSummary(std::cout, report, scene);
        std::cout.flush();
        return std::cout ? 0 : 1;
    }

  private:
    static bool isOmplPlanner(const std::string& name) {
        for (const auto& n : plannerNames())
            if (lower(n) == lower(name)) return true;
        return false;
    }
    static std::string lower(std::string s) {
        for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return s;
    }

    /// One of OMPL's planners on the scene: plans (the arm would then execute the path).
    int runOmpl() {
        if (!(time_ > 0)) throw InputError("--time " + std::to_string(time_) + ": must be positive seconds");
        const Scene scene = Scene::load(resolveScenePath(scene_));
        if (!scene.hasGoal())
            throw InputError(scene.path() + ": the scene has no goal; plan needs one (cover does not)");
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        OmplScene problem = makeOmplScene(scene);
        auto planner = makePlanner(planner_, problem, scene);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        const auto status = problem.setup->solve(time_);
        const bool exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
        const bool approximate = status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
        const auto& mv = problem.setup->getSpaceInformation()->getMotionValidator();
        nlohmann::ordered_json j;
        j["scene"] = scene.path();
        j["name"] = scene.name();
        j["planner"] = planner->getName();
        j["problem"] = "find-goal";
        j["reached"] = exact;
        j["approximate"] = approximate;
        j["unreachable"] = false;
        j["stopped"] = !exact;
        j["state_checks"] = problem.checker->stateChecks();
        j["motion_checks"] = mv->getValidMotionCount() + mv->getInvalidMotionCount();
        j["plan_seconds"] = problem.setup->getLastPlanComputationTime();
        nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
        double length = 0;
        if (exact || approximate) {
            auto& path = problem.setup->getSolutionPath();
            length = path.length();
            const JointSpaceMapping mapping(problem.setup->getStateSpace());
            for (const auto* state : path.getStates()) {
                const Eigen::VectorXd q = mapping.toVector(state);
                trajectory.push_back(std::vector<double>(q.data(), q.data() + q.size()));
            }
        }
        j["path_length"] = length;
        j["trajectory"] = trajectory;
        if (json_) {
            std::cout << j.dump() << '\n';
        } else {
            std::cout << "scene " << scene.name() << " (" << scene.path() << "): " << planner->getName()
                      << (exact         ? " reached the goal"
                          : approximate ? " found only an approximate path"
                                        : " found no path")
                      << " in " << j["plan_seconds"].get<double>() << " s\n"
                      << "state checks " << j["state_checks"] << ", motion checks " << j["motion_checks"]
                      << ", path length " << length << "\n";
        }
        std::cout.flush();
        return std::cout ? 0 : 1;
    }

    double time_ = 10.0;
    CLI::App* sub_ = nullptr;
    std::string picture_;
    std::string scene_;
    std::string planner_ = "OSP";
    std::string marking_ = "incremental";
    bool json_ = false;
};

}  // namespace

std::unique_ptr<Command> makePlanCommand() {
    return std::make_unique<PlanCommand>();
}

}  // namespace sensorplan::cli
