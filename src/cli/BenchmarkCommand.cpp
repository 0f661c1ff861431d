/// @file `sensorplan benchmark`: OMPL's Benchmark over a scene, our planners beside OMPL's.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "Command.h"
#include "OptionValue.h"
#include "Output.h"
#include "SceneRun.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Shard.h"
#include "sensorplan/planners/PlannerRegistry.h"
#include "sensorplan/planners/SceneSetup.h"
#include "sensorplan/planners/SensorBasedPlanner.h"

namespace sensorplan::cli {

namespace {

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

/// The seed of run @p run of planner @p planner in a benchmark seeded with @p seed: splitmix64 over
/// the three, folded to OMPL's 1..2^32-1. A run's seed depends on nothing else, so a run draws the
/// same numbers in whichever shard runs it.
std::uint32_t runSeed(std::uint32_t seed, const std::string& planner, std::size_t run) {
    std::uint64_t x = seed;
    for (char c : planner) x = (x ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
    x ^= 0x9e3779b97f4a7c15ull * (run + 1);
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    const auto folded = static_cast<std::uint32_t>(x ^ (x >> 32));
    return folded == 0 ? 1u : folded;
}

/// Runs a planner and counts the state checks of its solve() alone: OMPL's Benchmark validates the
/// solution path after each run (correct solution, clearance, ...), with the same checker, so a
/// count taken in its post-run event would include that bookkeeping. The count is reported as the
/// planner data property "state_checks INTEGER"; everything else is forwarded to the planner.
/// Before each run (freshRun, from the benchmark's pre-run event) OMPL's random numbers are seeded
/// for that run and the planner is made anew, so that no run inherits a generator's state or a
/// cache from the runs before it: run r of a planner is the same run in a sharded sweep as in one
/// unsharded benchmark.
class CheckCountingPlanner : public ompl::base::Planner {
  public:
    using Factory = std::function<ompl::base::PlannerPtr()>;
    CheckCountingPlanner(Factory factory, std::shared_ptr<const CollisionWorld> world)
        : CheckCountingPlanner(factory(), factory, std::move(world)) {}  // factory is read twice: no move
    /// Seeds OMPL's generator with @p seed and replaces the planner by a fresh one, set up for the
    /// benchmark's problem.
    void freshRun(std::uint32_t seed) {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // "Random number generation already started"
        ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(level);
        inner_ = factory_();
        inner_->setProblemDefinition(getProblemDefinition());
        inner_->setup();
    }
    void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override {
        ompl::base::Planner::setProblemDefinition(pdef);
        inner_->setProblemDefinition(pdef);
    }
    void setup() override {
        ompl::base::Planner::setup();
        inner_->setup();
    }
    void checkValidity() override { inner_->checkValidity(); }
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override {
        const std::uint64_t before = world_->counters().stateChecks;
        const auto status = inner_->solve(ptc);
        checks_ = world_->counters().stateChecks - before;
        return status;
    }
    void clear() override {
        ompl::base::Planner::clear();
        inner_->clear();
    }
    void clearQuery() override { inner_->clearQuery(); }
    void getPlannerData(ompl::base::PlannerData& data) const override {
        inner_->getPlannerData(data);
        data.properties["state_checks INTEGER"] = std::to_string(checks_);
    }

  private:
    CheckCountingPlanner(ompl::base::PlannerPtr first, const Factory& factory,
                         std::shared_ptr<const CollisionWorld> world)
        : ompl::base::Planner(first->getSpaceInformation(), first->getName()),
          factory_(factory),
          first_(first),
          inner_(std::move(first)),
          world_(std::move(world)) {
        specs_ = inner_->getSpecs();
        params_ = inner_->params();  // bound to first_, which is kept alive for them
        // Read at call time from whichever planner runs now.
        for (const auto& property : inner_->getPlannerProgressProperties()) {
            const std::string name = property.first;
            addPlannerProgressProperty(name, [this, name] {
                const auto& now = inner_->getPlannerProgressProperties();
                const auto it = now.find(name);
                return it == now.end() ? std::string() : it->second();
            });
        }
    }

    Factory factory_;
    ompl::base::PlannerPtr first_;
    ompl::base::PlannerPtr inner_;
    std::shared_ptr<const CollisionWorld> world_;
    std::uint64_t checks_ = 0;
};

/// `sensorplan benchmark --scene FILE --planners A,B,... --runs N --time T --log FILE`.
/// Every planner gets the same SimpleSetup (makeOmplScene): the scene's joint space, one
/// ArmValidityChecker and one ArmMotionValidator (CollisionWorld::motionFree) over
/// its FCL world, the scene's motion resolution; path simplification is off, so the path length
/// is what the planner produced (for OSP, PDFS, DFS: the trajectory the arm executed).
class BenchmarkCommand : public Command {
  public:
    CLI::App* add(CLI::App& app) override {
        std::string names;
        for (const auto& n : plannerNames()) names += (names.empty() ? "" : ",") + n;
        sub_ = app.add_subcommand("benchmark", "OMPL Benchmark of sensorplan's and OMPL's planners on a scene");
        sub_->add_option("--scene", scene_, "Scene file (YAML, see environments/README.md) or a bundled scene name")
            ->required();
        sub_->add_option("--planners", planners_, "Comma-separated planner names, from: " + names)
            ->default_val("OSP,PDFS,RRTConnect,PRM");
        sub_->add_option("--runs", runs_, "Runs per planner (>= 1)")->default_val(10);
        sub_->add_option("--time", time_, "Time limit per run, seconds (> 0)")->default_val(10.0);
        sub_->add_option("--memory", memory_, "Memory limit per run, MB (> 0)")->default_val(4096.0);
        seedOption_ = declareSeedOption(*sub_, seed_);
        shardOption_ =
            sub_->add_option("--shard", shard_,
                             "Run only shard K of N (K/N, 0 <= K < N <= --runs): runs K*R/N .. (K+1)*R/N-1 "
                             "of every planner; needs --seed. Merge the logs with ompl_benchmark_statistics");
        sub_->add_option("--log", log_, "Where to write OMPL's benchmark log (ompl_benchmark_statistics reads it)")
            ->required()
            ->check(nonEmptyPath());
        sub_->footer(
            "Columns beyond OMPL's: state_checks (configurations the FCL world checked in solve(), not in OMPL's path "
            "checks), and "
            "for OSP/PDFS/DFS moves,\n"
            "failed_moves, marks, motion_checks, goal_unreachable. The summary: success % (exact solutions), median\n"
            "time, median state checks and median path length per planner.\n"
            "--seed: the log's \"is the random seed\" line (and stderr) gives the seed, drawn afresh when none is\n"
            "given. Run r of planner P is seeded from (seed, P, r) and runs on a fresh planner, so the same seed\n"
            "repeats each run of a planner that stops at its first solution, in whichever --shard it runs; the\n"
            "run's index is the column run_index (docs/CLUSTERS.md).");
        return sub_;
    }

    int run() override {
        const std::uint32_t seed = seedOmpl(seedOption_, seed_);  // before anything of OMPL's exists
        if (runs_ < 1) throw InputError("--runs " + std::to_string(runs_) + ": must be at least 1");
        Shard shard;
        if (shardOption_->count() > 0) {
            shard = optionValue("--shard", shard_, shardNamed(shard_));
            if (seedOption_->count() == 0)
                throw InputError("--shard " + shard_ +
                                 ": give --seed too, the same for every shard (each shard would "
                                 "draw a seed of its own)");
            if (shard.count > static_cast<std::size_t>(runs_))
                throw InputError("--shard " + shard_ + " with --runs " + std::to_string(runs_) +
                                 ": more shards than runs (some shards would have none)");
        }
        const auto runs = static_cast<std::size_t>(runs_);
        const std::size_t firstRun = shard.blockBegin(runs), shardRuns = shard.blockEnd(runs) - firstRun;
        checkedSeconds("--time", time_);
        checkOutputPath("--log", log_);
        // (an infinite limit was taken: OMPL's Benchmark then compares each run's memory with inf)
        if (!(memory_ > 0) || !std::isfinite(memory_)) {
            std::ostringstream shown;
            shown << memory_;
            throw InputError("--memory " + shown.str() + ": must be a positive, finite number of MB");
        }
        const std::vector<std::string> names = splitList(planners_);
        if (names.empty()) throw InputError("--planners \"" + planners_ + "\": no planner named");
        for (const std::string& n : names)
            if (findPlanner(n) == nullptr)
                throw InputError("--planners \"" + planners_ + "\": unknown planner '" + n +
                                 "' (known: " + plannerNameList() + ")");

        const Scene scene = loadSceneArgument(scene_);
        if (!scene.hasGoal())
            throw InputError(scene.path() + ": the scene has no goal (field 'goal'), so it cannot be planned to");
        const OmplScene problem = makeOmplScene(scene, ProblemKind::FindGoal);
        std::vector<std::shared_ptr<CheckCountingPlanner>> planners;
        for (const auto& n : names)  // every name was looked up above
            planners.push_back(std::make_shared<CheckCountingPlanner>(
                [n, &problem, &scene] { return makePlanner(n, problem, scene); }, scene.sharedWorld()));

        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::tools::Benchmark bench(*problem.setup, scene.name());
        bench.addExperimentParameter("scene", "STRING", scene.path());
        bench.addExperimentParameter("sensorplan_version", "STRING", SENSORPLAN_VERSION);
        if (shard.count > 1) bench.addExperimentParameter("shard", "STRING", shard_);
        for (const auto& p : planners) bench.addPlanner(p);
        // Run r of a planner, r = firstRun + the benchmark's own count: seeded from its index.
        const auto runIndex = [&bench, firstRun] { return firstRun + bench.getStatus().activeRun; };
        bench.setPreRunEvent([&](const ompl::base::PlannerPtr& planner) {
            static_cast<CheckCountingPlanner&>(*planner).freshRun(runSeed(seed, planner->getName(), runIndex()));
        });
        bench.setPostRunEvent([&](const ompl::base::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
            run["run_index INTEGER"] = std::to_string(runIndex());
        });
        // displayProgress on, console output not captured, path simplification off.
        ompl::tools::Benchmark::Request request(time_, memory_, static_cast<unsigned>(shardRuns), 0.05, true, false,
                                                false);
        std::cerr << "benchmark: " << scene.name() << ", " << names.size() << " planners x " << shardRuns << " runs";
        if (shard.count > 1)
            std::cerr << " (runs " << firstRun << ".." << firstRun + shardRuns - 1 << " of " << runs_ << ", shard "
                      << shard_ << ")";
        std::cerr << ", " << time_ << " s each, seed " << seed << "\n";
        bench.benchmark(request);
        // Through our own stream: OMPL's saveResultsToFile falls back to ./ompl_HOST_DATE.log when it
        // cannot open the path, and the user would be told of a log that is not there.
        writeOutputFile("--log", log_, [&](std::ostream& out) {
            if (!bench.saveResultsToStream(out)) throw InputError("--log \"" + log_ + "\": OMPL wrote no results");
        });
        printSummary(bench.getRecordedExperimentData());
        std::cout << "log written to " << log_ << " (ompl_benchmark_statistics " << log_ << " -d DB.db)\n";
        return 0;
    }

  private:
    static void printSummary(const ompl::tools::Benchmark::CompleteExperiment& exp) {
        std::printf("%-12s %9s %12s %14s %12s %12s\n", "planner", "success%", "median_ms", "state_checks",
                    "path_length", "unreachable");  // unreachable: runs that proved it
        for (const auto& planner : exp.planners) {
            std::vector<double> times, checks, lengths;
            int ok = 0, unreachable = 0;
            for (const auto& run : planner.runs) {
                auto get = [&run](const char* key) {
                    auto it = run.find(key);
                    return it == run.end() || it->second.empty() ? std::string() : it->second;
                };
                const bool solved = get("solved BOOLEAN") == "1" && get("approximate solution BOOLEAN") != "1";
                ok += solved;
                unreachable += get("goal_unreachable BOOLEAN") == "1";
                if (!get("time REAL").empty()) times.push_back(1000.0 * std::stod(get("time REAL")));
                if (!get("state_checks INTEGER").empty()) checks.push_back(std::stod(get("state_checks INTEGER")));
                if (solved && !get("solution length REAL").empty())
                    lengths.push_back(std::stod(get("solution length REAL")));
            }
            const double n = static_cast<double>(std::max<std::size_t>(1, planner.runs.size()));
            std::string name = planner.name;
            if (name.rfind("geometric_", 0) == 0) name = name.substr(10);
            std::printf("%-12s %9.0f %12.2f %14.0f %12.2f %12d\n", name.c_str(), 100.0 * ok / n, median(times),
                        median(checks), median(lengths), unreachable);
        }
    }

    CLI::App* sub_ = nullptr;
    std::string scene_;
    std::string planners_;
    int runs_ = 10;
    double time_ = 10.0;
    double memory_ = 4096.0;
    std::string log_;
    CLI::Option* seedOption_ = nullptr;
    std::uint32_t seed_ = 0;
    CLI::Option* shardOption_ = nullptr;
    std::string shard_;
};

}  // namespace

std::unique_ptr<Command> makeBenchmarkCommand() {
    return std::make_unique<BenchmarkCommand>();
}

}  // namespace sensorplan::cli
