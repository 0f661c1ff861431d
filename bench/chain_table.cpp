// docs/PERFORMANCE.md's chain table (issue 26 items 1 and 5): OMPL's KinematicChainBenchmark horn
// (examples/ompl_user/horn_chain.h, as an OMPL user rebuilds it) with OSP, PDFS at their default
// settings beside OMPL's RRTConnect, LazyPRM and KPIECE1 (the planner registry's: KPIECE1 projects
// onto the first two joints). Every run is a child process of its own (fork), so that its peak
// resident memory (wait4's ru_maxrss) is its own; runs interleave the planners (round r runs every
// planner once at every size before round r + 1); OSP and PDFS, deterministic at these settings,
// are not run again where their first run failed. Per run: status, CPU seconds of the child from
// setup() to the end of solve() (under a limit on that CPU time, read at every check), motion
// checks and state checks (si->checkMotion() and the validity checker's calls), the raw path's
// length (the demo's workspace distance) and states, and the length after
// SimpleSetup::simplifySolution(simplify limit). The medians per size and planner are printed
// as a Markdown table.
//
//   build/bin/chain_table [runs=3] [limit=10] [links=3,...,15] [planners=OSP,PDFS,RRTConnect,LazyPRM,KPIECE1]
//                         [simplify=10]
//
// CHAIN_PARAMS="key=value,key=value" (environment) sets parameters of the sensor-based planners
// (OSP, PDFS) for an experiment away from their defaults, e.g. CHAIN_PARAMS=steps_per_joint=10,marking=focused;
// a parameter the planner refuses ends the program. Per run it also prints the planner's moves and
// failed moves (its progress properties; 0 for the sampling planners); CHAIN_STEPS=1 prints their
// lattice's values per joint (stderr). Two options for studying a lattice (docs/PERFORMANCE.md, "Lattice
// luck on the horn"): CHAIN_EPS=f scales the horn's half-width log(n) / n by f, so that its walls fall
// elsewhere between the lattice's values (a lattice's cost on a few nearby horns, not on one);
// CHAIN_FAILS=1 prints per run (stderr) which joint each motion check moves most, how many of those
// failed and how many failed because the state they end on is in collision, and the failed checks by
// the first joint's value and by the joint-space distance (summed over joints) from the demo's goal.
// Its extra collision test is not counted as a state check but adds to the CPU time.
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "../examples/ompl_user/horn_chain.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace {

struct Run {
    int solved = 0;  // 1: exact solution
    double cpu = 0, length = 0, simplified = 0;
    double motionChecks = 0, stateChecks = 0, states = 0;
    double peakMiB = 0;
    double moves = 0, failedMoves = 0;
};

/// With CHAIN_FAILS=1: per joint, the motions that move it most, how many failed and how many of
/// those end on a state in collision (the lattice vertex itself, not the edge between).
class TracingMotionValidator : public horn_chain::CountingMotionValidator {
  public:
    TracingMotionValidator(const ob::SpaceInformationPtr& si, const horn_chain::ChainSpace& space)
        : CountingMotionValidator(si),
          space_(space),
          tried_(space.links()),
          failed_(space.links()),
          endInvalid_(space.links()) {}
    bool checkMotion(const ob::State* a, const ob::State* b) const override {
        const bool ok = CountingMotionValidator::checkMotion(a, b);
        record(a, b, ok);
        return ok;
    }
    bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
        const bool ok = CountingMotionValidator::checkMotion(a, b, last);
        record(a, b, ok);
        return ok;
    }
    void print(unsigned n, const std::string& planner) const {
        std::fprintf(stderr, "%u links, %s: per joint tried/failed/end-in-collision:", n, planner.c_str());
        for (std::size_t j = 0; j < tried_.size(); ++j)
            std::fprintf(stderr, " %zu:%u/%u/%u", j, tried_[j], failed_[j], endInvalid_[j]);
        std::fprintf(stderr, "\n   failed by the first joint's value (pi/8 bins from -pi):");
        for (unsigned b : byFirst_) std::fprintf(stderr, " %u", b);
        std::fprintf(stderr, "\n   failed by the joint-space distance to the goal (sum over joints, bins of 0.5 rad):");
        for (unsigned b : byGoal_) std::fprintf(stderr, " %u", b);
        std::fprintf(stderr, "\n");
    }

  private:
    void record(const ob::State* a, const ob::State* b, bool ok) const {
        const auto* ca = a->as<ob::CompoundState>();
        const auto* cb = b->as<ob::CompoundState>();
        std::size_t most = 0;
        double largest = -1;
        for (std::size_t j = 0; j < tried_.size(); ++j) {
            double d = std::fabs(ca->as<ob::SO2StateSpace::StateType>(j)->value -
                                 cb->as<ob::SO2StateSpace::StateType>(j)->value);
            d = std::min(d, 2 * M_PI - d);
            if (d > largest) largest = d, most = j;
        }
        ++tried_[most];
        if (ok) return;
        ++failed_[most];
        const double first = ca->as<ob::SO2StateSpace::StateType>(0)->value;
        ++byFirst_[std::min<std::size_t>(15, static_cast<std::size_t>((first + M_PI) / (M_PI / 8)))];
        double toGoal = 0;  // the demo's goal: pi - 0.001, then 0
        for (std::size_t j = 0; j < tried_.size(); ++j) {
            const double g = j == 0 ? M_PI - 0.001 : 0.0;
            const double d = std::fabs(std::remainder(ca->as<ob::SO2StateSpace::StateType>(j)->value - g, 2 * M_PI));
            toGoal += d;
        }
        ++byGoal_[std::min<std::size_t>(byGoal_.size() - 1, static_cast<std::size_t>(toGoal / 0.5))];
        if (!horn_chain::chainValid(space_, b)) ++endInvalid_[most];
    }
    const horn_chain::ChainSpace& space_;
    mutable std::vector<unsigned> tried_, failed_, endInvalid_, byFirst_ = std::vector<unsigned>(16),
                                                                byGoal_ = std::vector<unsigned>(16);
};

