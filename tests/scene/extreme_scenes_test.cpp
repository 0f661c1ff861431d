// The property of issue 14: on random scenes with extreme but accepted values (motion resolution at
// both ends of its range, arms from centimetres to kilometres, bases far out, obstacles from
// millimetres to Scene::kMaxSize), every solution path a planner reports passes
// PathGeometric::check() at a resolution ten times finer than the scene's.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "common/ParallelCases.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/planners/ArmMotionValidator.h"
#include "sensorplan/planners/JointSpaceMapping.h"
#include "sensorplan/planners/SceneSetup.h"

namespace sensorplan {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

double logUniform(std::mt19937& rng, double lo, double hi) {
    return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

/// A 2-link planar arm scene drawn from @p rng; @p res is its motion resolution. Obstacles thinner
/// than what a motion check at @p res can see (the tool sweeps up to sqrt(2) R res between checked
/// states, R the reach) are put out of reach: a discretely checked path may pass through those by
/// design, and that is no failure of the checks.
std::string randomScene(std::mt19937& rng, double res) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double s = logUniform(rng, 0.01, 1000.0);  // the arm's size, m
    const double l1 = s * (0.5 + 0.5 * u(rng)), l2 = s * (0.5 + 0.5 * u(rng)), reach = l1 + l2;
    // The joints' range: narrow at a fine resolution, so that checking a path at a tenth of it stays cheap.
    const double w = std::min(2.0, 2000.0 * res);
    const double bx = (u(rng) < 0.5 ? 1 : -1) * logUniform(rng, 1.0, 1e5), by = 1e5 * (u(rng) - 0.5);
    const double seen = 3.0 * std::sqrt(2.0) * reach * res;  // thinner than this: out of reach
    std::ostringstream y;
    y.precision(17);
    y << "arm:\n  type: planar\n  base: {xyz: [" << bx << ", " << by << ", 0]}\n  links:\n";
    for (double l : {l1, l2})
        y << "    - {length: " << l << ", limits: [" << -w / 2 << ", " << w / 2
          << "], geometry: [{type: capsule, radius: " << s * logUniform(rng, 1e-4, 0.05) << "}]}\n";
    y << "obstacles:\n";
    for (int k = 0; k < 4; ++k) {
        const double size = std::min(Scene::kMaxSize, logUniform(rng, 1e-3 * s, 3.0 * reach));
        const double angle = 6.283185307179586 * u(rng);
        const double distance = size < seen ? reach + size + s : (0.3 + 1.2 * u(rng)) * reach;
        y << "  - {type: box, size: [" << size << ", " << size << ", " << size << "], xyz: ["
          << bx + distance * std::cos(angle) << ", " << by + distance * std::sin(angle) << ", 0]}\n";
    }
    y << "task_grid: {center: [" << bx << ", " << by << "], cells: [4, 4], cell_size: " << reach / 2 << "}\n"
      << "graph: {type: lattice, steps: 9}\n"
      << "motion: {resolution: " << res << "}\n"
      << "start: [" << -w / 2 * u(rng) << ", " << -w / 2 * u(rng) << "]\n"
      << "goal: {joints: [" << w / 2 * u(rng) << ", " << w / 2 * u(rng) << "]}\n";
    return y.str();
}

// Setup: 24 random scenes (resolution 1e-4, 1 and log-uniform between, cycling), each planned with
// OSP and RRTConnect; scenes the loader refuses (start or goal in collision) are drawn again. Expect
// every EXACT_SOLUTION path to pass check() with the space's resolution divided by ten, with at
// least as many state checks as the path's length at that resolution requires; and solutions on
// most scenes (the property is not vacuous).
GTEST_TEST(ExtremeScenes, EverySolutionPassesAFinerCheck) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::mt19937 rng(20261223);
    const double resolutions[] = {Scene::kMinResolution, Scene::kMaxResolution, 0.0};
    // The scenes are drawn and loaded in order (a refused one is drawn again from the same
    // sequence); their plans and checks, independent of one another, run on every hardware thread.
    std::vector<Scene> scenes;
    std::vector<std::string> texts;
    std::vector<double> scales;
    for (int i = 0; i < 24; ++i) {
        const double res = resolutions[i % 3] > 0 ? resolutions[i % 3] : logUniform(rng, 1e-4, 1.0);
        std::optional<Scene> scene;
        std::string text;
        for (int attempt = 0; attempt < 20 && !scene; ++attempt) {
            text = randomScene(rng, res);
            try {
                scene.emplace(Scene::fromYaml(text, "random.yaml"));
            } catch (const InputError&) {
            }
        }
        ASSERT_TRUE(scene.has_value()) << "no accepted scene at resolution " << res << ", last:\n" << text;
        scenes.push_back(std::move(*scene));
        texts.push_back(text);
        scales.push_back(res);
    }
    std::atomic<int> solved{0};
    const char* planners[] = {"OSP", "RRTConnect"};
    testing::forEachCase(2 * scenes.size(), [&](std::size_t k) {
        const Scene& scene = scenes[k / 2];
        const std::string& text = texts[k / 2];
        const double res = scales[k / 2];
        const char* planner = planners[k % 2];
        OmplScene problem = makeOmplScene(scene);
        problem.setup->setPlanner(makePlanner(planner, problem, scene));
        if (problem.setup->solve(0.5) != ob::PlannerStatus::EXACT_SOLUTION) return;
        ++solved;
        const og::PathGeometric& path = problem.setup->getSolutionPath();
        ASSERT_TRUE(path.check()) << planner << " at the scene's resolution:\n" << text;
        // The same path checked by a motion validator at a tenth of the scene's resolution (OMPL's
        // check, then segment by segment through the world, whose motionSteps says how many states
        // that is: at least each segment's largest joint change over the step).
        const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
        const double step = scene.resolution() / 10;
        si->setMotionValidator(std::make_shared<ArmMotionValidator>(si, scene.sharedWorld(), step));
        EXPECT_TRUE(path.check()) << planner << " at a tenth of the resolution " << res << ":\n" << text;
        const JointSpaceMapping mapping(si->getStateSpace());
        double needed = 0, checked = 0;
        for (std::size_t j = 1; j < path.getStateCount(); ++j) {
            const Eigen::VectorXd q0 = mapping.toVector(path.getState(j - 1)), q1 = mapping.toVector(path.getState(j));
            needed += std::floor((q1 - q0).cwiseAbs().maxCoeff() / step);
            checked += static_cast<double>(scene.world().motionSteps(q0, q1, step));
            EXPECT_TRUE(scene.world().motionFree(q0, q1, step)) << planner << " segment " << j << ":\n" << text;
        }
        EXPECT_GE(checked, needed) << planner << ":\n" << text;
    });
    EXPECT_EQ(scenes.size(), 24u);
    EXPECT_GE(solved.load(), 24) << "too few solutions for the property to say much";
}

}  // namespace
}  // namespace sensorplan
