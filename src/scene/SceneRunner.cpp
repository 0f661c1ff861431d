#include "sensorplan/scene/SceneRunner.h"

#include <chrono>
#include <cstdio>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "sensorplan/core/Error.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SensorBasedPlanner.h"
#include "sensorplan/scene/SceneOracle.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

const char* problemName(ProblemKind kind) {
    return kind == ProblemKind::FindGoal ? "find-goal" : "cover-goal";
}

/// The registry's spelling of @p name. @throws InputError when no entry of that name accepts @p kind.
std::string registryName(const std::string& name, ProblemKind kind) {
    if (const PlannerEntry* e = findPlanner(name); e && e->accepts(kind)) return e->name;
    throw InputError("planner \"" + name + "\": unknown planner for " + problemName(kind) +
                     "; accepted: " + plannerNameList(kind) + " (case does not matter)");
}

/// How @p problem senses, read off its SpaceInformation (after setup()).
std::string describeChecker(const OmplScene& problem, const Scene& scene) {
    const auto si = problem.setup->getSpaceInformation();
    const ob::StateValidityChecker* svc = si->getStateValidityChecker().get();
    const ob::MotionValidator* mv = si->getMotionValidator().get();
    const std::string states = svc == problem.checker.get() ? "ArmValidityChecker" : "another state validity checker";
    const std::string motions = dynamic_cast<const ob::DiscreteMotionValidator*>(mv) != nullptr
                                    ? "OMPL's DiscreteMotionValidator"
                                    : "another motion validator";
    char b[256];
    std::snprintf(b, sizeof b, "%s through %s, a state every %.4g (scene resolution %.4g)", states.c_str(),
                  motions.c_str(), si->getStateSpace()->getLongestValidSegmentLength(), scene.resolution());
    return b;
}

/// Distinct task cells of the vertices in @p trajectory.
std::uint64_t distinctCells(const Scene& scene, const std::vector<VertexId>& trajectory) {
    std::uint64_t count = 0;
    std::vector<bool> seen(scene.taskGrid().cellCount(), false);
    for (VertexId v : trajectory)
        if (const std::optional<std::size_t> c = scene.cell(v); c && !seen[*c]) {
            seen[*c] = true;
            ++count;
        }
    return count;
}

/// The sensor-based planner's run, read into @p report after its solve().
void readSensorBasedRun(const SensorBasedPlanner& planner, const Scene& scene, SceneRunReport& report) {
    if (report.status == ob::PlannerStatus::INVALID_START)
        throw InputError(scene.path() + ": " + report.spec.planner +
                         " cannot start: the start configuration is in collision or cannot reach a graph vertex");
    report.goalRefused = report.status == ob::PlannerStatus::INVALID_GOAL;
    report.result = planner.lastResult();
    // Refused before moving: the arm stayed where it was, and the trajectory says so.
    if (report.goalRefused && report.result.trajectory.empty()) report.result.trajectory = {scene.startVertex()};
    report.motionChecks = planner.motionChecks();
    report.planSeconds = report.result.planSeconds;
    report.coveredCells = distinctCells(scene, report.result.trajectory);
}

/// One of OMPL's planners' run, read into @p report after its solve().
void readOmplRun(const og::SimpleSetup& setup, SceneRunReport& report) {
    const ob::MotionValidatorPtr& mv = setup.getSpaceInformation()->getMotionValidator();
    report.motionChecks = mv->getValidMotionCount() + mv->getInvalidMotionCount();
    report.invalidMotions = mv->getInvalidMotionCount();
    report.planSeconds = report.wallSeconds;
    report.exact = report.status == ob::PlannerStatus::EXACT_SOLUTION;
    report.approximate = report.status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    if (const ob::PathPtr solution = setup.getProblemDefinition()->getSolutionPath()) {
        auto& path = static_cast<og::PathGeometric&>(*solution);  // getStates() is non-const in OMPL 1.5
        report.pathLength = path.length();
        const JointSpaceMapping mapping(setup.getStateSpace());
        for (const ob::State* state : path.getStates()) report.path.push_back(mapping.toVector(state));
    }
}

std::vector<double> values(const Eigen::VectorXd& q) {
    return std::vector<double>(q.data(), q.data() + q.size());
}

nlohmann::ordered_json trajectoryJson(const std::vector<Eigen::VectorXd>& states) {
    nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
    for (const Eigen::VectorXd& q : states) trajectory.push_back(values(q));
    return trajectory;
}

/// The fields before the trajectory that every arm run's document ends with: which joint each
/// trajectory column is, and where the arm really started.
void addJointFields(nlohmann::ordered_json& j, const Scene& scene) {
    j["joint_names"] = scene.jointNames();
    j["start_configuration"] = values(scene.start());
}

}  // namespace

