// OMPL's path simplifier on the sensor-based planners' returned paths (issue 26, item 3): OMPL's
// constrained-planning maze images (bench/data/mazes), planned on as the torus they are drawn for
// (SO2 x SO2 over the pixels, a state valid when its pixel is not black, motions checked every
// pixel, start the red pixel, goal the green one). Per maze and planner (OSP, PDFS at default settings):
// the returned path (straight runs merged: states at turns only) and the same path with a state at
// every lattice vertex (what the planners returned before the merging: each merged segment cut at
// the lattice spacing), each timed under SimpleSetup::simplifySolution(10) and
// PathSimplifier::simplifyMax(), with the path checked afterwards. A dense run that has not finished
// after CAP seconds (it runs in a child process) is reported as "> CAP".
//
//   build/bin/maze_simplify [cap=60] [mazes=big,normal,thick,thin] [planners=OSP,PDFS] [steps=0 (from the space)]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/PPM.h>

#include "SimplifyTiming.h"
#include "sensorplan/cspace/JointLattice.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

#ifndef SP_MAZE_DIR
#define SP_MAZE_DIR "bench/data/mazes"
#endif

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using bench::cell;
using bench::Clock;
using bench::dense;
using bench::seconds;
using bench::timed;
using bench::Timing;

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string w; std::getline(in, w, ',');) out.push_back(w);
    return out;
}

/// The maze as the demo has it, on a torus (its left edge meets its right, its top its bottom; on
/// big.ppm the goal is reachable only across an edge): SO2 x SO2, angle -pi .. pi across the width
/// and the height.
struct Maze {
    explicit Maze(const std::string& file) {
        ppm.loadFile(file.c_str());
        auto space = std::make_shared<ob::CompoundStateSpace>();
        space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        ss = std::make_shared<og::SimpleSetup>(space);
        ss->setStateValidityChecker([this](const ob::State* s) {
            const int col = pixel(angle(s, 0), ppm.getWidth()), row = pixel(angle(s, 1), ppm.getHeight());
            const ompl::PPM::Color& c = ppm.getPixel(row, col);
            return !(c.red == 0 && c.green == 0 && c.blue == 0);
        });
        space->setup();
        // Motions checked every pixel: the compound's extent is 2 pi, a pixel 2 pi / 450.
        ss->getSpaceInformation()->setStateValidityCheckingResolution(1.0 / std::max(ppm.getWidth(), ppm.getHeight()));
        ob::ScopedState<> start(space), goal(space);
        for (unsigned row = 0; row < ppm.getHeight(); ++row)
            for (unsigned col = 0; col < ppm.getWidth(); ++col) {
                const ompl::PPM::Color& c = ppm.getPixel(static_cast<int>(row), static_cast<int>(col));
                ob::ScopedState<>* end = c.red == 255 && c.green == 0 && c.blue == 0   ? &start
                                         : c.green == 255 && c.red == 0 && c.blue == 0 ? &goal
                                                                                       : nullptr;
                if (end) {
                    (*end)[0] = (col + 0.5) / ppm.getWidth() * 2.0 * M_PI - M_PI;
                    (*end)[1] = (row + 0.5) / ppm.getHeight() * 2.0 * M_PI - M_PI;
                }
            }
        ss->setStartAndGoalStates(start, goal);
    }
    static double angle(const ob::State* s, unsigned i) {
        return s->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(i)->value;
    }
    static int pixel(double angle, unsigned size) {
        const int p = static_cast<int>(std::floor((angle + M_PI) / (2.0 * M_PI) * size));
        return std::min(std::max(p, 0), static_cast<int>(size) - 1);
    }
    ompl::PPM ppm;
    og::SimpleSetupPtr ss;
};

}  // namespace

int main(int argc, char** argv) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const double cap = argc > 1 ? std::atof(argv[1]) : 60.0;
    const std::vector<std::string> mazes = split(argc > 2 ? argv[2] : "big,normal,thick,thin");
    const std::vector<std::string> planners = split(argc > 3 ? argv[3] : "OSP,PDFS");
    const int stepsPerJoint = argc > 4 ? std::atoi(argv[4]) : 0;
    std::printf("%-7s %-5s %-8s %7s %9s %8s %7s | %-8s %13s %13s\n", "maze", "plan", "status", "solve_s", "steps",
                "returned", "dense", "path", "simplify(10)", "simplifyMax");
    for (const std::string& name : mazes) {
        Maze maze(std::string(SP_MAZE_DIR) + "/" + name + ".ppm");
        for (const std::string& plannerName : planners) {
            auto si = maze.ss->getSpaceInformation();
            std::shared_ptr<sensorplan::SensorBasedPlanner> p;
            if (plannerName == "PDFS")
                p = std::make_shared<sensorplan::PDFS>(si);
            else
                p = std::make_shared<sensorplan::OSP>(si);
            p->setStepsPerJoint(stepsPerJoint);
            maze.ss->setPlanner(p);
            maze.ss->getProblemDefinition()->clearSolutionPaths();
            maze.ss->setup();
            const auto t0 = Clock::now();
            const ob::PlannerStatus status = maze.ss->solve(120.0);
            const double solveSecs = seconds(t0);
            const std::vector<int> steps = p->latticeSteps();
            const std::string stepsText = std::to_string(steps[0]) + "x" + std::to_string(steps[1]);
            if (status != ob::PlannerStatus::EXACT_SOLUTION) {
                std::printf("%-7s %-5s %-8s %7.2f %9s (stop_reason %s)\n", name.c_str(), plannerName.c_str(), "-",
                            solveSecs, stepsText.c_str(), sensorplan::toString(p->stopReason()).c_str());
                continue;
            }
            const og::PathGeometric returned = maze.ss->getSolutionPath();
            const auto* lattice = dynamic_cast<const sensorplan::JointLattice*>(p->graph());
            const og::PathGeometric all = lattice ? dense(returned, *lattice) : returned;
            auto simplify10 = [&maze](og::PathGeometric& path) {
                // SimpleSetup::simplifySolution(10) on this path as the solution
                auto pdef = maze.ss->getProblemDefinition();
                pdef->clearSolutionPaths();
                pdef->addSolutionPath(std::make_shared<og::PathGeometric>(path));
                maze.ss->simplifySolution(10.0);
                path = maze.ss->getSolutionPath();
            };
            auto simplifyMax = [si](og::PathGeometric& path) { og::PathSimplifier(si).simplifyMax(path); };
            for (const og::PathGeometric* path : {&returned, &all}) {
                const Timing a = timed(*path, simplify10, cap);
                const Timing b = timed(*path, simplifyMax, cap);
                std::printf("%-7s %-5s %-8s %7.2f %9s %8zu %7zu | %-8s %13s %13s\n", name.c_str(), plannerName.c_str(),
                            "exact", solveSecs, stepsText.c_str(), returned.getStateCount(), all.getStateCount(),
                            path == &returned ? "returned" : "dense", cell(a).c_str(), cell(b).c_str());
                std::fflush(stdout);
            }
        }
    }
    return 0;
}
