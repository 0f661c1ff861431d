// OMPL's path simplifier on the sensor-based planners' returned paths on the KinematicChain "horn"
// (environments/horn-N.yaml, the chain of docs/BENCHMARKS.md: N SO2 joints, the scene's lattice and
// motion validator, as `sensorplan benchmark` poses it). Per scene and planner: the returned path
// (straight runs merged) and the same path with a state at every lattice vertex (as before the
// merging), each timed under SimpleSetup::simplifySolution(10) and PathSimplifier::simplifyMax(),
// in a child process capped at CAP seconds, the simplified path checked afterwards.
//
//   build/bin/chain_simplify [cap=60] [links=2,3,4,5] [planners=OSP,PDFS] [environments=environments]
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "SimplifyTiming.h"
#include "sensorplan/planners/SceneSetup.h"
#include "sensorplan/scene/Scene.h"

int main(int argc, char** argv) {
    using namespace bench;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const double cap = argc > 1 ? std::atof(argv[1]) : 60.0;
    auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::stringstream in(s);
        for (std::string w; std::getline(in, w, ',');) out.push_back(w);
        return out;
    };
    const std::vector<std::string> links = split(argc > 2 ? argv[2] : "2,3,4,5");
    const std::vector<std::string> planners = split(argc > 3 ? argv[3] : "OSP,PDFS");
    const std::string dir = argc > 4 ? argv[4] : "environments";
    std::printf("%-7s %-5s %-8s %7s %8s %7s | %-8s %13s %13s\n", "scene", "plan", "status", "solve_s", "returned",
                "dense", "path", "simplify(10)", "simplifyMax");
    for (const std::string& n : links) {
        const std::string name = "horn-" + n;
        const sensorplan::Scene scene = sensorplan::Scene::load(dir + "/" + name + ".yaml");
        for (const std::string& plannerName : planners) {
            const sensorplan::OmplScene problem = sensorplan::makeOmplScene(scene);
            og::SimpleSetup& ss = *problem.setup;
            const ob::PlannerPtr planner = sensorplan::makePlanner(plannerName, problem, scene);
            ss.setPlanner(planner);
            ss.setup();
            const auto t0 = Clock::now();
            const ob::PlannerStatus status = ss.solve(30.0);
            const double solveSecs = seconds(t0);
            if (status != ob::PlannerStatus::EXACT_SOLUTION) {
                std::printf("%-7s %-5s %-8s %7.2f\n", name.c_str(), plannerName.c_str(), "-", solveSecs);
                continue;
            }
            const og::PathGeometric returned = ss.getSolutionPath();
            // The scene's lattice spans its active joints: every joint of a horn.
            const sensorplan::JointLattice* lattice =
                scene.activeJoints().size() == static_cast<std::size_t>(scene.dof()) ? scene.lattice() : nullptr;
            const og::PathGeometric all = lattice ? dense(returned, *lattice) : returned;
            const auto si = ss.getSpaceInformation();
            auto simplify10 = [&ss](og::PathGeometric& path) {
                auto pdef = ss.getProblemDefinition();
                pdef->clearSolutionPaths();
                pdef->addSolutionPath(std::make_shared<og::PathGeometric>(path));
                ss.simplifySolution(10.0);
                path = ss.getSolutionPath();
            };
            auto simplifyMax = [si](og::PathGeometric& path) { og::PathSimplifier(si).simplifyMax(path); };
            for (const og::PathGeometric* path : {&returned, &all}) {
                const Timing a = timed(*path, simplify10, cap);
                const Timing b = timed(*path, simplifyMax, cap);
                std::printf("%-7s %-5s %-8s %7.2f %8zu %7zu | %-8s %13s %13s\n", name.c_str(), plannerName.c_str(),
                            "exact", solveSecs, returned.getStateCount(), all.getStateCount(),
                            path == &returned ? "returned" : "dense", cell(a).c_str(), cell(b).c_str());
                std::fflush(stdout);
            }
        }
    }
    return 0;
}
