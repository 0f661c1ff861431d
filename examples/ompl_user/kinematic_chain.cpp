// kinematic_chain: OMPL's KinematicChainBenchmark demo (/usr/share/ompl/demos/KinematicChainBenchmark.cpp)
// redone as an OMPL user would, with sensorplan's planners beside RRTConnect. Written from the demo's
// description (its KinematicChain.h is not shipped by Debian): a planar chain of n links of length
// 1/n, each joint an SO2; a "horn" of two polylines of n-1 segments around the curled start posture
// (half-width eps = ln(n)/n, as the demo); start: joint 0 = 0, the others pi/n (curled inside the
// horn); goal: joint 0 = pi - 0.001, the others 0 (stretched out along -x). Distance: the demo's
// sum of joint-position displacements (workspace units). Validity: no link crosses another
// (non-adjacent) link or a wall segment.
//
// For n = 3, 5, 7, 10: RRTConnect (baseline) and OSP, PDFS at their default settings, a few runs
// each under a time limit. Timeouts are reported, not failures; the exit code is 1 only when a
// planner claims a solution whose path is invalid (PathGeometric::check() or a segment's motion).
//
// With a fifth argument, a list of markings (the planners' "marking" parameter: incremental,
// scratch, focused), OSP and PDFS run once per marking ("OSP[focused]") and the per-run table gets
// the planner's "marks" progress property as a last column; without it the output is as before.
//
// Usage: kinematic_chain [runs=3] [time_small=10] [time_large=5] [links=3,5,7,10] [markings]
#include <chrono>
#include <cstdlib>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <sensorplan/planners/OSP.h>
#include <sensorplan/planners/PDFS.h>

#include "common.h"
#include "horn_chain.h"

using namespace ompl_user;

using namespace horn_chain;