SceneRunReport runScene(const OmplScene& problem, const Scene& scene, const SceneRunSpec& spec) {
    SceneRunReport report;
    report.spec = spec;
    report.spec.planner = registryName(spec.planner, spec.kind);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    const ob::PlannerPtr planner = makePlanner(report.spec.planner, problem, scene);
    const auto sensorBased = std::dynamic_pointer_cast<SensorBasedPlanner>(planner);
    report.sensorBased = sensorBased != nullptr;
    if (sensorBased) sensorBased->setMarking(toString(spec.marking));
    if (!sensorBased && !(spec.timeLimit > 0))  // a sampling planner never ends by itself
        throw InputError(report.spec.planner + " needs a time limit (a sampling planner never ends by itself)");

    og::SimpleSetup& setup = *problem.setup;
    setup.setPlanner(planner);
    setup.setup();
    setup.getProblemDefinition()->clearSolutionPaths();
    report.checker = describeChecker(problem, scene);
    setup.getSpaceInformation()->getMotionValidator()->resetMotionCounter();
    const ob::PlannerTerminationCondition ptc = spec.timeLimit > 0
                                                    ? ob::timedPlannerTerminationCondition(spec.timeLimit)
                                                    : ob::plannerNonTerminatingCondition();
    // Counted exactly as `benchmark`'s CheckCountingPlanner counts: the solve() alone.
    problem.checker->resetStateChecks();
    const auto t0 = std::chrono::steady_clock::now();
    report.status = planner->solve(ptc);
    report.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.stateChecks = problem.checker->stateChecks();

    if (sensorBased) {
        readSensorBasedRun(*sensorBased, scene, report);
    } else {
        readOmplRun(setup, report);
        report.seed = ompl::RNG::getSeed();
    }
    if (spec.oracle) report.reachableCells = reachableCells(scene);
    return report;
}

SceneRunReport runScene(const Scene& scene, const SceneRunSpec& spec) {
    const OmplScene problem = makeOmplScene(scene, spec.kind);
    return runScene(problem, scene, spec);
}

nlohmann::ordered_json toJson(const SceneRunReport& report, const Scene& scene) {
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    const SearchResult& r = report.result;
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["planner"] = report.spec.planner;
    j["problem"] = problemName(report.spec.kind);
    j["marking"] = toString(report.spec.marking);
    j["arm"] = toString(scene.armType());
    j["graph"] = toString(scene.graphType());
    j["vertices"] = scene.vertexCount();
    // The vertex the run started from: the planner connects the start state to a nearest vertex,
    // which on a tie (a start midway between lattice values) may not be scene.startVertex().
    j["start_vertex"] = r.trajectory.empty() ? scene.startVertex() : r.trajectory.front();
    if (find)
        j["reached"] = r.reached;
    else
        j["reached"] = nullptr;
    j["unreachable"] = r.unreachable;  // the planner proves it (goal states all in collision, or by searching)
    j["stopped"] = r.stopped;
    j["goals_reached"] = r.goalsReached;
    j["moves"] = r.moves;
    j["failed_moves"] = r.failedMoves;
    j["marks"] = r.marks;
    j["state_checks"] = report.stateChecks;
    j["motion_checks"] = report.motionChecks;
    j["plan_seconds"] = r.planSeconds;
    j["wall_seconds"] = report.wallSeconds;
    j["visited_vertices"] = r.covered;
    if (!find) {
        j["covered_cells"] = report.coveredCells;
        if (report.reachableCells)
            j["reachable_cells"] = *report.reachableCells;
        else
            j["reachable_cells"] = nullptr;
        j["mapped_cells"] = scene.mappedCellCount();
        // `unreachable` (as in grid's cover-* documents): the run ended having proved that the goal
        // groups left, i.e. the mapped cells it did not cover, cannot be reached. This is how many.
        if (r.stopped)
            j["unreachable_cells"] = nullptr;
        else
            j["unreachable_cells"] = scene.mappedCellCount() - report.coveredCells;
    }
    addJointFields(j, scene);
    std::vector<Eigen::VectorXd> states;
    states.reserve(r.trajectory.size());
    for (VertexId v : r.trajectory) states.push_back(scene.configuration(v));
    j["trajectory"] = trajectoryJson(states);
    return j;
}

nlohmann::ordered_json toOmplJson(const SceneRunReport& report, const Scene& scene) {
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["planner"] = report.spec.planner;
    j["problem"] = problemName(report.spec.kind);
    j["reached"] = report.exact;
    j["approximate"] = report.approximate;
    j["unreachable"] = false;
    j["stopped"] = !report.exact;
    j["seed"] = report.seed;
    j["state_checks"] = report.stateChecks;
    j["motion_checks"] = report.motionChecks;
    j["plan_seconds"] = report.planSeconds;
    j["path_length"] = report.pathLength;
    addJointFields(j, scene);
    j["trajectory"] = trajectoryJson(report.path);
    return j;
}

}  // namespace sensorplan
