// The sensor-based planners at their default settings (steps_per_joint = 0: the lattice from the
// space) on SE2, Dubins and Reeds-Shepp problems like OMPL's demos, beside RRTConnect (issue 26
// item 2). Problems: OMPL's GeometricCarPlanning "easy" (18 x 18, a wall at 5 <= x <= 13 with a
// passage 8.5 < y < 9.5, validity resolution 0.005) and a 10 x 10 room with three boxes; turning
// radius 1. Per problem, space and planner: solved runs, median CPU time, median raw path length
// (the space's distance over the returned path, before any simplification), and whether every
// returned path passed PathGeometric::check() and checkMotion(a, b) segment by segment in the
// direction travelled. Runs interleave the planners; CPU time of the run's process, also for the limit.
// Every run is a child process of its own (fork): Debian's OMPL 1.5.2 asserts inside its Dubins
// formulas (DubinsStateSpace.cpp dubinsLSL, dubinsRSR, dubinsRSL: "... DUBINS_EPS" failed) on some pairs RRTConnect
// samples, which aborts the process; such a run counts as not solved and the crashes column says how
// many runs ended so.
//
//   build/bin/se2_defaults [runs=3] [limit=10] [spaces=SE2,Dubins,ReedsShepp] [planners=RRTConnect,OSP,PDFS]
//
// Environment: SE2_DEFAULTS_INFO=1 shows OMPL's information messages; SE2_DEFAULTS_SPLIT=1 writes
// each run's setup and total CPU time and the lattice's steps to stderr; SE2_DEFAULTS_MARKING=kind
// sets the sensor-based planners' `marking` (measuring the markers, no longer default settings);
// SE2_DEFAULTS_RADIUS=r gives Dubins and Reeds-Shepp that turning radius (1 unless set: a radius
// large or small against the worlds, docs/PERFORMANCE.md "A small world for a large radius");
// SE2_DEFAULTS_PROBLEMS=car-easy,room-3-boxes,small-3-boxes runs those problems only (the last one
// only when named).
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Box {
    double x0, y0, x1, y1;
};

struct ProblemSpec {
    std::string name;
    double side;                 // bounds [0, side]^2
    std::vector<Box> obstacles;  // closed boxes
    double resolution;           // validity-checking resolution (0: OMPL's default)
    double start[3], goal[3];
};

std::vector<ProblemSpec> problems() {
    const double pi = 3.14159265358979323846;
    // The demo's wall: blocked where 5 <= x <= 13 unless 8.5 < y < 9.5.
    ProblemSpec car{"car-easy", 18, {{5, 0, 13, 8.5}, {5, 9.5, 13, 18}}, 0.005, {1, 1, 0}, {17, 17, -0.99 * pi}};
    ProblemSpec room{"room-3-boxes", 10, {{2, 0, 3, 6}, {5, 4, 6, 10}, {7.5, 2, 9, 3}}, 0, {1, 1, 0}, {9, 9, pi / 2}};
    return {car, room};
}

/// Problems run only when SE2_DEFAULTS_PROBLEMS names them: outside37's 10 x 10 world of three boxes
/// (docs/PERFORMANCE.md, "A small world for a large radius"), meant for SE2_DEFAULTS_RADIUS = 0.3-5.
std::vector<ProblemSpec> namedProblems() {
    const double pi = 3.14159265358979323846;
    return {{"small-3-boxes", 10, {{3, 3, 5, 7}, {6, 0, 7, 4}, {6, 6, 8, 7}}, 0, {1, 1, 0}, {9, 9, pi / 2}}};
}

ob::StateSpacePtr makeSpace(const std::string& kind) {
    const double radius = std::getenv("SE2_DEFAULTS_RADIUS") ? std::atof(std::getenv("SE2_DEFAULTS_RADIUS")) : 1.0;
    if (kind == "Dubins") return std::make_shared<ob::DubinsStateSpace>(radius);
    if (kind == "ReedsShepp") return std::make_shared<ob::ReedsSheppStateSpace>(radius);
    return std::make_shared<ob::SE2StateSpace>();
}