/// CHAIN_PARAMS's key=value pairs (empty without it).
std::vector<std::pair<std::string, std::string>> chainParams() {
    std::vector<std::pair<std::string, std::string>> out;
    const char* text = std::getenv("CHAIN_PARAMS");
    if (!text) return out;
    std::stringstream in(text);
    for (std::string w; std::getline(in, w, ',');) {
        const std::size_t eq = w.find('=');
        out.emplace_back(w.substr(0, eq), eq == std::string::npos ? "" : w.substr(eq + 1));
    }
    return out;
}

/// A progress property of @p planner as a number (0 when it has none).
double progress(const ob::Planner& planner, const std::string& name) {
    const auto& props = planner.getPlannerProgressProperties();
    const auto it = props.find(name);
    return it == props.end() ? 0.0 : std::strtod(it->second().c_str(), nullptr);
}

double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// One run, in the child: writes the Run to @p fd.
void child(unsigned n, const std::string& planner, double limit, double simplifyLimit, double epsScale, int fd) {
    using namespace horn_chain;
    const double eps = epsScale * std::log(static_cast<double>(n)) / n;
    auto space = std::make_shared<ChainSpace>(n, hornEnvironment(n, eps));
    og::SimpleSetup ss(space);
    auto si = ss.getSpaceInformation();
    const ChainSpace* raw = space.get();
    auto stateChecks = std::make_shared<std::uint64_t>(0);
    ss.setStateValidityChecker([raw, stateChecks](const ob::State* s) {
        ++*stateChecks;
        return chainValid(*raw, s);
    });
    const bool trace = std::getenv("CHAIN_FAILS") != nullptr;
    auto tracer = trace ? std::make_shared<TracingMotionValidator>(si, *raw) : nullptr;
    std::shared_ptr<CountingMotionValidator> counter = trace ? tracer : std::make_shared<CountingMotionValidator>(si);
    si->setMotionValidator(counter);
    horn_chain::setHornQuery(ss, n);
    const ob::PlannerPtr allocated = sensorplan::allocatePlanner(planner, si);
    if (sensorplan::findPlanner(planner)->agent.has_value())
        for (const auto& [key, value] : chainParams())
            if (!allocated->params().setParam(key, value)) {
                std::fprintf(stderr, "%s refuses CHAIN_PARAMS's %s=%s\n", planner.c_str(), key.c_str(), value.c_str());
                _exit(4);
            }
    ss.setPlanner(allocated);
    Run run;
    const double t0 = cpuSeconds();
    ss.setup();
    if (std::getenv("CHAIN_STEPS"))
        if (const auto* sb = dynamic_cast<const sensorplan::SensorBasedPlanner*>(allocated.get())) {
            std::fprintf(stderr, "%u links, %s: lattice steps", n, planner.c_str());
            for (int s : sb->latticeSteps()) std::fprintf(stderr, " %d", s);
            std::fprintf(stderr, "\n");
        }
    // A limit on this process's CPU time: on a shared machine a wall-clock limit gives each
    // planner what the other processes leave it.
    const ob::PlannerStatus status =
        ss.solve(ob::PlannerTerminationCondition([t0, limit] { return cpuSeconds() - t0 > limit; }));
    run.cpu = cpuSeconds() - t0;
    run.motionChecks = static_cast<double>(counter->count);
    if (tracer) tracer->print(n, planner);
    run.stateChecks = static_cast<double>(*stateChecks);
    run.moves = progress(*allocated, "moves INTEGER");
    run.failedMoves = progress(*allocated, "failed_moves INTEGER");
    og::PathGeometric* path = nullptr;
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
        path = &ss.getSolutionPath();
        bool inBounds = true;
        for (std::size_t i = 0; i < path->getStateCount() && inBounds; ++i)
            inBounds = space->satisfiesBounds(path->getState(i));
        run.solved = path->check() && inBounds ? 1 : -1;  // -1: an invalid path claimed
        run.length = path->length();
        run.states = static_cast<double>(path->getStateCount());
    }
    // The run's result first, the simplified length after: OMPL 1.5's simplifier can end the process
    // on any path with SO2 values symmetric about the wrap (smoothBSpline's midpoint of a and -a is
    // +pi, outside SO2's bounds, and SO2StateSpace::distance asserts; README, "The path"), and the
    // run has solved by then. The sensor-based planners' vertex states are kept off that symmetry.
    run.simplified = -1;
    if (write(fd, &run, sizeof run) != static_cast<ssize_t>(sizeof run)) _exit(3);
    if (!path || run.solved != 1) return;
    ss.simplifySolution(simplifyLimit);
    const double simplified = ss.getSolutionPath().length();
    if (write(fd, &simplified, sizeof simplified) != static_cast<ssize_t>(sizeof simplified)) _exit(3);
}

