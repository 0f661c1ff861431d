// Every mistake a scene file can hold is an InputError naming the file, the field and the value.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "common/ScratchDir.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
namespace fs = std::filesystem;

const std::string kData = SENSORPLAN_DATA_DIR;
const std::string kTestMeshes = std::string(SENSORPLAN_SOURCE_DIR) + "/tests/data/meshes";

// A small valid scene: the thesis's 2-link arm, one box east of the base.
const char* const kBase = R"(arm:
  type: planar
  links:
    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}
    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}
obstacles:
  - {type: box, name: block, size: [1, 1, 2], xyz: [7, 0, 0]}
task_grid: {center: [0, 0], cells: [20, 20], cell_size: 1}
graph: {type: sheets}
motion: {resolution: 0.02}
start: [1.0, 0.5]
goal: {point: [-3.5, 6.5]}
)";

class SceneValidation : public ::testing::Test {
  protected:
    void SetUp() override {
        scratch_ = std::make_unique<sensorplan::testing::ScratchDir>("scene-validation");
        dir_ = scratch_->path();
    }
    void TearDown() override { scratch_.reset(); }

    /// @p text (default: kBase) with the first @p from replaced by @p to (which must occur).
    static std::string edited(const std::string& from, const std::string& to, std::string text = kBase) {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << "the scene has no \"" << from << "\"";
        if (at != std::string::npos) text.replace(at, from.size(), to);
        return text;
    }

    std::string write(const std::string& text) {
        const fs::path file = dir_ / "scene.yaml";
        std::ofstream(file) << text;
        return file.string();
    }

    /// Loads @p text from a file and returns the InputError message; fails the test if none is thrown.
    std::string errorOf(const std::string& text) {
        const std::string file = write(text);
        try {
            Scene::load(file);
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(file), std::string::npos) << "the message does not name the file: " << message;
            return message;
        }
        ADD_FAILURE() << "no InputError for:\n" << text;
        return "";
    }

    std::unique_ptr<sensorplan::testing::ScratchDir> scratch_;  // unique to the process and test
    fs::path dir_;
};

#define EXPECT_MENTIONS(message, part) \
    EXPECT_NE((message).find(part), std::string::npos) << "\"" << (part) << "\" missing from: " << (message)

TEST_F(SceneValidation, TheBaseSceneIsValid) {
    const Scene scene = Scene::load(write(kBase));
    EXPECT_EQ(scene.vertexCount(), scene.sheetGraph()->vertexCount().value());
    EXPECT_EQ(scene.name(), "scene");  // the file name without extension
}

TEST_F(SceneValidation, AMisspeltKeySuggestsTheRightOne) {
    const std::string m = errorOf(edited("cell_size: 1", "cel_size: 1"));
    EXPECT_MENTIONS(m, "task_grid");
    EXPECT_MENTIONS(m, "\"cel_size\"");
    EXPECT_MENTIONS(m, "did you mean \"cell_size\"");
    EXPECT_MENTIONS(m, "allowed keys: origin, center, cells, cell_size");
    EXPECT_MENTIONS(m, ":8:");  // the line of task_grid
}

TEST_F(SceneValidation, AnUnknownKeyListsTheAllowedOnes) {
    const std::string m = errorOf(edited("graph: {type: sheets}", "graph: {type: sheets, colour: red}"));
    EXPECT_MENTIONS(m, "graph");
    EXPECT_MENTIONS(m, "unknown key \"colour\"");
    EXPECT_MENTIONS(m, "phi_samples");
    EXPECT_EQ(m.find("did you mean"), std::string::npos) << m;
    const std::string top = errorOf(std::string(kBase) + "speed: 3\n");
    EXPECT_MENTIONS(top, "unknown key \"speed\"");
    EXPECT_MENTIONS(top, "allowed keys: name, description, arm");
}

