#include "sensorplan/runs/ArmRun.h"

#include <chrono>
#include <cstdio>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/ResidentMemory.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/planners/ArmMotionValidator.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SceneSetup.h"
#include "sensorplan/scene/ArmSensor.h"
#include "sensorplan/scene/Scene.h"
#include "sensorplan/scene/SceneOracle.h"

namespace sensorplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

/// How every arm run senses: the one definition of a free motion at the scene's resolution.
std::string sensingText(const Scene& scene) {
    char b[256];
    std::snprintf(b, sizeof b, "CollisionWorld::motionFree, no joint moving more than %.4g between checked states",
                  scene.resolution());
    return b;
}

/// Adds the distinct task cells of @p vertices not yet in @p seen to it. @return how many.
std::uint64_t addCells(const Scene& scene, const std::vector<VertexId>& vertices, std::vector<bool>& seen) {
    std::uint64_t count = 0;
    for (VertexId v : vertices)
        if (const std::optional<std::size_t> c = scene.cell(v); c && !seen[*c]) {
            seen[*c] = true;
            ++count;
        }
    return count;
}

/// The agent's problem: every task cell (cover-goal), or the goal vertices that are free. A goal
/// vertex in collision can never be reached, so such goals are dropped before the agent starts;
/// when none is free the goal is proved unreachable without a move (nothing, and @p record says so).
std::optional<Problem> agentProblem(const Scene& scene, ArmRunRecord& record) {
    if (record.spec.kind == ProblemKind::CoverGoal) return scene.coverGoalProblem();
    std::vector<VertexId> free;
    for (VertexId v : scene.goalVertices())
        if (scene.world().stateValid(scene.configuration(v))) free.push_back(v);
    if (free.empty()) {
        record.goalRefused = true;
        record.result.unreachable = true;
        record.result.trajectory = {scene.startVertex()};
        return std::nullopt;
    }
    GoalSet goals;
    goals.addGroup(free);
    return Problem::findGoal(scene.startVertex(), std::move(goals));
}

/// The search's options: the marking, the attempt log (pictures, the viewer's failed moves), the time
/// limit and the memory limit (@p memory, polled while the time limit is not reached).
SearchOptions agentOptions(const ArmRunSpec& spec, ResidentGrowthLimit* memory) {
    SearchOptions options;
    options.marking = spec.marking;
    options.logAttempts = true;
    options.provingBudget = spec.provingBudget;
    options.progress = spec.progress;
    std::optional<Clock::time_point> deadline;
    if (spec.timeLimit > 0)
        deadline =
            Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(spec.timeLimit));
    if (deadline || memory)
        options.shouldStop = [deadline, memory] {
            return (deadline && Clock::now() >= *deadline) || (memory && memory->poll());
        };
    return options;
}

/// One of OMPL's planners on a fresh makeOmplScene(scene, spec.kind).
void runOmpl(const Scene& scene, ArmRunRecord& record) {
    const ArmRunSpec& spec = record.spec;
    if (!(spec.timeLimit > 0))  // a sampling planner never ends by itself
        throw InputError(spec.planner.name() + " needs a time limit (a sampling planner never ends by itself)");
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const OmplScene problem = makeOmplScene(scene, spec.kind);
    og::SimpleSetup& setup = *problem.setup;
    const ob::PlannerPtr planner = spec.planner.entry->allocate(setup.getSpaceInformation());
    setup.setPlanner(planner);
    setup.setup();
    const ob::MotionValidatorPtr& mv = setup.getSpaceInformation()->getMotionValidator();
    mv->resetMotionCounter();
    const ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(spec.timeLimit);
    // Counted as `benchmark` counts: the world's checks during solve() alone.
    const std::uint64_t checksBefore = scene.world().counters().stateChecks;
    const Clock::time_point t0 = Clock::now();
    const ob::PlannerStatus::StatusType status = planner->solve(ptc);
    record.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    record.stateChecks = scene.world().counters().stateChecks - checksBefore;
    record.planSeconds = record.wallSeconds;
    record.motionChecks = mv->getValidMotionCount() + mv->getInvalidMotionCount();
    record.invalidMotions = mv->getInvalidMotionCount();
    record.exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    record.approximate = status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    if (const ob::PathPtr solution = setup.getProblemDefinition()->getSolutionPath()) {
        auto& path = static_cast<og::PathGeometric&>(*solution);  // getStates() is non-const in OMPL 1.5
        record.pathLength = path.length();
        const JointSpaceMapping mapping(setup.getStateSpace());
        for (const ob::State* state : path.getStates()) record.path.push_back(mapping.toVector(state));
    }
    record.seed = ompl::RNG::getSeed();
}

}  // namespace

const std::string& ArmPlanner::name() const {
    return entry->name;
}

std::optional<ArmPlanner> findArmPlanner(const std::string& name, ProblemKind kind) {
    const PlannerEntry* e = findPlanner(name);
    if (e == nullptr || !e->accepts(kind)) return std::nullopt;
    return ArmPlanner{e, e->agent};
}

ArmRunRecord runArm(const Scene& scene, const ArmRunSpec& spec) {
    if (spec.planner.entry == nullptr) throw std::logic_error("runArm: no planner (use findArmPlanner)");
    if (spec.kind == ProblemKind::FindGoal && !scene.hasGoal())
        throw std::logic_error("runArm: a find-goal run of " + scene.path() +
                               ", which has no goal (check Scene::hasGoal() first)");
    if (spec.provingBudget && (spec.kind != ProblemKind::CoverGoal || !spec.planner.sensorBased()))
        throw InputError(
            "--prove-unreachable: a bound on proving is for cover with OSP, PDFS, PDFS-FORGET or "
            "DStarLite, not " +
            spec.planner.name());
    if (const std::optional<std::string>& problem = scene.startProblem())
        throw InputError(scene.path() + ": " + spec.planner.name() + " cannot start: " + *problem);
    ArmRunRecord record;
    record.spec = spec;
    record.checker = sensingText(scene);
    if (spec.planner.sensorBased()) {
        // The agent over the scene's graph with the one ArmSensor, as runGrid runs it over a grid.
        const std::uint64_t checksBefore = scene.world().counters().stateChecks;
        const Clock::time_point t0 = Clock::now();
        if (std::optional<Problem> problem = agentProblem(scene, record)) {
            ArmSensor sensor(scene);
            std::optional<ResidentGrowthLimit> memory;
            if (spec.memoryLimitBytes > 0) memory.emplace(spec.memoryLimitBytes);
            record.result = runSearch(*spec.planner.agent, scene.graph(), sensor, std::move(*problem),
                                      agentOptions(spec, memory ? &*memory : nullptr));
            if (memory && memory->exceeded()) {
                record.overMemory = true;
                record.memoryGrownBytes = memory->grownBytes();
            }
            record.motionChecks = sensor.motionChecks();
            record.invalidMotions = sensor.failedMotions();
        }
        record.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
        record.stateChecks = scene.world().counters().stateChecks - checksBefore;
        record.planSeconds = record.result.planSeconds;
        std::vector<bool> seen(scene.taskGrid().cellCount(), false);
        record.coveredCells = addCells(scene, record.result.trajectory, seen);
        record.unprovedCells = addCells(scene, record.result.givenUp, seen);  // those not covered
    } else {
        runOmpl(scene, record);
    }
    if (spec.oracle) record.reachableCells = reachableCells(scene);
    return record;
}

}  // namespace sensorplan
