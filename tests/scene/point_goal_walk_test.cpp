// Point and pose goals without every vertex's task cell: the goal vertices are found by a walk of the
// lattice from the base joint out that drops the joint settings whose rest of the chain cannot reach
// the goal's box (src/scene/LatticeCells.h, latticeVerticesNear), then checked as the load-time map
// checks them. So a point goal loads on a lattice above 2^22 vertices, with the eager map's goal set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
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

/// @p text without its goal (a `goal:` line and the indented lines under it).
std::string withoutGoal(const std::string& text) {
    std::istringstream in(text);
    std::string out, line;
    bool inGoal = false;
    while (std::getline(in, line)) {
        if (line.rfind("goal:", 0) == 0) {
            inGoal = true;
            continue;
        }
        if (inGoal && line.rfind("  ", 0) == 0) continue;
        inGoal = false;
        out += line + "\n";
    }
    return out;
}

std::string pointGoal(const Eigen::Vector2d& p) {
    std::ostringstream s;
    s.precision(17);
    s << "goal: {point: [" << p.x() << ", " << p.y() << "]}\n";
    return s.str();
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

/// Options under which @p eager's lattice has its cells computed on first ask: a limit one vertex
/// below its size (which also bounds the goal walk, at 16 settings visited per vertex of the limit).
SceneLoadOptions cellsOnFirstAsk(const Scene& eager) {
    SceneLoadOptions o;
    o.maxGraphVertices = eager.vertexCount() - 1;
    return o;
}

/// Loads @p text (no goal; standing for the file @p path) with cells at load, then once per task cell
/// with a point goal at the cell's centre and cells on first ask (the walk). Expect each cell's goal
/// vertices to be the load-time map's vertices of that cell, and a cell no vertex maps onto refused as
/// out of reach.
void expectEveryCellsGoalIsTheMapsGroup(const std::string& text, const std::string& path) {
    SCOPED_TRACE(path);
    const Scene eager = Scene::fromYaml(text, path);
    ASSERT_TRUE(eager.cellsEnumerated());
    const TaskGrid& grid = eager.taskGrid();
    std::vector<std::vector<VertexId>> groups(grid.cellCount());
    for (VertexId v = 0; v < eager.vertexCount(); ++v)
        if (const std::optional<std::size_t> c = eager.cell(v)) groups[*c].push_back(v);
    std::size_t reached = 0;
    for (std::size_t c = 0; c < grid.cellCount(); ++c) {
        const std::string withGoal = text + pointGoal(grid.center(c));
        if (groups[c].empty()) {
            const std::string e = errorOf([&] { Scene::fromYaml(withGoal, path, cellsOnFirstAsk(eager)); });
            EXPECT_NE(e.find("is out of reach: no lattice vertex puts the tool in that cell"), std::string::npos)
                << grid.describe(c) << ": " << e;
            continue;
        }
        const Scene lazy = Scene::fromYaml(withGoal, path, cellsOnFirstAsk(eager));
        ASSERT_FALSE(lazy.cellsEnumerated());
        EXPECT_EQ(lazy.goalVertices(), groups[c]) << grid.describe(c);
        EXPECT_EQ(lazy.cellsComputed(), 0u);  // found without the memo
        ++reached;
    }
    EXPECT_GT(reached, 0u);
}

// Setup: the bundled 6-DOF serial work cell (two joints held), the Panda-class URDF arm of panda-shelf
// (8^7 = 2,097,152 vertices), the planar horn-3 and the SCARA on a lattice (a prismatic joint), each
// with a point goal at every task cell's centre. Expect the walk's goal set to be the load-time map's.
GTEST_TEST(PointGoalWalk, FindsTheLoadTimeMapsVerticesOfEveryCell) {
    for (const char* name : {"workcell-6dof.yaml", "arms/panda-shelf.yaml", "horn-3.yaml"})
        expectEveryCellsGoalIsTheMapsGroup(withoutGoal(textOf(bundled(name))), bundled(name));
    std::string scara = withoutGoal(textOf(bundled("scara-empty.yaml")));
    const std::string sheets = "graph:\n  type: sheets";
    const std::size_t at = scara.find(sheets);
    ASSERT_NE(at, std::string::npos);
    scara.replace(at, sheets.size(), "graph:\n  type: lattice\n  steps: [12, 12, 3, 2]");
    expectEveryCellsGoalIsTheMapsGroup(scara, bundled("scara-empty.yaml"));
}

// Setup: ur5-wipe-table's pose goal (the sponge facing down within 0.1 rad, in a cover.orientation
// scene), and panda-shelf with a pose goal within 0.1 m of a point; each loaded with cells at load
// and on first ask. Expect both loads' goal vertices to be every vertex meeting the goal, tested
// vertex by vertex here with the scene's forward kinematics.
GTEST_TEST(PointGoalWalk, PoseGoalsAreEveryVertexMeetingThem) {
    struct Case {
        std::string path, text;
        double heightTolerance;  // the file's task_grid.height_tolerance
    };
    const std::string wipe = bundled("arms/ur5-wipe-table.yaml"), panda = bundled("arms/panda-shelf.yaml");
    const std::vector<Case> cases = {
        {wipe, textOf(wipe), 0.03},
        {panda,
         withoutGoal(textOf(panda)) +
             "goal: {point: [0.5, 0.1, 0.5], orientation: {axis: [1, 0, 0]}, tolerance: {position: 0.1, angle: 0.6}}\n",
         0.06}};
    for (const Case& k : cases) {
        SCOPED_TRACE(k.path);
        const Scene eager = Scene::fromYaml(k.text, k.path);
        const SceneGoal& g = eager.goal();
        ASSERT_TRUE(g.orientation.has_value());
        std::vector<VertexId> expected;
        for (VertexId v = 0; v < eager.vertexCount(); ++v) {
            const Eigen::VectorXd q = eager.configuration(v);
            const Eigen::Vector3d p = eager.toolPoint(q);
            const bool there = g.positionTolerance ? (p - g.position).norm() <= *g.positionTolerance
                                                   : eager.taskGrid().cellOf(p.head<2>()) == g.cell &&
                                                         std::abs(p.z() - eager.taskHeight()) <= k.heightTolerance;
            if (there && g.orientation->satisfiedBy(eager.toolFrame(q).linear())) expected.push_back(v);
        }
        ASSERT_FALSE(expected.empty());
        EXPECT_EQ(eager.goalVertices(), expected);
        EXPECT_EQ(Scene::fromYaml(k.text, k.path, cellsOnFirstAsk(eager)).goalVertices(), expected);
    }
}

/// panda-fine-shelf (16^7 vertices, cells on first ask) with @p goal instead of its joint goal, the
/// URDF named by its full path, loaded from @p text's file.
std::string pandaFine(const std::string& goal) {
    return withoutGoal(textOf(bundled("arms/panda-fine-shelf.yaml"))) + goal;
}

// Setup: panda-fine-shelf (the Panda on 16 values per joint, 268,435,456 vertices) with a point goal
// inside the shelf's lower compartment, [0.66, 0.1]; OSP with focused marking over the scene's graph
// and arm sensor. Expect the scene to load with its cells computed on first ask, every goal vertex's
// tool in the goal cell, and the search to reach a goal vertex along free lattice edges from the start.
GTEST_TEST(PointGoalWalk, APointGoalOnThe16PerJointPandaLatticeLoadsAndIsReached) {
    const std::string path = bundled("arms/panda-fine-shelf.yaml");
    const Scene scene = Scene::fromYaml(pandaFine("goal: {point: [0.66, 0.1]}\n"), path);
    EXPECT_EQ(scene.vertexCount(), 268435456u);
    EXPECT_FALSE(scene.cellsEnumerated());
    const std::vector<VertexId>& goals = scene.goalVertices();
    ASSERT_FALSE(goals.empty());
    EXPECT_TRUE(std::is_sorted(goals.begin(), goals.end()));
    for (std::size_t i = 0; i < goals.size(); i += 97)  // a sample: each is a full FK
        EXPECT_EQ(scene.cell(goals[i]), scene.goal().cell) << scene.graph().describe(goals[i]);

    ArmSensor sensor(scene);
    SearchOptions options;
    options.marking = MarkingKind::Focused;
    const SearchResult r = runSearch(Algorithm::Osp, scene.graph(), sensor, scene.findGoalProblem(), options);
    ASSERT_TRUE(r.reached);
    ASSERT_FALSE(r.trajectory.empty());
    EXPECT_EQ(r.trajectory.front(), scene.startVertex());
    EXPECT_TRUE(std::binary_search(goals.begin(), goals.end(), r.trajectory.back()));
    EXPECT_EQ(scene.cell(r.trajectory.back()), scene.goal().cell);
    std::vector<VertexId> nbrs;
    for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
        const VertexId a = r.trajectory[i - 1], b = r.trajectory[i];
        scene.graph().neighbors(a, nbrs);
        ASSERT_NE(std::find(nbrs.begin(), nbrs.end(), b), nbrs.end()) << "step " << i << " is no lattice edge";
        EXPECT_TRUE(scene.world().motionFree(scene.configuration(std::min(a, b)), scene.configuration(std::max(a, b)),
                                             scene.resolution()))
            << "step " << i;
    }
}

// Setup: panda-fine-shelf with its task grid moved 1.2 m out along x and y, beyond the arm's 1.27 m
// reach, and a point goal in it. Expect the load-time error of a cell no vertex maps onto.
GTEST_TEST(PointGoalWalk, ACellNoVertexReachesIsOutOfReach) {
    std::string text = pandaFine("goal: {point: [1.25, 0.95]}\n");
    const std::string grid = "origin: [0.1, -0.5]";
    ASSERT_NE(text.find(grid), std::string::npos);
    text.replace(text.find(grid), grid.size(), "origin: [1.2, 0.9]");
    const std::string e = errorOf([&] { Scene::fromYaml(text, bundled("arms/panda-fine-shelf.yaml")); });
    EXPECT_NE(e.find("panda-fine-shelf.yaml:"), std::string::npos) << e;  // the goal's line
    EXPECT_NE(e.find(": goal.point: [1.25, 0.95] (task cell (0, 0)"), std::string::npos) << e;
    EXPECT_NE(e.find("is out of reach: no lattice vertex puts the tool in that cell (within the height band), so the "
                     "graph has no goal vertex"),
              std::string::npos)
        << e;
}

}  // namespace