TEST_F(SceneValidation, ANegativeLinkLengthNamesTheLink) {
    const std::string m = errorOf(edited("- {length: 5, limits", "- {length: -5, limits"));
    EXPECT_MENTIONS(m, "arm.links[0].length");
    EXPECT_MENTIONS(m, "-5");
    EXPECT_MENTIONS(m, "positive");
}

TEST_F(SceneValidation, ANanLengthIsRefused) {
    for (const char* nan : {".nan", "nan", ".NaN"}) {
        SCOPED_TRACE(nan);
        std::string s = kBase;
        const std::string second = "    - {length: 5, limits";
        const std::size_t at = s.rfind(second);
        ASSERT_NE(at, std::string::npos);
        s.replace(at, second.size(), std::string("    - {length: ") + nan + ", limits");
        const std::string m = errorOf(s);
        EXPECT_MENTIONS(m, "arm.links[1].length");
        EXPECT_MENTIONS(m, "nan");
    }
}

TEST_F(SceneValidation, WrongTypesAndMissingFields) {
    std::string m = errorOf(edited("cell_size: 1", "cell_size: one"));
    EXPECT_MENTIONS(m, "task_grid.cell_size");
    EXPECT_MENTIONS(m, "expected a number, got one");
    m = errorOf(edited("cell_size: 1", "cell_size: \"1\""));
    EXPECT_MENTIONS(m, "got the string \"1\"");
    m = errorOf(edited("cells: [20, 20]", "cells: 20"));
    EXPECT_MENTIONS(m, "task_grid.cells");
    EXPECT_MENTIONS(m, "expected a list of 2 entries, got 20");
    m = errorOf(edited("start: [1.0, 0.5]", "start: [1.0, 0.5, 0.1]"));
    EXPECT_MENTIONS(m, "start");
    EXPECT_MENTIONS(m, "expected 2 values, one per joint (joint1, joint2), got a list [1.0, 0.5, 0.1]");
    m = errorOf(edited("task_grid: {center: [0, 0], cells: [20, 20], cell_size: 1}\n", ""));
    EXPECT_MENTIONS(m, "task_grid: missing required field");
    m = errorOf(edited("{length: 5, limits: [-2.0944, 2.0944], ", "{limits: [-2.0944, 2.0944], "));
    EXPECT_MENTIONS(m, "arm.links[0].length: missing required field");
    m = errorOf(edited("type: planar", "type: delta"));
    EXPECT_MENTIONS(m, "arm.type");
    EXPECT_MENTIONS(m, "\"delta\"");
    m = errorOf(edited("limits: [-2.0944, 2.0944]", "limits: [2, 1]"));
    EXPECT_MENTIONS(m, "arm.links[0].limits");
    EXPECT_MENTIONS(m, "[2, 1]");
    m = errorOf(edited("cell_size: 1}", "cell_size: 1, cell_size: 2}"));
    EXPECT_MENTIONS(m, "\"cell_size\" appears twice");
    m = errorOf(edited("cells: [20, 20]", "cells: [20, 20"));
    EXPECT_MENTIONS(m, "not valid YAML");
    EXPECT_MENTIONS(errorOf(""), "empty");
}

TEST_F(SceneValidation, AMissingMeshNamesTheFieldAndTheFile) {
    const std::string m = errorOf(edited("obstacles:\n", "obstacles:\n  - {type: mesh, file: meshes/nothere.stl}\n"));
    EXPECT_MENTIONS(m, "obstacles[0].file");
    EXPECT_MENTIONS(m, "nothere.stl");
    EXPECT_MENTIONS(m, "does not exist");
    // A link mesh too.
    const std::string link = errorOf(
        edited("geometry: [{type: capsule, radius: 0.2}]", "geometry: [{type: mesh, file: link.obj, scale: 0.1}]"));
    EXPECT_MENTIONS(link, "arm.links[0].geometry[0].file");
    EXPECT_MENTIONS(link, "link.obj");
}

