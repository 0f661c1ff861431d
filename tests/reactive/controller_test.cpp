// The whole controller (thesis ch. 3.4): the force sensor on a real FCL contact, the layers together
// on the bundled scenes and on 100 random bucket layouts, judged by the cell-grid oracle.
#include <gtest/gtest.h>

#include "common/ParallelCases.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/reactive/Calcforce.h"
#include "sensorplan/reactive/ForceSensor.h"
#include "sensorplan/reactive/Halt.h"
#include "sensorplan/reactive/ReactiveController.h"
#include "sensorplan/reactive/ReactiveOracle.h"
#include "sensorplan/reactive/ToolMotion.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {
namespace {

const std::string kData = SENSORPLAN_DATA_DIR;

/// A SCARA scene like environments/scara-buckets.yaml with the given obstacles (YAML list items).
std::string scaraScene(const std::string& obstacles, const std::string& extra = "") {
    return "name: reactive-test\n"
           "arm:\n"
           "  type: scara\n"
           "  base: {xyz: [0, 0, 0.55]}\n"
           "  links:\n"
           "    - {name: upper_arm, length: 0.50, limits: [-2.2, 2.2]}\n"
           "    - {name: forearm, length: 0.40, limits: [-2.6, 2.6]}\n"
           "    - {name: quill, limits: [-0.45, 0.0]}\n"
           "    - {name: tool, continuous: true, geometry: [{type: sphere, name: tool_ball, radius: 0.04}]}\n" +
           extra +
           "obstacles:\n"
           "  - {type: box, name: floor, size: [2.0, 2.0, 0.02], xyz: [0, 0, -0.01]}\n" +
           obstacles +
           "task_grid: {center: [0, 0], cells: [18, 18], cell_size: 0.1, z: 0.10, height_tolerance: 0.01}\n"
           "graph: {type: sheets}\n"
           "start: [2.0, 0.9, -0.45, 0]\n";
}

/// A positive number from the environment variable @p name, else @p fallback: scripts/reactive_sweep.sh
/// runs the random layouts at the lab's rate and in larger numbers than the suite does.
double fromEnvironment(const char* name, double fallback) {
    const char* v = std::getenv(name);
    const double x = v ? std::atof(v) : 0.0;
    return x > 0.0 ? x : fallback;
}

/// The tests' controller: 20 Hz (5 mm a step) instead of the lab's 300 Hz, to stay fast
/// (SENSORPLAN_REACTIVE_RATE overrides it).
ReactiveOptions testOptions(std::uint64_t seed) {
    ReactiveOptions o;
    o.controlRate = fromEnvironment("SENSORPLAN_REACTIVE_RATE", 20.0);
    o.seed = seed;
    o.sensor.seed = seed;
    return o;
}

struct Judged {
    ReactiveResult result;
    ReactiveReachability oracle;
};

Judged runAndJudge(const Scene& scene, const ReactiveOptions& options) {
    Judged j{ReactiveController(scene, options).run(), reactiveReachability(scene)};
    return j;
}

/// Every reachable cell visited, nothing else; ended by the door counter.
void expectComplete(const Judged& j, const std::string& what) {
    EXPECT_EQ(j.result.terminatedBy, "doors") << what;
    EXPECT_EQ(j.result.coveredCells, j.oracle.cells) << what;
    for (std::size_t c = 0; c < j.oracle.reached.size(); ++c)
        EXPECT_EQ(j.result.visits[c] > 0, j.oracle.reached[c] != 0) << what << ": cell " << c;
}

// Setup: the tool ball (r = 0.04) pressed 2 mm into a box face that faces +x; stiffness 2000 N/m, no noise.
// Expect: a 4 N force along +x (away from the box): Calcforce calls it a contact, Halt halts and then
// retreats along +x.
GTEST_TEST(ReactiveAvoid, AContactGivesAForceAwayFromTheObstacleAndHaltRetreatsAlongIt) {
    const Scene scene =
        Scene::fromYaml(scaraScene("  - {type: box, name: wall, size: [0.2, 0.6, 0.3], xyz: [0.3, 0.0, 0.15]}\n"),
                        kData + "/reactive-test.yaml");
    const ToolMotion motion(*scene.scaraArm(), Eigen::Vector4d(scene.start()));
    // The box's +x face is at x = 0.4; the ball's centre at 0.438 is 2 mm inside.
    const std::optional<Eigen::Vector4d> q = motion.solve(Eigen::Vector2d(0.438, 0.0));
    ASSERT_TRUE(q);
    ForceSensorOptions o;
    o.noise = 0.0;
    ForceSensor sensor(scene.world(), o);
    const ForceReading r = sensor.read(Eigen::VectorXd(*q));
    EXPECT_NEAR(r.depth, 0.002, 2e-4);
    EXPECT_NEAR(r.force.x(), 4.0, 0.4);
    EXPECT_NEAR(r.force.y(), 0.0, 1e-6);
    Halt halt(2);
    const Force f = Calcforce(1.0).step(r.force);
    EXPECT_TRUE(f.contact);
    EXPECT_TRUE(halt.step(f).halt);
    const HaltOutput next = halt.step(Calcforce(1.0).step(Eigen::Vector3d::Zero()));
    ASSERT_TRUE(next.away);
    EXPECT_GT(next.away->x(), 0.99);
    // Free space: only the noise.
    const std::optional<Eigen::Vector4d> away = motion.solve(Eigen::Vector2d(0.6, 0.0));
    ASSERT_TRUE(away);
    EXPECT_EQ(sensor.read(Eigen::VectorXd(*away)).touching, 0);
}

// Setup: the tool ball 2, 5 and 20 mm into the +x face of a wall, once a box, once the same wall as
// a mesh (meshes/box.stl scaled to 0.2 x 0.6 x 0.3 m: FCL reports mesh contacts with the other sign).
// Expect: the same force from both, stiffness * depth along +x (away from the wall).
GTEST_TEST(ReactiveAvoid, AMeshWallPushesLikeABoxWall) {
    const std::string file = kData + "/reactive-test.yaml";
    const Scene box = Scene::fromYaml(
        scaraScene("  - {type: box, name: wall, size: [0.2, 0.6, 0.3], xyz: [0.3, 0.0, 0.15]}\n"), file);
    const Scene mesh = Scene::fromYaml(
        scaraScene("  - {type: mesh, name: wall, file: meshes/box.stl, scale: [0.2, 1.0, 0.75], xyz: [0.3, 0.0, "
                   "0.15]}\n"),
        file);
    const ToolMotion motion(*box.scaraArm(), Eigen::Vector4d(box.start()));
    ForceSensorOptions o;
    o.noise = 0.0;
    ForceSensor a(box.world(), o), b(mesh.world(), o);
    for (double depth : {0.002, 0.005, 0.02}) {
        const std::optional<Eigen::Vector4d> q = motion.solve(Eigen::Vector2d(0.44 - depth, 0.05));
        ASSERT_TRUE(q);
        const ForceReading ra = a.read(Eigen::VectorXd(*q)), rb = b.read(Eigen::VectorXd(*q));
        EXPECT_NEAR(ra.force.x(), 2000.0 * depth, 1e-6 + 0.05 * depth * 2000.0) << depth;
        EXPECT_NEAR(rb.force.x(), ra.force.x(), 1e-6 + 0.05 * depth * 2000.0) << depth;
        EXPECT_NEAR(rb.force.y(), 0.0, 1e-6);
        EXPECT_NEAR(rb.depth, depth, 1e-4);
    }
}

// Setup: the bundled buckets scene (fig. 3-4) at 20 Hz.
// Expect: every reachable cell visited, ended by the door counter; contacts felt; Plan suppressed
// Wander on every moving step and Deciding suppressed Halt's heading on the retreats.
GTEST_TEST(ReactiveRun, TheBucketsSceneIsCoveredAndEndsByTheDoorCounter) {
    const Scene scene = Scene::load(kData + "/scara-buckets.yaml");
    const Judged j = runAndJudge(scene, testOptions(1));
    expectComplete(j, "scara-buckets");
    EXPECT_GT(j.result.contacts, 0u);
    EXPECT_GT(j.result.wanderSuppressed, 0u);
    EXPECT_GT(j.result.avoidSuppressed, 0u);
    std::cout << "scara-buckets: " << j.result.coveredCells << " cells, max visits " << j.result.maxVisits
              << ", contacts " << j.result.contacts << ", steps " << j.result.controlSteps << "\n";
}

// Setup: the bundled empty scene (fig. 3-3).
// Expect: complete coverage by the door counter without a single contact.
GTEST_TEST(ReactiveRun, TheEmptySceneIsCoveredWithoutContact) {
    const Scene scene = Scene::load(kData + "/scara-empty.yaml");
    const Judged j = runAndJudge(scene, testOptions(1));
    expectComplete(j, "scara-empty");
    EXPECT_EQ(j.result.contacts, 0u);
}

/// Four buckets (meshes/bucket.stl at 0.8 scale) at random places within the arm's reach, apart
/// from each other and from the start, such that no cell centre lies within 3 mm of a grown
/// bucket's edge (where noise would decide whether the centre is free).
struct Layout {
    std::string obstacles;  ///< the buckets, as YAML list items
    Scene scene;
};

Layout randomLayout(std::mt19937_64& rng, const Scene& empty) {
    const ToolMotion motion(*empty.scaraArm(), Eigen::Vector4d(empty.start()));
    const Eigen::Vector2d start = motion.tool(Eigen::Vector4d(empty.start()));
    std::uniform_real_distribution<double> radius(0.3, 0.8), angle(-3.14159, 3.14159);
    for (;;) {
        std::vector<Eigen::Vector2d> at;
        while (at.size() < 4) {
            const double r = radius(rng), a = angle(rng);
            const Eigen::Vector2d p(r * std::cos(a), r * std::sin(a));
            bool ok = (p - start).norm() > 0.3;
            for (const Eigen::Vector2d& b : at) ok = ok && (p - b).norm() > 0.45;
            if (ok) at.push_back(p);
        }
        std::ostringstream yaml;
        for (std::size_t i = 0; i < at.size(); ++i)
            yaml << "  - {type: mesh, name: bucket_" << i << ", file: meshes/bucket.stl, scale: 0.8, xyz: ["
                 << at[i].x() << ", " << at[i].y() << ", 0]}\n";
        Scene scene = Scene::fromYaml(scaraScene(yaml.str()), kData + "/reactive-random.yaml");
        const auto freeAt = [&](const Eigen::Vector2d& p) {
            const std::optional<Eigen::Vector4d> q = motion.solve(p);
            return q && !scene.world().contact(Eigen::VectorXd(*q));
        };
        bool clear = true;
        const TaskGrid& g = scene.taskGrid();
        for (std::size_t c = 0; c < g.cellCount() && clear; ++c) {
            const Eigen::Vector2d p = g.center(c);
            const Eigen::Vector2d* nearest = &at[0];
            for (const Eigen::Vector2d& b : at)
                if ((b - p).norm() < (*nearest - p).norm()) nearest = &b;
            const Eigen::Vector2d out = (p - *nearest).normalized() * 0.003;
            if (!motion.solve(p + out) || !motion.solve(p - out)) continue;
            clear = freeAt(p + out) == freeAt(p - out);
        }
        if (clear) return Layout{yaml.str(), std::move(scene)};
    }
}

// Setup: 100 random layouts of four buckets (seeded), each run at 20 Hz with its own seed
// (SENSORPLAN_REACTIVE_LAYOUTS and SENSORPLAN_REACTIVE_RATE change both, for scripts/reactive_sweep.sh).
// Expect: in every one, every reachable cell is visited (and no other) and the run ends by the door
// counter. Prints the histogram of visits per cell over the runs.
GTEST_TEST(ReactiveRun, HundredRandomBucketLayoutsAreCoveredAndEndByTheDoorCounter) {
    const std::size_t layoutCount = static_cast<std::size_t>(fromEnvironment("SENSORPLAN_REACTIVE_LAYOUTS", 100));
    const Scene empty = Scene::load(kData + "/scara-empty.yaml");
    std::vector<Layout> layouts;
    std::mt19937_64 rng(20261218);
    for (std::size_t i = 0; i < layoutCount; ++i) layouts.push_back(randomLayout(rng, empty));
    std::mutex m;
    std::vector<std::uint64_t> histogram(8, 0);
    std::atomic<int> byDoors{0}, complete{0};
    testing::forEachCase(layoutCount, [&](std::size_t i) {
        const Judged j = runAndJudge(layouts[i].scene, testOptions(i + 1));
        expectComplete(j, "layout " + std::to_string(i) + ":\n" + layouts[i].obstacles);
        byDoors += j.result.terminatedBy == "doors" ? 1 : 0;
        complete += j.result.coveredCells == j.oracle.cells ? 1 : 0;
        std::lock_guard<std::mutex> lock(m);
        for (std::uint32_t v : j.result.visits)
            if (v > 0) ++histogram[std::min<std::size_t>(v, histogram.size() - 1)];
    });
    std::cout << layoutCount << " random layouts at " << testOptions(1).controlRate << " Hz: " << byDoors
              << " ended by doors, " << complete << " covered == reachable; visits per cell:";
    for (std::size_t v = 1; v < histogram.size(); ++v) std::cout << ' ' << v << "x " << histogram[v];
    std::cout << "\n";
}

// Setup: layers 2 (Avoid + Wander) on the buckets scene for 3000 steps, twice with seed 5, once with 6.
// Expect: the tool wanders (it moves, enters several cells) without a plan; the same seed repeats the
// path, another seed does not; nothing suppressed Wander.
GTEST_TEST(ReactiveRun, WanderAloneMovesTheToolAndIsSeeded) {
    const Scene scene = Scene::load(kData + "/scara-buckets.yaml");
    ReactiveOptions o = testOptions(5);
    o.layers = 2;
    o.maxSteps = 3000;
    const ReactiveResult a = ReactiveController(scene, o).run();
    const ReactiveResult b = ReactiveController(scene, o).run();
    o.seed = 6;
    const ReactiveResult c = ReactiveController(scene, o).run();
    EXPECT_EQ(a.terminatedBy, "layers");
    EXPECT_EQ(a.controlSteps, 3000u);
    EXPECT_GT(a.pathLength, 1.0);
    EXPECT_GT(a.coveredCells, 5u);
    EXPECT_EQ(a.wanderSuppressed, 0u);
    EXPECT_EQ(a.toolPath, b.toolPath);
    EXPECT_NE(a.toolPath, c.toolPath);
}

// Setup: scenes the controller cannot run: a planar arm, a SCARA with geometry on link 1, an
// obstacle on the centre of the start's cell.
// Expect: InputError naming the file and the field.
GTEST_TEST(ReactiveRun, RefusesScenesItCannotRunNamingFileAndField) {
    const std::string file = kData + "/reactive-bad.yaml";
    const Scene planar = Scene::load(kData + "/2link-boxes.yaml");
    try {
        ReactiveController c(planar);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("2link-boxes.yaml: arm.type: planar"), std::string::npos) << e.what();
    }
    std::string text = scaraScene("");
    const std::string linkLine = "    - {name: upper_arm, length: 0.50, limits: [-2.2, 2.2]}\n";
    text.replace(text.find(linkLine), linkLine.size(),
                 "    - {name: upper_arm, length: 0.50, limits: [-2.2, 2.2], geometry: [{type: capsule, radius: "
                 "0.02}]}\n");
    const Scene linked = Scene::fromYaml(text, file);
    try {
        ReactiveController c(linked);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("reactive-bad.yaml: arm.links[0].geometry"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(reactiveReachability(linked), InputError);
    // A 1 cm ball on the start cell's centre (-0.55, 0.55); the start's tool (-0.596, 0.550) is clear of it.
    const Scene blocked =
        Scene::fromYaml(scaraScene("  - {type: sphere, name: pebble, radius: 0.01, xyz: [-0.55, 0.55, 0.10]}\n"), file,
                        SceneLoadOptions{false});
    try {
        ReactiveController(blocked, testOptions(1)).run();
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("reactive-bad.yaml: start: the tool cannot reach the centre of its start "
                                             "cell (3, 14)"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace sensorplan
