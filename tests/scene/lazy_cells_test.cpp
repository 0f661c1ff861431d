// Lattices above the 2^22 vertices a scene maps to task cells at load: the cells computed on first
// ask are the load-time map's (the oracle), what needs every cell (cover) is refused naming the limit
// and the lattice's size, and a 16^7 Panda lattice loads and plans with memory for the vertices touched only.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/BundledScenes.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/scene/ArmSensor.h"
#include "sensorplan/scene/Scene.h"
#include "sensorplan/search/Agents.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

using sensorplan::test::bundled;
using sensorplan::test::textOf;

/// @p text with its point goal (goal: / point: on two lines, as the bundled scenes write it) removed.
std::string withoutPointGoal(const std::string& text) {
    return std::regex_replace(text, std::regex("goal:\\n  point: \\[[^\\]]*\\][^\\n]*\\n?"), "");
}

/// Loads @p text (standing for the file @p path, which finds its meshes) twice, with cells at load and with cells on
/// first ask (a limit of 1 vertex), and expects every vertex's cell to be the same in both.
void expectSameCells(const std::string& text, const std::string& path) {
    SCOPED_TRACE(path);
    const Scene eager = Scene::fromYaml(text, path);
    SceneLoadOptions lazyOptions;
    lazyOptions.maxGraphVertices = 1;
    const Scene lazy = Scene::fromYaml(text, path, lazyOptions);
    ASSERT_TRUE(eager.cellsEnumerated());
    ASSERT_FALSE(lazy.cellsEnumerated());
    ASSERT_EQ(lazy.vertexCount(), eager.vertexCount());
    EXPECT_EQ(lazy.cellsComputed(), 0u);  // nothing mapped before the first ask
    EXPECT_EQ(lazy.startVertex(), eager.startVertex());
    std::size_t mapped = 0;
    for (VertexId v = 0; v < eager.vertexCount(); ++v) {
        const std::optional<std::size_t> c = eager.cell(v);
        ASSERT_EQ(lazy.cell(v), c) << eager.graph().describe(v);
        mapped += c.has_value();
    }
    EXPECT_GT(mapped, 0u);
    EXPECT_EQ(lazy.cellsComputed(), eager.vertexCount());
    EXPECT_EQ(lazy.cell(eager.vertexCount() - 1), eager.cell(eager.vertexCount() - 1));  // from the memo
}

// Setup: the bundled lattice scenes (planar horn-2/-3/-4, the 6-DOF serial work cell with two held
// joints) and the SCARA on a lattice. Expect the cells computed on first ask to equal the load-time
// map (the serial chain's is the link-frame walk of LatticeCells.h, the others FK per vertex).
GTEST_TEST(LazyCells, EqualTheLoadTimeMapOnEveryVertex) {
    for (const char* name : {"horn-2.yaml", "horn-3.yaml", "horn-4.yaml", "workcell-6dof.yaml"})
        expectSameCells(withoutPointGoal(textOf(bundled(name))), bundled(name));
    std::string scara = withoutPointGoal(textOf(bundled("scara-empty.yaml")));
    const std::size_t at = scara.find("graph:\n  type: sheets");
    ASSERT_NE(at, std::string::npos);
    scara.replace(at, std::string("graph:\n  type: sheets").size(), "graph:\n  type: lattice\n  steps: [12, 12, 3, 2]");
    expectSameCells(scara, bundled("scara-empty.yaml"));
}

// Setup: workcell-6dof on cells computed on first ask; 4 threads ask every vertex's cell at once.
// Expect the load-time map's cells in every thread, each vertex memoised once.
GTEST_TEST(LazyCells, AreSafeToAskFromSeveralThreads) {
    const std::string path = bundled("workcell-6dof.yaml");
    const std::string text = withoutPointGoal(textOf(path));
    const Scene eager = Scene::fromYaml(text, path);
    SceneLoadOptions options;
    options.maxGraphVertices = 100;
    const Scene lazy = Scene::fromYaml(text, path, options);
    const VertexId n = eager.vertexCount();
    std::vector<std::size_t> mismatches(4, 0);
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < 4; ++t)
        pool.emplace_back([&, t] {
            for (VertexId i = 0; i < n; ++i) {
                const VertexId v = (i * 11 + t * 1000) % n;  // every vertex, each thread in its own order
                mismatches[t] += lazy.cell(v) != eager.cell(v);
            }
        });
    for (std::thread& th : pool) th.join();
    EXPECT_EQ(mismatches, std::vector<std::size_t>(4, 0));
    EXPECT_EQ(lazy.cellsComputed(), n);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