// Setup: the Z_UP box of tests/data/meshes (x 0..1, y 0..2, z 0..3 as written) beside the planar
// arm, whose plane is z = 0 and whose reach is 10.2 m. Expect: read as written (ros) and raised 1 m
// it misses the plane, a warning naming the field, file and convention; read as OMPL.app does
// (z becomes -y: -2..0, then -1..1) it crosses the plane, no warning; 50 m away it is out of reach.
TEST_F(SceneValidation, AMeshConventionIsReadAndAMeshTheArmNeverMeetsIsWarnedAbout) {
    const std::string box = kTestMeshes + "/zup-box.dae";
    auto scene = [&](const std::string& extra) {
        return Scene::load(
            write(edited("obstacles:\n", "obstacles:\n  - {type: mesh, name: zup, file: " + box + extra + "}\n")));
    };
    const Scene asWritten = scene(", xyz: [3, -4, 1]");
    ASSERT_EQ(asWritten.warnings().size(), 1u);
    const std::string w = asWritten.warnings().front();
    EXPECT_MENTIONS(w, "obstacles[0].file");
    EXPECT_MENTIONS(w, "zup-box.dae");
    EXPECT_MENTIONS(w, "convention ros");
    EXPECT_MENTIONS(w, "does not cross the planar arm's plane z = 0");
    EXPECT_MENTIONS(w, "ompl_app");
    EXPECT_NEAR(asWritten.world().obstacleBounds(0).min().z(), 1.0, 1e-9);

    const Scene asOmplApp = scene(", xyz: [3, -4, 1], convention: ompl_app");
    EXPECT_TRUE(asOmplApp.warnings().empty()) << asOmplApp.warnings().front();
    EXPECT_NEAR(asOmplApp.world().obstacleBounds(0).min().z(), -1.0, 1e-9);
    EXPECT_NEAR(asOmplApp.world().obstacleBounds(0).max().y(), -1.0, 1e-9);

    const Scene crossing = scene(", xyz: [3, -4, -1], convention: ros");
    EXPECT_TRUE(crossing.warnings().empty()) << crossing.warnings().front();

    const Scene far = scene(", xyz: [50, 0, 0]");
    ASSERT_EQ(far.warnings().size(), 1u);
    EXPECT_MENTIONS(far.warnings().front(), "lies wholly outside the arm's reach");
    EXPECT_TRUE(Scene::load(write(kBase)).warnings().empty());

    const std::string m =
        errorOf(edited("obstacles:\n", "obstacles:\n  - {type: mesh, file: " + box + ", convention: y_up}\n"));
    EXPECT_MENTIONS(m, "obstacles[0].convention");
    EXPECT_MENTIONS(m, "\"y_up\"");
    EXPECT_MENTIONS(m, "ompl_app");
}

TEST_F(SceneValidation, ACorruptMeshNamesTheFieldAndTheFile) {
    const std::string file = kTestMeshes + "/corrupt.stl";
    const std::string m = errorOf(edited("obstacles:\n", "obstacles:\n  - {type: mesh, file: " + file + "}\n"));
    EXPECT_MENTIONS(m, "obstacles[0].file");
    EXPECT_MENTIONS(m, "corrupt.stl");
    const std::string dae = kTestMeshes + "/corrupt.dae";
    const std::string m2 = errorOf(edited("obstacles:\n", "obstacles:\n  - {type: mesh, file: " + dae + "}\n"));
    EXPECT_MENTIONS(m2, "obstacles[0].file");
    EXPECT_MENTIONS(m2, "corrupt.dae");
}

TEST_F(SceneValidation, AnEmptyMeshNamesTheFieldAndTheFile) {
    const std::string file = kTestMeshes + "/empty.stl";
    const std::string m = errorOf(edited("obstacles:\n",
                                         "obstacles:\n  - {type: box, size: [1, 1, 1], xyz: [0, -7, 0]}\n"
                                         "  - {type: mesh, file: " +
                                             file + "}\n"));
    EXPECT_MENTIONS(m, "obstacles[1].file");
    EXPECT_MENTIONS(m, "empty.stl");
    EXPECT_MENTIONS(m, "empty");
    // A mesh without triangles is as bad.
    const std::string points = kTestMeshes + "/points.ply";
    const std::string m2 = errorOf(edited("obstacles:\n", "obstacles:\n  - {type: mesh, file: " + points + "}\n"));
    EXPECT_MENTIONS(m2, "obstacles[0].file");
    EXPECT_MENTIONS(m2, "points.ply");
}