int main(int argc, char** argv) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
    const double timeSmall = argc > 2 ? std::atof(argv[2]) : 10.0;
    const double timeLarge = argc > 3 ? std::atof(argv[3]) : 5.0;
    std::vector<unsigned> sizes = {3, 5, 7, 10};
    if (argc > 4) {
        sizes.clear();
        std::stringstream ss(argv[4]);
        std::string tok;
        while (std::getline(ss, tok, ',')) sizes.push_back(static_cast<unsigned>(std::stoul(tok)));
    }
    // Planner rows: {name, marking ("" = the planner's default)}.
    std::vector<std::pair<std::string, std::string>> planners = {{"RRTConnect", ""}, {"OSP", ""}, {"PDFS", ""}};
    const bool showMarks = argc > 5;
    if (showMarks) {
        planners = {{"RRTConnect", ""}};
        std::stringstream ss(argv[5]);
        std::string tok;
        while (std::getline(ss, tok, ','))
            for (const char* p : {"OSP", "PDFS"}) planners.emplace_back(p, tok);
    }

    bool invalidClaim = false;
    std::vector<std::string> perRunColumns = {"links",       "planner",     "run",        "status",       "time (s)",
                                              "path states", "path length", "path valid", "motion checks"};
    if (showMarks) perRunColumns.push_back("marks");
    Table perRun(perRunColumns);
    Table summary({"links", "planner", "solved", "timeouts", "other", "median time (s)", "median length",
                   "median motion checks"});
    for (unsigned n : sizes) {
        const double eps = std::log(static_cast<double>(n)) / n;
        auto space = std::make_shared<ChainSpace>(n, hornEnvironment(n, eps));
        og::SimpleSetup ss(space);
        auto si = ss.getSpaceInformation();
        const ChainSpace* raw = space.get();
        ss.setStateValidityChecker([raw](const ob::State* s) { return chainValid(*raw, s); });
        auto counter = std::make_shared<CountingMotionValidator>(si);
        si->setMotionValidator(counter);
        const auto [start, goal] = setHornQuery(ss, n);
        ss.setup();
        const double limit = n <= 5 ? timeSmall : timeLarge;
        std::cout << "n = " << n << ": eps = " << fmt(eps, 3) << ", inner wall segment scale "
                  << fmt(1.0 - M_PI * eps, 3)
                  << (1.0 - M_PI * eps < 0 ? " (negative: the demo's inner wall folds back)" : "") << ", start valid "
                  << yesno(si->isValid(start.get())) << ", goal valid " << yesno(si->isValid(goal.get()))
                  << ", time limit " << limit << " s" << std::endl;

        for (const auto& [name, marking] : planners) {
            const std::string label = marking.empty() ? name : name + "[" + marking + "]";
            std::vector<double> times, lengths, checks;
            int solved = 0, timeouts = 0, other = 0;
            for (int r = 0; r < runs; ++r) {
                ob::PlannerPtr planner;
                if (name == "RRTConnect") planner = std::make_shared<og::RRTConnect>(si);
                if (name == "OSP") planner = std::make_shared<sensorplan::OSP>(si);
                if (name == "PDFS") planner = std::make_shared<sensorplan::PDFS>(si);
                if (!marking.empty() && !planner->params().setParam("marking", marking)) {
                    std::cerr << "unknown marking " << marking << "\n";
                    return 2;
                }
                ss.setPlanner(planner);
                ss.getProblemDefinition()->clearSolutionPaths();
                ss.setup();
                counter->count = 0;
                const auto t0 = std::chrono::steady_clock::now();
                // The clock read on every check: ss.solve(seconds) would use OMPL's threaded
                // condition for limits of 1 s or more, which looks at the clock only every
                // min(limit / 100, 0.1) s, so every planner would seem up to 100 ms late.
                const ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(limit));
                const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const std::uint64_t motionChecks = counter->count;
                const bool claimed =
                    status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
                std::string states = "-", length = "-", valid = "-";
                if (claimed) {
                    const PathReport pr = checkPath(si, ss.getProblemDefinition());
                    states = std::to_string(pr.states);
                    length = fmt(pr.length);
                    const bool ok = pr.checkOk && pr.badSegments == 0;
                    valid = ok ? "yes" : "NO (INVALID)";
                    if (!ok) invalidClaim = true;
                    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
                        ++solved;
                        times.push_back(secs);
                        lengths.push_back(pr.length);
                        checks.push_back(static_cast<double>(motionChecks));
                    } else {
                        ++other;
                    }
                } else if (status == ob::PlannerStatus::TIMEOUT) {
                    ++timeouts;
                } else {
                    ++other;
                }
                std::vector<std::string> row = {std::to_string(n),
                                                label,
                                                std::to_string(r + 1),
                                                statusName(status),
                                                fmt(secs, 3),
                                                states,
                                                length,
                                                valid,
                                                std::to_string(motionChecks)};
                if (showMarks) {
                    const auto& progress = planner->getPlannerProgressProperties();
                    const auto it = progress.find("marks INTEGER");
                    row.push_back(it == progress.end() ? "-" : it->second());
                }
                perRun.add(row);
                // Ours are deterministic at default settings: a timeout would only repeat.
                if (name != "RRTConnect" && status == ob::PlannerStatus::TIMEOUT) {
                    std::vector<std::string> skip = {
                        std::to_string(n), label, "-", "(not repeated: deterministic)", "", "", "", "", ""};
                    if (showMarks) skip.push_back("");
                    perRun.add(skip);
                    break;
                }
            }
            summary.add({std::to_string(n), label, std::to_string(solved), std::to_string(timeouts),
                         std::to_string(other), fmt(median(times), 3), fmt(median(lengths)), fmt(median(checks), 0)});
        }
    }
    std::cout << "\nPer run (path length before simplification, the demo's workspace distance):\n";
    perRun.print();
    std::cout << "\nSummary:\n";
    summary.print();
    std::cout << "\n"
              << (invalidClaim ? "FAILED: a planner returned an INVALID path"
                               : "no invalid paths (timeouts are reported, not failures)")
              << "\n";
    return invalidClaim ? 1 : 0;
}