struct Outcome {
    bool solved = false;
    bool valid = true;
    bool crashed = false;  // the run's process ended without a result (a signal: OMPL's assertion)
    double cpu = 0, length = 0;
    std::size_t states = 0;
};

Outcome runOnce(const ProblemSpec& p, const std::string& spaceKind, const std::string& planner, double limit) {
    ob::StateSpacePtr space = makeSpace(spaceKind);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(p.side);
    space->as<ob::SE2StateSpace>()->setBounds(bounds);
    og::SimpleSetup ss(space);
    const ob::SpaceInformation* si = ss.getSpaceInformation().get();
    const std::vector<Box> obstacles = p.obstacles;
    ss.setStateValidityChecker([si, obstacles](const ob::State* s) {
        const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
        if (!si->satisfiesBounds(s)) return false;
        for (const Box& b : obstacles)
            if (se2->getX() >= b.x0 && se2->getX() <= b.x1 && se2->getY() >= b.y0 && se2->getY() <= b.y1) return false;
        return true;
    });
    if (p.resolution > 0) ss.getSpaceInformation()->setStateValidityCheckingResolution(p.resolution);
    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < 3; ++i) {
        start[static_cast<unsigned>(i)] = p.start[i];
        goal[static_cast<unsigned>(i)] = p.goal[i];
    }
    ss.setStartAndGoalStates(start, goal);
    const auto siPtr = ss.getSpaceInformation();
    ob::PlannerPtr pl;
    if (planner == "OSP") pl = std::make_shared<sensorplan::OSP>(siPtr);
    if (planner == "PDFS") pl = std::make_shared<sensorplan::PDFS>(siPtr);
    if (pl && std::getenv("SE2_DEFAULTS_MARKING"))
        pl->params().setParam("marking", std::getenv("SE2_DEFAULTS_MARKING"));
    if (!pl) pl = std::make_shared<og::RRTConnect>(siPtr);
    ss.setPlanner(pl);
    const double t0 = cpuSeconds();
    ss.setup();
    const double tSetup = cpuSeconds() - t0;
    // A limit on this process's CPU time (the machine is shared: a wall-clock limit gives a planner
    // what the other processes leave it).
    const ob::PlannerStatus status =
        ss.solve(ob::PlannerTerminationCondition([t0, limit] { return cpuSeconds() - t0 > limit; }));
    Outcome out;
    out.cpu = cpuSeconds() - t0;
    if (std::getenv("SE2_DEFAULTS_SPLIT") && planner != "RRTConnect") {
        const std::vector<int> steps = static_cast<sensorplan::SensorBasedPlanner&>(*pl).latticeSteps();
        std::fprintf(stderr, "steps %s %s: %d %d %d\n", p.name.c_str(), spaceKind.c_str(), steps[0], steps[1],
                     steps[2]);
    }
    if (std::getenv("SE2_DEFAULTS_SPLIT"))
        std::fprintf(stderr, "split %s %s %s setup %.5f total %.5f\n", p.name.c_str(), spaceKind.c_str(),
                     planner.c_str(), tSetup, out.cpu);
    out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (!out.solved) return out;
    const og::PathGeometric& path = ss.getSolutionPath();
    out.states = path.getStateCount();
    out.length = path.length();
    out.valid = path.check();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        if (!si->checkMotion(path.getState(i), path.getState(i + 1))) out.valid = false;
    return out;
}