Run runInChild(unsigned n, const std::string& planner, double limit, double simplifyLimit, double epsScale) {
    int fds[2];
    Run run;
    if (pipe(fds) != 0) return run;
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        child(n, planner, limit, simplifyLimit, epsScale, fds[1]);
        _exit(0);
    }
    close(fds[1]);
    const bool got = read(fds[0], &run, sizeof run) == static_cast<ssize_t>(sizeof run);
    double simplified = -1;
    const bool gotSimplified = got && run.solved == 1 &&
                               read(fds[0], &simplified, sizeof simplified) == static_cast<ssize_t>(sizeof simplified);
    close(fds[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    if (got && run.solved == 1 && !gotSimplified)
        std::fprintf(stderr, "%u links, %s: solved, but the process ended in simplifySolution (%s %d)\n", n,
                     planner.c_str(), WIFSIGNALED(status) ? "signal" : "exit status",
                     WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
    run.simplified = simplified;
    if (!got) {
        // The child died before it reported (a crash, an assertion in OMPL, a signal from outside):
        // said here, and the run counts as failed.
        std::fprintf(stderr, "%u links, %s: the run's process ended without a result (%s %d)\n", n, planner.c_str(),
                     WIFSIGNALED(status) ? "signal" : "exit status",
                     WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
        run = Run{};
    }
    run.peakMiB = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
    return run;
}

double median(std::vector<double> v) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string w; std::getline(in, w, ',');) out.push_back(w);
    return out;
}

std::string cell(double v, const char* format) {
    if (v < 0) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

const char* const kUsage =
    "usage: chain_table [runs=3] [limit=10] [links=3,...,15] [planners=OSP,PDFS,RRTConnect,LazyPRM,KPIECE1] "
    "[simplify=10]\n  (positional; runs and links are positive integers, limit and simplify CPU seconds)\n";

/// @p text as a positive number, or nullopt (a flag such as --links, a word, 0, a trailing letter).
std::optional<double> positive(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(v > 0)) return std::nullopt;
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    if (argc > 6) return std::fputs(kUsage, stderr), 2;
    std::vector<std::optional<double>> numbers;
    for (int i : {1, 2, 5}) numbers.push_back(argc > i ? positive(argv[i]) : std::optional<double>(i == 1 ? 3 : 10));
    std::vector<unsigned> links;
    for (const std::string& w : split(argc > 3 ? argv[3] : "3,4,5,6,7,8,9,10,11,12,13,14,15")) {
        const std::optional<double> n = positive(w);
        if (!n || *n != static_cast<unsigned>(*n)) return std::fputs(kUsage, stderr), 2;
        links.push_back(static_cast<unsigned>(*n));
    }
    for (const auto& n : numbers)
        if (!n) return std::fputs(kUsage, stderr), 2;
    if (*numbers[0] != static_cast<int>(*numbers[0])) return std::fputs(kUsage, stderr), 2;
    const int runs = static_cast<int>(*numbers[0]);
    const double limit = *numbers[1];
    const std::vector<std::string> planners = split(argc > 4 ? argv[4] : "OSP,PDFS,RRTConnect,LazyPRM,KPIECE1");
    const double simplifyLimit = *numbers[2];
    const char* epsText = std::getenv("CHAIN_EPS");
    const std::optional<double> epsScale = epsText ? positive(epsText) : std::optional<double>(1.0);
    if (!epsScale) {
        std::fprintf(stderr, "CHAIN_EPS=%s: expected a positive number (the factor on the horn's half-width)\n",
                     epsText);
        return 2;
    }
    for (const std::string& p : planners)
        if (!sensorplan::findPlanner(p)) {
            std::fprintf(stderr, "unknown planner %s\n", p.c_str());
            return 2;
        }
    std::map<std::pair<unsigned, std::string>, std::vector<Run>> all;
    std::printf(
        "per run: links planner run solved cpu_s motion_checks state_checks raw_length states simplified "
        "peak_MiB moves failed_moves\n");
    for (int r = 0; r < runs; ++r)
        for (unsigned n : links)
            for (const std::string& p : planners) {
                const bool deterministic = sensorplan::findPlanner(p)->agent.has_value();
                if (r > 0 && deterministic && all[{n, p}].front().solved != 1) continue;
                const Run run = runInChild(n, p, limit, simplifyLimit, *epsScale);
                all[{n, p}].push_back(run);
                std::printf("%u %s %d %d %.4f %.0f %.0f %.2f %.0f %.2f %.1f %.0f %.0f\n", n, p.c_str(), r + 1,
                            run.solved, run.cpu, run.motionChecks, run.stateChecks, run.length, run.states,
                            run.simplified, run.peakMiB, run.moves, run.failedMoves);
                std::fflush(stdout);
            }
    bool invalid = false;
    std::printf(
        "\n| links | planner | solved | median CPU s | vs RRTConnect | motion checks | state checks | raw length "
        "| raw states | simplified length | peak MiB |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (unsigned n : links) {
        auto medianOf = [&](const std::string& p, double Run::*field, bool solvedOnly) {
            std::vector<double> v;
            for (const Run& run : all[{n, p}])
                if ((!solvedOnly || run.solved == 1) && run.*field >= 0) v.push_back(run.*field);  // -1: none
            return median(v);
        };
        const double base = medianOf("RRTConnect", &Run::cpu, true);
        for (const std::string& p : planners) {
            int solved = 0;
            for (const Run& run : all[{n, p}]) {
                solved += run.solved == 1;
                invalid = invalid || run.solved < 0;
            }
            const double cpu = medianOf(p, &Run::cpu, true);
            std::printf("| %u | %s | %d/%zu | %s | %s | %s | %s | %s | %s | %s | %s |\n", n, p.c_str(), solved,
                        all[{n, p}].size(), cell(cpu, "%.4f").c_str(),
                        cpu >= 0 && base > 0 ? cell(cpu / base, "%.2f").c_str() : "-",
                        cell(medianOf(p, &Run::motionChecks, false), "%.0f").c_str(),
                        cell(medianOf(p, &Run::stateChecks, false), "%.0f").c_str(),
                        cell(medianOf(p, &Run::length, true), "%.2f").c_str(),
                        cell(medianOf(p, &Run::states, true), "%.0f").c_str(),
                        cell(medianOf(p, &Run::simplified, true), "%.2f").c_str(),
                        cell(medianOf(p, &Run::peakMiB, false), "%.1f").c_str());
        }
    }
    if (invalid) std::printf("\nFAILED: a planner returned a path that PathGeometric::check() refuses\n");
    return invalid ? 1 : 0;
}
