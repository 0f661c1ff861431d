// The reachability oracle, and the thesis's agents judged by it on the arm scenes (ch. 7.4.6).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/ArmSensor.h"
#include "sensorplan/scene/Scene.h"
#include "sensorplan/scene/SceneOracle.h"
#include "sensorplan/search/Agents.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

std::string bundled(const std::string& name) {
    return (fs::path(SENSORPLAN_DATA_DIR) / name).string();
}

const char* const kFreeTwoLink = R"(arm:
  type: planar
  links:
    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}
    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}
task_grid: {center: [0, 0], cells: [20, 20], cell_size: 1}
graph: {type: sheets}
start: [1.0, 0.5]
)";

std::uint64_t cellsVisited(const Scene& scene, const SearchResult& r) {
    std::set<std::size_t> cells;
    for (VertexId v : r.trajectory)
        if (const auto c = scene.cell(v)) cells.insert(*c);
    return cells.size();
}

GTEST_TEST(SceneOracle, WithoutObstaclesTheDoubleSheetIsOneComponent) {
    // No obstacles: every vertex of the thesis's double sheet is reachable (the eq. 4.4 edges join
    // the elbow-up and elbow-down sheets), so the oracle reaches every vertex and every mapped cell.
    const Scene scene = Scene::fromYaml(kFreeTwoLink, "free-2link.yaml");
    EXPECT_FALSE(scene.hasGoal());
    const Reachability r = reachability(scene);
    EXPECT_EQ(r.vertices, scene.vertexCount());
    EXPECT_EQ(r.cells, scene.mappedCellCount());
    EXPECT_EQ(reachableCells(scene), r.cells);
    EXPECT_GT(r.motionChecks, 0u);
    EXPECT_EQ(scene.world().counters().motionChecks, 2 * r.motionChecks);  // two oracle runs
}

GTEST_TEST(SceneOracle, ObstaclesHideCellsAndEveryReachedCellIsReallyReachable) {
    const Scene scene = Scene::load(bundled("2link-unreachable.yaml"));
    const Reachability r = reachability(scene);
    EXPECT_LT(r.cells, scene.mappedCellCount());
    EXPECT_LT(r.vertices, scene.vertexCount());
    ASSERT_EQ(r.cellReached.size(), scene.taskGrid().cellCount());
    EXPECT_FALSE(r.cellReached[scene.goal().cell]);  // walled in
    EXPECT_TRUE(r.cellReached[*scene.cell(scene.startVertex())]);
}

GTEST_TEST(SceneAgents, CoverageVisitsExactlyTheReachableCells) {
    // Cover-goal (ch. 4.5, 7.4.5) with OSP, P-DFS and P-DFS forgetting its tree, on the 3-link,
    // conveyor and SCARA scenes: the cells visited are the oracle's, no more, no fewer.
    for (const char* name : {"3link-boxes.yaml", "conveyor-cleaning.yaml", "scara-buckets.yaml"}) {
        const Scene scene = Scene::load(bundled(name));
        const Reachability truth = reachability(scene);
        for (Algorithm a : {Algorithm::Osp, Algorithm::Pdfs, Algorithm::PdfsForget}) {
            SCOPED_TRACE(std::string(name) + " " + toString(a));
            ArmSensor sensor(scene);
            const SearchResult res = runSearch(a, scene.graph(), sensor, scene.coverGoalProblem());
            EXPECT_FALSE(res.stopped);
            EXPECT_EQ(cellsVisited(scene, res), truth.cells);
            EXPECT_EQ(res.failedMoves, sensor.failedMotions());
            for (VertexId v : res.trajectory) {
                if (const auto c = scene.cell(v)) {
                    EXPECT_TRUE(truth.cellReached[*c]);
                }
            }
        }
    }
}

GTEST_TEST(SceneAgents, FindGoalAgreesWithTheOracle) {
    for (const char* name : {"2link-boxes.yaml", "2link-unreachable.yaml", "3link-boxes.yaml", "scara-buckets.yaml"}) {
        const Scene scene = Scene::load(bundled(name));
        const bool reachable = reachability(scene).cellReached[scene.goal().cell];
        for (Algorithm a : {Algorithm::Osp, Algorithm::Pdfs, Algorithm::Dfs}) {
            SCOPED_TRACE(std::string(name) + " " + toString(a));
            ArmSensor sensor(scene);
            const SearchResult res = runSearch(a, scene.graph(), sensor, scene.findGoalProblem());
            EXPECT_EQ(res.reached, reachable);
            EXPECT_EQ(res.unreachable, !reachable);
            if (res.reached) {
                EXPECT_EQ(scene.cell(res.trajectory.back()), scene.goal().cell);
            }
        }
    }
}

}  // namespace