/// runOnce() in a child process: an assertion inside OMPL ends the child, not the bench.
Outcome runInChild(const ProblemSpec& p, const std::string& spaceKind, const std::string& planner, double limit) {
    int fds[2];
    Outcome out;
    if (pipe(fds) != 0) return out;
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        const Outcome run = runOnce(p, spaceKind, planner, limit);
        const bool sent = write(fds[1], &run, sizeof run) == static_cast<ssize_t>(sizeof run);
        _exit(sent ? 0 : 3);
    }
    close(fds[1]);
    const bool got = read(fds[0], &out, sizeof out) == static_cast<ssize_t>(sizeof out);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!got) {
        std::fprintf(stderr, "%s, %s, %s: the run's process ended without a result (%s %d)\n", p.name.c_str(),
                     spaceKind.c_str(), planner.c_str(), WIFSIGNALED(status) ? "signal" : "exit status",
                     WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
        out = Outcome{};
        out.crashed = true;
    }
    return out;
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string w; std::getline(in, w, ',');) out.push_back(w);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    // Symbols bound when the program starts, not lazily in every run's child (the parent never
    // calls the planners): lazy binding was 9% of an OSP run's CPU time here.
    if (std::getenv("LD_BIND_NOW") == nullptr) {
        setenv("LD_BIND_NOW", "1", 1);
        execv("/proc/self/exe", argv);  // returns only on failure: go on with lazy binding
    }
    ompl::msg::setLogLevel(std::getenv("SE2_DEFAULTS_INFO") ? ompl::msg::LOG_INFO : ompl::msg::LOG_ERROR);
    const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
    const double limit = argc > 2 ? std::atof(argv[2]) : 10.0;
    const std::vector<std::string> spaces = split(argc > 3 ? argv[3] : "SE2,Dubins,ReedsShepp");
    const std::vector<std::string> planners = split(argc > 4 ? argv[4] : "RRTConnect,OSP,PDFS");
    bool invalid = false;
    std::printf(
        "| problem | space | planner | solved | median CPU s | vs RRTConnect | median raw length | vs "
        "RRTConnect | median states | valid | crashes |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    const char* only = std::getenv("SE2_DEFAULTS_PROBLEMS");
    const std::vector<std::string> chosen = split(only ? only : "");
    std::vector<ProblemSpec> all = problems();
    if (only)
        for (const ProblemSpec& p : namedProblems()) all.push_back(p);
    for (const ProblemSpec& p : all)
        for (const std::string& space : spaces) {
            if (only && std::find(chosen.begin(), chosen.end(), p.name) == chosen.end()) continue;
            std::map<std::string, std::vector<Outcome>> outcomes;
            for (int r = 0; r < runs; ++r)  // interleaved: one run of every planner per round
                for (const std::string& planner : planners)
                    outcomes[planner].push_back(runInChild(p, space, planner, limit));
            auto medians = [&](const std::string& planner) {
                std::vector<double> cpu, length, states;
                for (const Outcome& o : outcomes[planner])
                    if (o.solved) {
                        cpu.push_back(o.cpu);
                        length.push_back(o.length);
                        states.push_back(static_cast<double>(o.states));
                    }
                return std::array<double, 3>{median(cpu), median(length), median(states)};
            };
            const auto base = medians("RRTConnect");
            for (const std::string& planner : planners) {
                int solved = 0, crashes = 0;
                bool valid = true;
                for (const Outcome& o : outcomes[planner]) {
                    solved += o.solved;
                    crashes += o.crashed;
                    valid = valid && o.valid;
                }
                invalid = invalid || !valid;
                const auto m = medians(planner);
                const bool have = m[0] >= 0 && base[0] > 0;
                std::printf("| %s | %s | %s | %d/%d | %.4f | %s | %.2f | %s | %.0f | %s | %d |\n", p.name.c_str(),
                            space.c_str(), planner.c_str(), solved, runs, m[0],
                            have ? std::to_string(m[0] / base[0]).substr(0, 5).c_str() : "-", m[1],
                            have ? std::to_string(m[1] / base[1]).substr(0, 5).c_str() : "-", m[2],
                            valid ? "yes" : "NO", crashes);
                std::fflush(stdout);
            }
        }
    std::printf(
        "\ncrashes: runs whose process ended without a result (a signal), counted as not solved; with Debian's "
        "OMPL 1.5.2 that is its assertion in DubinsStateSpace.cpp (dubinsLSL, dubinsRSR, dubinsRSL, ...: DUBINS_EPS) "
        "on a pair "
        "RRTConnect asked the distance of.\n");
    return invalid ? 1 : 0;
}
