// Example (b): OSP and PDFS beside OMPL's RRTConnect and PRM on a scene file, all through one
// SimpleSetup and one ArmValidityChecker, so the state checks are counted alike.
//
//   build/bin/compare_planners [SCENE.yaml] [SECONDS]
#include <cstdio>
#include <string>

#include <ompl/util/Console.h>

#include "sensorplan/planners/SceneSetup.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

int main(int argc, char** argv) {
    using namespace sensorplan;
    const std::string path = argc > 1 ? argv[1] : std::string(SENSORPLAN_EXAMPLE_SCENE);
    const double seconds = argc > 2 ? std::stod(argv[2]) : 5.0;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try {
        const Scene scene = Scene::load(path);
        std::printf("%s\n%-11s %-16s %10s %13s %12s\n", scene.name().c_str(), "planner", "status", "time_ms",
                    "state_checks", "path_length");
        for (const char* name : {"OSP", "PDFS", "RRTConnect", "PRM"}) {
            OmplScene problem = makeOmplScene(scene);  // a fresh problem per planner
            problem.setup->setPlanner(makePlanner(name, problem, scene));
            const auto status = problem.setup->solve(seconds);
            const bool ok = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
            const bool unreachable = status == SensorBasedPlanner::kUnreachableStatus;
            std::printf("%-11s %-16s %10.2f %13llu %12.2f\n", name,
                        ok            ? "solved"
                        : unreachable ? "unreachable"
                                      : status.asString().c_str(),
                        1000.0 * problem.setup->getLastPlanComputationTime(),
                        static_cast<unsigned long long>(problem.checker->stateChecks()),
                        ok ? problem.setup->getSolutionPath().length() : 0.0);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "compare_planners: %s\n", e.what());
        return 2;
    }
    return 0;
}
