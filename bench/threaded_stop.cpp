// How long after a threaded stop the sensor-based planners return (issue 26, item 4: every planner
// within 20 ms). A cube [-1, 1]^3 on a lattice of STEPS values per joint with the goal inside a
// closed shell, so no planner ends on its own within the wait; a second thread sets the stop flag
// after WAIT seconds (the termination condition reads the flag: the planner's own latency, not a
// timer's) and the overshoot is the time from the flag to solve()'s return, in wall-clock time and in
// the solving thread's CPU time (the work done after the stop, whatever the machine's load: on a
// shared machine the wall-clock tail is mostly the thread waiting for a core). Runs are interleaved
// across planners; per planner the median and the maximum of RUNS runs, and the stop_reasons.
//
//   build/bin/threaded_stop [runs=5] [wait=1.0] [steps=257] [planners=OSP,PDFS,DStarLite,DFS] [dims=3]
#include <pthread.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "sensorplan/planners/DFS.h"
#include "sensorplan/planners/DStarLite.h"
#include "sensorplan/planners/OSP.h"
#include "sensorplan/planners/PDFS.h"

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

std::shared_ptr<sensorplan::SensorBasedPlanner> make(const std::string& name, const ob::SpaceInformationPtr& si) {
    if (name == "PDFS") return std::make_shared<sensorplan::PDFS>(si);
    if (name == "DFS") return std::make_shared<sensorplan::DFS>(si);
    if (name == "DStarLite") return std::make_shared<sensorplan::DStarLite>(si);
    return std::make_shared<sensorplan::OSP>(si);
}

og::SimpleSetupPtr enclosedGoal(int dims) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dims));
    space->setBounds(-1.0, 1.0);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker([dims](const ob::State* s) {
        const double* q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        double d = 0.0;
        for (int i = 0; i < dims; ++i) d = std::max(d, std::abs(q[i] - 0.5));
        return d < 0.15 || d > 0.3;  // a closed shell around the goal
    });
    ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
    ob::ScopedState<> start(space), goal(space);
    for (int i = 0; i < dims; ++i) {
        start[i] = -0.5;
        goal[i] = 0.5;
    }
    ss->setStartAndGoalStates(start, goal);
    return ss;
}

/// CPU seconds of the thread whose CPU clock is @p clock.
double cpuSeconds(clockid_t clock) {
    timespec t{};
    clock_gettime(clock, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const int runs = argc > 1 ? std::atoi(argv[1]) : 5;
    const double wait = argc > 2 ? std::atof(argv[2]) : 1.0;
    const int steps = argc > 3 ? std::atoi(argv[3]) : 257;
    const int dims = argc > 5 ? std::atoi(argv[5]) : 3;
    std::vector<std::string> planners;
    std::stringstream list(argc > 4 ? argv[4] : "OSP,PDFS,DStarLite,DFS");
    for (std::string w; std::getline(list, w, ',');) planners.push_back(w);

    std::map<std::string, std::vector<double>> overshoot;  // ms
    std::map<std::string, std::vector<double>> cpu;        // ms of the solving thread's CPU time after the stop
    std::map<std::string, std::string> reasons;
    for (int run = 0; run < runs; ++run)
        for (const std::string& name : planners) {
            auto ss = enclosedGoal(dims);
            auto p = make(name, ss->getSpaceInformation());
            p->setStepsPerJoint(steps);
            ss->setPlanner(p);
            ss->setup();
            std::atomic<bool> stop{false};
            Clock::time_point stoppedAt;
            clockid_t solverClock{};
            pthread_getcpuclockid(pthread_self(), &solverClock);
            double cpuAtStop = 0.0;
            const ob::PlannerTerminationCondition ptc([&stop] { return stop.load(std::memory_order_relaxed); });
            std::thread stopper([&] {
                std::this_thread::sleep_for(std::chrono::duration<double>(wait));
                stoppedAt = Clock::now();
                cpuAtStop = cpuSeconds(solverClock);
                stop = true;
            });
            const ob::PlannerStatus status = p->solve(ptc);
            const Clock::time_point returned = Clock::now();
            const double cpuAtReturn = cpuSeconds(solverClock);
            stopper.join();
            cpu[name].push_back(1e3 * (cpuAtReturn - cpuAtStop));
            const double ms = std::chrono::duration<double, std::milli>(returned - stoppedAt).count();
            overshoot[name].push_back(ms);
            reasons[name] += (reasons[name].empty() ? "" : ",") + sensorplan::toString(p->stopReason());
            std::fprintf(stderr, "%s run %d: %s, %.1f ms after the stop\n", name.c_str(), run + 1,
                         status.asString().c_str(), ms);
        }
    std::printf("%-10s %5s %10s %8s %14s %12s  %s\n", "planner", "runs", "median_ms", "max_ms", "cpu_median_ms",
                "cpu_max_ms", "stop_reason");
    for (const std::string& name : planners) {
        const auto& v = overshoot[name];
        const auto& c = cpu[name];
        std::printf("%-10s %5zu %10.1f %8.1f %14.1f %12.1f  %s\n", name.c_str(), v.size(), median(v),
                    *std::max_element(v.begin(), v.end()), median(c), *std::max_element(c.begin(), c.end()),
                    reasons[name].c_str());
    }
    return 0;
}
