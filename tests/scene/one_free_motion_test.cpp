// One definition of a free motion: the run `cover` makes (the agent over the scene's graph with the
// one ArmSensor), the run `benchmark` makes (the same agent inside OMPL's SensorBasedPlanner, through
// the ArmMotionValidator) and the reachability oracle that judges them (`cover`'s reachable_cells)
// check the same configurations for the same motion, on every bundled scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "common/BundledScenes.h"
#include "common/ParallelCases.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/planners/SceneSetup.h"
#include "sensorplan/planners/SensorBasedPlanner.h"
#include "sensorplan/runs/ArmRun.h"
#include "sensorplan/scene/Scene.h"
#include "sensorplan/scene/SceneOracle.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

/// What one path asked CollisionWorld::motionFree, per motion (its canonical endpoints, as bytes):
/// the configurations checked, as bytes in the order checked, and the verdict.
struct MotionLog {
    struct Entry {
        std::string states;
        bool free = true;
    };
    std::map<std::string, Entry> motions;
    std::uint64_t calls = 0;
    std::uint64_t states = 0;
    bool consistent = true;  ///< a motion asked twice was checked alike both times

    static std::string bytes(const Eigen::VectorXd& q) {
        return std::string(reinterpret_cast<const char*>(q.data()),
                           sizeof(double) * static_cast<std::size_t>(q.size()));
    }
    void add(const MotionRecord& m) {
        ++calls;
        states += m.states.size();
        Entry e;
        e.free = m.free;
        for (const Eigen::VectorXd& q : m.states) e.states += bytes(q);
        const auto [it, inserted] = motions.emplace(bytes(m.from) + bytes(m.to), e);
        if (!inserted && (it->second.free != e.free || it->second.states != e.states)) consistent = false;
    }
    /// Watches @p scene's world until the returned guard goes.
    struct Watch {
        const CollisionWorld& world;
        ~Watch() { world.observeMotions({}); }
    };
    Watch watch(const Scene& scene) {
        scene.world().observeMotions([this](const MotionRecord& m) { add(m); });
        return Watch{scene.world()};
    }
};

/// The motions both logs hold: how many, and whether each was checked alike (states and verdict).
struct Shared {
    std::size_t count = 0;
    std::size_t differing = 0;
};

Shared compare(const MotionLog& a, const MotionLog& b) {
    Shared out;
    for (const auto& [key, entry] : a.motions) {
        const auto it = b.motions.find(key);
        if (it == b.motions.end()) continue;
        ++out.count;
        if (it->second.states != entry.states || it->second.free != entry.free) ++out.differing;
    }
    return out;
}

using sensorplan::test::bundledScenes;

GTEST_TEST(OneFreeMotion, CoverRunsAndTheirOracleCheckTheSameStatesOnEveryBundledScene) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::vector<fs::path> scenes = bundledScenes();
    ASSERT_GE(scenes.size(), 11u);
    sensorplan::testing::forEachCase(scenes.size(), [&](std::size_t k) {
        SCOPED_TRACE(scenes[k].filename().string());
        const Scene scene = Scene::load(scenes[k].string());

        // The run `cover --planner OSP` makes.
        MotionLog run;
        ArmRunSpec spec;
        spec.kind = ProblemKind::CoverGoal;
        spec.planner = *findArmPlanner("OSP", spec.kind);
        spec.timeLimit = 20;  // a bound for the suite, not an assertion: the shared motions are compared
        ArmRunRecord record;
        {
            const auto watch = run.watch(scene);
            record = runArm(scene, spec);
        }
        // It checked exactly the states of the motions it tried, nothing else.
        EXPECT_EQ(run.calls, record.motionChecks);
        EXPECT_EQ(run.states, record.stateChecks);
        EXPECT_LE(run.calls, record.result.attemptCount());  // traversals of edges known open are not sensed
        EXPECT_TRUE(run.consistent);

        // The oracle that judges it.
        MotionLog oracle;
        std::uint64_t reachable = 0;
        {
            const auto watch = oracle.watch(scene);
            reachable = reachableCells(scene);
        }
        // A finished cover run covers exactly the cells the oracle finds reachable.
        if (!record.result.stopped) {
            EXPECT_EQ(record.coveredCells, reachable);
        }
        const Shared runVsOracle = compare(run, oracle);
        EXPECT_GE(runVsOracle.count, 1u);  // at least the start's edges
        EXPECT_EQ(runVsOracle.differing, 0u) << "of " << runVsOracle.count << " motions both checked";

        // The same agent inside OMPL (`benchmark`'s path): every motion through ArmMotionValidator.
        MotionLog ompl;
        {
            const OmplScene problem = makeOmplScene(scene, ProblemKind::CoverGoal);
            const ompl::base::PlannerPtr planner = makePlanner("OSP", problem, scene);
            auto& sbp = static_cast<SensorBasedPlanner&>(*planner);
            sbp.setMarking("incremental");
            problem.setup->setPlanner(planner);
            problem.setup->setup();
            const auto watch = ompl.watch(scene);
            planner->solve(ompl::base::timedPlannerTerminationCondition(20));
            EXPECT_GE(ompl.calls, sbp.motionChecks());  // the agent's motions, and the start's connection
        }
        const Shared omplVsOracle = compare(ompl, oracle);
        EXPECT_GE(omplVsOracle.count, 1u);
        EXPECT_EQ(omplVsOracle.differing, 0u) << "of " << omplVsOracle.count << " motions both checked";
        const Shared omplVsRun = compare(ompl, run);
        EXPECT_GE(omplVsRun.count, 1u);
        EXPECT_EQ(omplVsRun.differing, 0u) << "of " << omplVsRun.count << " motions both checked";
    });
}

}  // namespace