// Setup: the 2-link scene on a lattice of 3000 x 3000 = 9e6 vertices (above 2^22) with its point
// goal, then without it. Expect the point goal to load (its vertices found by the pruned walk, each
// with the tool in the goal's cell) without the memo; without it the scene loads too, and cover is
// refused naming the limit and the size.
GTEST_TEST(LazyCells, WhatNeedsEveryCellIsRefusedNamingTheLimitAndTheSize) {
    const std::string path = bundled("2link-boxes.yaml");
    std::string text = textOf(path);
    const std::size_t at = text.find("graph:");
    const std::size_t end = text.find("\nmotion:", at);
    ASSERT_NE(end, std::string::npos);
    text.replace(at, end - at, "graph: {type: lattice, steps: [3000, 3000]}");
    const Scene pointGoal = Scene::fromYaml(text, path);
    EXPECT_FALSE(pointGoal.cellsEnumerated());
    EXPECT_EQ(pointGoal.cellsComputed(), 0u);
    ASSERT_FALSE(pointGoal.goalVertices().empty());
    for (VertexId v : pointGoal.goalVertices()) ASSERT_EQ(pointGoal.cell(v), pointGoal.goal().cell) << v;

    const Scene scene = Scene::fromYaml(withoutPointGoal(text), path);
    EXPECT_FALSE(scene.cellsEnumerated());
    EXPECT_EQ(scene.vertexCount(), 9000000u);
    const std::string cover = errorOf([&] { scene.coverGoalProblem(); });
    EXPECT_NE(cover.find("cover needs the task cell of every vertex"), std::string::npos) << cover;
    EXPECT_NE(cover.find("4194304"), std::string::npos) << cover;
    EXPECT_EQ(errorOf([&] { scene.requireEnumeratedCells("cover"); }), cover);
    EXPECT_THROW(scene.mappedCellCount(), std::logic_error);
    EXPECT_THROW(scene.cellMapped(0), std::logic_error);
    // The start's cell is there on first ask, as FK of its configuration gives it.
    EXPECT_EQ(scene.cell(scene.startVertex()), scene.taskCell(scene.configuration(scene.startVertex())));
    EXPECT_EQ(scene.cellsComputed(), 1u);
}

// Setup: environments/arms/panda-fine-shelf.yaml, the Panda on 16 values per joint (16^7 vertices)
// with a joint goal inside the shelf; OSP with focused marking over the scene's graph and arm sensor.
// Expect: the goal reached at the goal vertex, the trajectory a walk on the lattice from the start
// vertex whose every edge is free in scene.world(), and task cells computed for touched vertices only.
GTEST_TEST(LazyCells, APandaLatticeOf16PerJointLoadsAndPlans) {
    const Scene scene = Scene::load(bundled("arms/panda-fine-shelf.yaml"));
    EXPECT_EQ(scene.vertexCount(), 268435456u);
    EXPECT_FALSE(scene.cellsEnumerated());
    ArmSensor sensor(scene);
    SearchOptions options;
    options.marking = MarkingKind::Focused;
    const SearchResult r = runSearch(Algorithm::Osp, scene.graph(), sensor, scene.findGoalProblem(), options);
    ASSERT_TRUE(r.reached);
    ASSERT_FALSE(r.trajectory.empty());
    EXPECT_EQ(r.trajectory.front(), scene.startVertex());
    EXPECT_EQ(r.trajectory.back(), scene.goalVertices().front());
    std::vector<VertexId> nbrs;
    for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
        const VertexId a = r.trajectory[i - 1], b = r.trajectory[i];
        scene.graph().neighbors(a, nbrs);
        ASSERT_NE(std::find(nbrs.begin(), nbrs.end(), b), nbrs.end()) << "step " << i << " is no lattice edge";
        EXPECT_TRUE(scene.world().motionFree(scene.configuration(std::min(a, b)), scene.configuration(std::max(a, b)),
                                             scene.resolution()))
            << "step " << i;
    }
    for (VertexId v : r.trajectory) (void)scene.cell(v);  // what `plan` asks: the cells it went through
    EXPECT_LE(scene.cellsComputed(), r.trajectory.size());
    EXPECT_GT(scene.cellsComputed(), 0u);
}

// Setup: the Panda scene with `anchor: start`. Expect the written (ready-pose) start to be a vertex:
// the lattice's values shifted onto it, their spacing kept (15 or 16 values a joint).
GTEST_TEST(LazyCells, AnAnchoredLatticeHasTheStartAsAVertex) {
    const std::string path = bundled("arms/panda-fine-shelf.yaml");
    std::string text = textOf(path);
    const std::string plain = "graph: {type: lattice, steps: 16}";
    ASSERT_NE(text.find(plain), std::string::npos);
    const Scene unanchored = Scene::fromYaml(text, path);
    text.replace(text.find(plain), plain.size(), "graph: {type: lattice, steps: 16, anchor: start}");
    const Scene scene = Scene::fromYaml(text, path);
    EXPECT_GT((unanchored.configuration(unanchored.startVertex()) - unanchored.start()).norm(), 0.1);
    EXPECT_LT((scene.configuration(scene.startVertex()) - scene.start()).norm(), 1e-9);
    for (int j = 0; j < scene.dof(); ++j) {
        EXPECT_NEAR(scene.lattice()->spacing(j), unanchored.lattice()->spacing(j), 1e-12) << j;
        EXPECT_GE(scene.lattice()->steps()[static_cast<std::size_t>(j)], 15) << j;
    }
    text.replace(text.find("anchor: start"), 13, "anchor: goal");
    const std::string bad = errorOf([&] { Scene::fromYaml(text, path); });
    EXPECT_NE(bad.find("graph.anchor: expected start or limits, got \"goal\""), std::string::npos) << bad;
}

}  // namespace