TEST_F(SceneValidation, AStartInCollisionNamesTheLinkAndTheObstacle) {
    // At [0, 0] the arm lies along +x through the box at x = 7.
    const std::string m = errorOf(edited("start: [1.0, 0.5]", "start: [0, 0]"));
    EXPECT_MENTIONS(m, "start");
    EXPECT_MENTIONS(m, "[0, 0]");
    EXPECT_MENTIONS(m, "link2 touches obstacle \"block\"");
}

TEST_F(SceneValidation, AStartWhoseSnapToTheGraphCollidesIsRefused) {
    // The SCARA lab with the tool started right beside bucket a: the start itself is free, but the
    // straight motion to the nearest graph vertex meets the bucket.
    std::ifstream in(kData + "/scara-buckets.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at = text.find("file: meshes/"); at != std::string::npos; at = text.find("file: meshes/", at + 1))
        text.replace(at, 13, "file: " + kData + "/meshes/");
    const std::string start = "start: [2.0, 0.9, -0.45, 0]";
    ASSERT_NE(text.find(start), std::string::npos);
    text.replace(text.find(start), start.size(), "start: [-0.65, 2.0, -0.45, 0]");
    const std::string m = errorOf(text);
    EXPECT_MENTIONS(m, "start");
    EXPECT_MENTIONS(m, "nearest graph vertex");
    EXPECT_MENTIONS(m, "tool_ball touches obstacle \"bucket_a\"");
}

TEST_F(SceneValidation, AStartOutsideTheLimitsNamesTheJoint) {
    const std::string m = errorOf(edited("start: [1.0, 0.5]", "start: [1.0, 2.5]"));
    EXPECT_MENTIONS(m, "start[1]");
    EXPECT_MENTIONS(m, "joint2 = 2.5");
    EXPECT_MENTIONS(m, "outside its limits [-2.0944, 2.0944]");
}

TEST_F(SceneValidation, AGoalOutOfReachIsRefused) {
    // (9.5, 9.5) is 13.4 m from the base; the arm reaches 10 m.
    std::string m = errorOf(edited("goal: {point: [-3.5, 6.5]}", "goal: {point: [9.5, 9.5]}"));
    EXPECT_MENTIONS(m, "goal.point");
    EXPECT_MENTIONS(m, "[9.5, 9.5]");
    EXPECT_MENTIONS(m, "out of reach");
    // Outside the task grid.
    m = errorOf(edited("goal: {point: [-3.5, 6.5]}", "goal: {point: [30, 0]}"));
    EXPECT_MENTIONS(m, "goal.point");
    EXPECT_MENTIONS(m, "outside the task grid");
    // Joint goals outside the limits.
    m = errorOf(edited("goal: {point: [-3.5, 6.5]}", "goal: {joints: [3, 0]}"));
    EXPECT_MENTIONS(m, "goal.joints[0]");
    EXPECT_MENTIONS(m, "joint1 = 3");
    // On a lattice whose task grid no vertex reaches (a band far above the arm's plane): refused as
    // a whole, before the goal (it used to load with nothing to reach or cover; sheets refused it).
    m = errorOf(edited("graph: {type: sheets}", "graph: {type: lattice, steps: 20}",
                       edited("cell_size: 1}", "cell_size: 1, z: 5, height_tolerance: 0.5}")));
    EXPECT_MENTIONS(m, "task_grid");
    EXPECT_MENTIONS(m, "no configuration of the graph puts the tool in any of the 400 task cells");
}

// Setup: numbers the collision check cannot serve: motion resolutions of 5e-324, 1e-9 and 1e300;
// a box of 1e308 m, a capsule radius of 1e308, a link of 1e300 m, a cell size of 1e30, a mesh
// scale of 1e308 and a joint axis of [1e200, 0, 0] (whose norm overflowed to inf and passed). Expect each refused
// naming the file, the field, the value and the range.
TEST_F(SceneValidation, NumbersBeyondWhatTheSensorCanServeAreRefusedWithTheirRange) {
    for (const char* r : {"5e-324", "1e-9", "1e300"}) {
        const std::string m = errorOf(edited("resolution: 0.02", std::string("resolution: ") + r));
        EXPECT_MENTIONS(m, "motion.resolution");
        EXPECT_MENTIONS(m, "between 0.0001 and 1");
    }
    const std::string box = errorOf(edited("size: [1,", "size: [1e308,"));
    EXPECT_MENTIONS(box, "size[0]");
    EXPECT_MENTIONS(box, "at most 10000 m, got 1e+308");
    const std::string capsule = errorOf(edited("radius: 0.2", "radius: 1e308"));
    EXPECT_MENTIONS(capsule, "radius");
    EXPECT_MENTIONS(capsule, "at most 10000 m");
    const std::string link = errorOf(edited("{length: 5,", "{length: 1e300,"));
    EXPECT_MENTIONS(link, "length");
    EXPECT_MENTIONS(link, "at most 10000 m, got 1e+300");
    const std::string cell = errorOf(edited("cell_size: 1}", "cell_size: 1e30}"));
    EXPECT_MENTIONS(cell, "task_grid.cell_size");
    EXPECT_MENTIONS(cell, "at most 10000 m, got 1e+30");
    const std::string mesh = (fs::path(SENSORPLAN_DATA_DIR) / "meshes" / "box.dae").string();
    const std::string scale = errorOf(edited("obstacles:\n", "obstacles:\n  - {type: mesh, name: m, file: \"" + mesh +
                                                                 "\", scale: 1e308, xyz: [7, 5, 0]}\n"));
    EXPECT_MENTIONS(scale, "scale");
    EXPECT_MENTIONS(scale, "at most 1000000, got 1e+308");
}

TEST_F(SceneValidation, APointGoalOnALatticeAboveTheMappedLimitLoadsAndAWalkTooLongIsRefused) {
    // 3000 x 3000 = 9e6 vertices, above the 2^22 whose cells a scene maps at load: the lattice loads
    // with its cells computed on first ask (tests/scene/lazy_cells_test.cpp), and the point goal's
    // vertices are found by the pruned walk (tests/scene/point_goal_walk_test.cpp). Under a limit of
    // 1,000 vertices the walk may visit 16,000 settings, fewer than lie within reach of the goal cell:
    // refused, naming the lattice, the limit and what to do instead.
    const std::string big = edited("graph: {type: sheets}", "graph: {type: lattice, steps: [3000, 3000]}");
    const Scene s = Scene::fromYaml(big, "big.yaml");
    EXPECT_FALSE(s.cellsEnumerated());
    EXPECT_FALSE(s.goalVertices().empty());
    SceneLoadOptions small;
    small.maxGraphVertices = 1000;
    std::string m;
    try {
        Scene::fromYaml(big, "big.yaml", small);
    } catch (const InputError& e) {
        m = e.what();
    }
    EXPECT_MENTIONS(m, "graph.steps");
    EXPECT_MENTIONS(m, "[3000, 3000]");
    EXPECT_MENTIONS(m, "9e+06");
    EXPECT_MENTIONS(m, "larger than the 1000 ");
    EXPECT_MENTIONS(m, "more than 16000 joint settings lie within the chain's reach of the goal");
    EXPECT_MENTIONS(m, "goal: {joints: [...]}");
    // 1 step everywhere would not move at all.
    const std::string one = errorOf(edited("graph: {type: sheets}", "graph: {type: lattice, steps: [1, 1]}"));
    EXPECT_MENTIONS(one, "graph.steps");
    EXPECT_MENTIONS(one, "1 step");
}

TEST_F(SceneValidation, ALowerGraphLimitOfTheLoadOptionsIsHonouredAndNamed) {
    // The base scene's double sheet over 20 x 20 cells may hold 800 vertices: refused under a limit
    // of 799, loaded under 800; a lattice of 30 x 30 = 900 loads under 899 with its cells computed on
    // first ask, its point goal's vertices those of the load-time map.
    SceneLoadOptions tight;
    tight.maxGraphVertices = 799;
    try {
        Scene::fromYaml(kBase, "tight.yaml", tight);
        ADD_FAILURE() << "a sheet graph of up to 800 vertices loaded under a limit of 799";
    } catch (const InputError& e) {
        EXPECT_MENTIONS(std::string(e.what()), "graph too large");
        EXPECT_MENTIONS(std::string(e.what()), "more than the 799 vertices");
    }
    tight.maxGraphVertices = 800;
    EXPECT_NO_THROW(Scene::fromYaml(kBase, "tight.yaml", tight));
    tight.maxGraphVertices = 899;
    const std::string lattice = edited("graph: {type: sheets}", "graph: {type: lattice, steps: [30, 30]}");
    const Scene lazy = Scene::fromYaml(lattice, "tight.yaml", tight);
    EXPECT_FALSE(lazy.cellsEnumerated());
    const Scene eager = Scene::fromYaml(lattice, "tight.yaml");
    EXPECT_TRUE(eager.cellsEnumerated());
    EXPECT_FALSE(eager.goalVertices().empty());
    EXPECT_EQ(lazy.goalVertices(), eager.goalVertices());
}

TEST_F(SceneValidation, SheetsNeedAPlanarTwoOrThreeLinkArm) {
    const std::string link = "    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}\n";
    const std::string m = errorOf(
        edited("start: [1.0, 0.5]", "start: [1.0, 0.5, 0, 0]", edited("obstacles:\n", link + link + "obstacles:\n")));
    EXPECT_MENTIONS(m, "graph");
    EXPECT_MENTIONS(m, "sheets needs a 2- or 3-link planar arm");
}

TEST_F(SceneValidation, APlanarBaseOffThePlaneAndAnArmWithoutGeometry) {
    std::string m = errorOf(edited("type: planar\n", "type: planar\n  base: {xyz: [0, 0, 1]}\n"));
    EXPECT_MENTIONS(m, "arm.base");
    EXPECT_MENTIONS(m, "z = 0 plane");
    std::string bare = kBase;
    for (std::size_t at = bare.find(", geometry: [{type: capsule, radius: 0.2}]"); at != std::string::npos;
         at = bare.find(", geometry: [{type: capsule, radius: 0.2}]"))
        bare.erase(at, std::string(", geometry: [{type: capsule, radius: 0.2}]").size());
    m = errorOf(bare);
    EXPECT_MENTIONS(m, "arm: no link has a geometry");
}

TEST_F(SceneValidation, ShapeMistakes) {
    std::string m = errorOf(edited("size: [1, 1, 2]", "size: [1, 0, 2]"));
    EXPECT_MENTIONS(m, "obstacles[0].size[1]");
    EXPECT_MENTIONS(m, "got 0");
    m = errorOf(edited("type: box, name: block", "type: capsule, name: block"));
    EXPECT_MENTIONS(m, "obstacles[0].type");
    EXPECT_MENTIONS(m, "\"capsule\"");
    m = errorOf(edited("{type: capsule, radius: 0.2}", "{type: capsule, radius: 0.2, from: [0, 0, 0]}"));
    EXPECT_MENTIONS(m, "arm.links[0].geometry[0].to");
    m = errorOf(edited("xyz: [7, 0, 0]", "xyz: [7, 0]"));
    EXPECT_MENTIONS(m, "obstacles[0].xyz");
    EXPECT_MENTIONS(m, "expected 3 entries, got 2");
}

TEST_F(SceneValidation, ACapsuleOnTheScaraToolNeedsItsEnds) {
    const std::string m = errorOf(R"(arm:
  type: scara
  links:
    - {length: 0.4, limits: [-2, 2]}
    - {length: 0.3, limits: [-2.5, 2.5]}
    - {limits: [-0.4, 0]}
    - {continuous: true, geometry: [{type: capsule, radius: 0.03}]}
task_grid: {center: [0, 0], cells: [14, 14], cell_size: 0.1}
graph: {type: sheets}
start: [0, 1, -0.4, 0]
)");
    EXPECT_MENTIONS(m, "arm.links[3].geometry[0]");
    EXPECT_MENTIONS(m, "give from: [x, y, z] and to: [x, y, z]");
    // Named once: the message is not wrapped twice.
    EXPECT_EQ(m.find("scene.yaml"), m.rfind("scene.yaml")) << m;
}

TEST_F(SceneValidation, SerialJointMistakes) {
    const std::string serial = R"(arm:
  type: serial
  joints:
    - {name: pan, axis: [0, 0, 1], limits: [-2, 2], geometry: [{type: capsule, radius: 0.05}]}
    - {name: lift, axis: [0, 1, 0], origin: {xyz: [0, 0, 0.3]}, limits: [-2, 2], geometry: [{type: capsule, radius: 0.05}]}
  tool: {xyz: [0, 0, 0.4]}
task_grid: {center: [0, 0], cells: [10, 10], cell_size: 0.1}
graph: {type: lattice, steps: [9, 9]}
start: [0, 0]
)";
    const Scene ok = Scene::load(write(serial));
    EXPECT_EQ(ok.dof(), 2);
    EXPECT_EQ(ok.jointNames(), (std::vector<std::string>{"pan", "lift"}));
    EXPECT_NEAR(ok.toolPoint(Eigen::Vector2d(0, 0)).z(), 0.7, 1e-12);

    std::string m = errorOf(edited("axis: [0, 1, 0]", "axis: [0, 0, 0]", serial));
    EXPECT_MENTIONS(m, "arm.joints[1].axis");
    // An axis whose norm overflows: refused by its size, not normalised to nothing.
    const std::string huge = errorOf(edited("axis: [0, 1, 0]", "axis: [1e200, 0, 0]", serial));
    EXPECT_MENTIONS(huge, "arm.joints[1].axis[0]");
    EXPECT_MENTIONS(huge, "magnitude at most 1000000, got 1e+200");
    EXPECT_MENTIONS(m, "zero length");
    m = errorOf(edited("{name: pan,", "{name: pan, type: spherical,", serial));
    EXPECT_MENTIONS(m, "arm.joints[0].type");
    EXPECT_MENTIONS(m, "\"spherical\"");
    m = errorOf(edited("{name: pan,", "{name: pan, type: prismatic, continuous: true,", serial));
    EXPECT_MENTIONS(m, "arm.joints[0].continuous");
    m = errorOf(edited("graph: {type: lattice, steps: [9, 9]}", "graph: {type: sheets}", serial));
    EXPECT_MENTIONS(m, "graph");
    EXPECT_MENTIONS(m, "use type: lattice");
    m = errorOf(edited("steps: [9, 9]", "steps: [9]", serial));
    EXPECT_MENTIONS(m, "graph.steps");
    m = errorOf(edited("  tool: {xyz: [0, 0, 0.4]}", "  tool: {xyz: [0, 0, 0.4], size: 3}", serial));
    EXPECT_MENTIONS(m, "arm.tool");
    EXPECT_MENTIONS(m, "unknown key \"size\"");
}

TEST_F(SceneValidation, AMissingSceneFileIsAnInputError) {
    const std::string missing = (dir_ / "nothere.yaml").string();
    try {
        Scene::load(missing);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_MENTIONS(std::string(e.what()), missing);
    }
}

}  // namespace
