// `reproduce --shard K/N` / `--merge` and `benchmark --shard K/N` (issue 29): the merged result of
// the shards is the unsharded run's, to the byte; bad shards, missing shards and mixed sweeps are
// refused with exit 2 and nothing written. The Slurm and GNU parallel runs of the same sweeps are
// tests/slurm's.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/CliRunner.h"

namespace {

using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

/// The sweep these tests shard: two figures, few trials (the shards' trials interleave, so 31 trials
/// over 3 shards leave shards of 11, 10 and 10).
const std::vector<std::string> kSweep = {"reproduce", "--figure", "7-10",   "--figure", "7-21",
                                         "--trials",  "31",       "--seed", "5"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

/// Runs shard K of @p n of kSweep into DIR/shard-K.json; returns the files.
std::vector<std::string> runShards(const fs::path& dir, int n) {
    fs::create_directories(dir);
    std::vector<std::string> files;
    for (int k = 0; k < n; ++k) {
        const CliRun r = runCli(with(kSweep, {"--shard", std::to_string(k) + "/" + std::to_string(n), "--json"}));
        EXPECT_EQ(r.exitCode, 0) << r.err;
        files.push_back((dir / ("shard-" + std::to_string(k) + ".json")).string());
        std::ofstream(files.back(), std::ios::binary) << r.out;
    }
    return files;
}

GTEST_TEST(Shards, ReproduceMergedIsTheUnshardedRunToTheByte) {
    const fs::path dir = cliScratch() / "shards-merge";
    const std::vector<std::string> files = runShards(dir, 3);
    const CliRun whole = runCli(with(kSweep, {"--json"}));
    ASSERT_EQ(whole.exitCode, 0) << whole.err;
    const CliRun merged = runCli(with({"reproduce", "--json", "--merge"}, files));
    ASSERT_EQ(merged.exitCode, 0) << merged.err;
    EXPECT_GT(whole.out.size(), 100u);
    EXPECT_EQ(merged.out, whole.out);
    // The table and the CSV too; the shards given in another order.
    const CliRun table = runCli({"reproduce", "--merge", files[2], files[0], files[1]});
    ASSERT_EQ(table.exitCode, 0) << table.err;
    const CliRun wholeTable = runCli(kSweep);
    const auto rowsOf = [](const std::string& t) { return t.substr(0, t.find("\nTime")); };  // the times differ
    EXPECT_EQ(rowsOf(table.out), rowsOf(wholeTable.out));
    const CliRun csv = runCli(with({"reproduce", "--csv", (dir / "m.csv").string(), "--merge"}, files));
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    const CliRun wholeCsv = runCli(with(kSweep, {"--csv", (dir / "w.csv").string()}));
    ASSERT_EQ(wholeCsv.exitCode, 0) << wholeCsv.err;
    EXPECT_EQ(readWhole(dir / "m.csv"), readWhole(dir / "w.csv"));
    // One shard is not the sweep: its own rows would be wrong, so it prints none.
    EXPECT_EQ(readWhole(files[0]).find("\"quantity\""), std::string::npos);
}

GTEST_TEST(Shards, AMergeWithAShardMissingNamesItAndWritesNothing) {
    const fs::path dir = cliScratch() / "shards-missing";
    const std::vector<std::string> files = runShards(dir, 4);
    const fs::path csv = dir / "out.csv", plots = dir / "plots";
    const CliRun r =
        runCli({"reproduce", "--merge", files[0], files[2], "--csv", csv.string(), "--plots", plots.string()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("missing shards 1, 3 of 4"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(fs::exists(csv));
    EXPECT_FALSE(fs::exists(plots));
}

GTEST_TEST(Shards, BadShardsAndMixedSweepsAreRefused) {
    const fs::path dir = cliScratch() / "shards-bad";
    const std::vector<std::string> files = runShards(dir, 2);
    struct Case {
        std::vector<std::string> args;
        std::string says;
    };
    const std::string truncated = (dir / "truncated.json").string();
    std::ofstream(truncated) << readWhole(files[1]).substr(0, 200);
    const std::string otherSeed = (dir / "seed.json").string();
    {
        std::vector<std::string> args = {"reproduce", "--figure", "7-10", "--figure", "7-21", "--trials",
                                         "31",        "--seed",   "6",    "--shard",  "1/2",  "--json"};
        std::ofstream(otherSeed) << runCli(args).out;
    }
    const std::string notShard = (dir / "rows.json").string();
    std::ofstream(notShard) << runCli(with(kSweep, {"--json"})).out;
    const std::vector<Case> cases = {
        {with(kSweep, {"--shard", "2/2", "--json"}), "--shard \"2/2\": expected K/N"},
        {with(kSweep, {"--shard", "1/0", "--json"}), "--shard \"1/0\": expected K/N"},
        {with(kSweep, {"--shard", "a/b", "--json"}), "--shard \"a/b\": expected K/N"},
        {with(kSweep, {"--shard", "-1/3", "--json"}), "--shard \"-1/3\": expected K/N"},
        {with(kSweep, {"--shard", "0/100001", "--json"}), "expected K/N"},
        {with(kSweep, {"--shard", "0/2"}), "--shard 0/2: add --json"},
        {with(kSweep, {"--shard", "0/2", "--json", "--plots", (dir / "p").string()}), "belong to the --merge"},
        {{"reproduce", "--merge", files[0], files[0]}, "shard 0 is given twice"},
        {{"reproduce", "--merge", files[0], truncated}, "is not a whole JSON document"},
        {{"reproduce", "--merge", files[0], otherSeed}, "the seed 6 differs"},
        {{"reproduce", "--merge", notShard}, "not a shard document"},
        {{"reproduce", "--merge", (dir / "absent.json").string()}, "cannot be read"},
        {{"reproduce", "--trials", "5", "--merge", files[0], files[1]}, "--merge and --trials"},
        {{"benchmark", "--scene", "2link-boxes", "--runs", "4", "--shard", "0/2", "--log", (dir / "b.log").string()},
         "give --seed too"},
        {{"benchmark", "--scene", "2link-boxes", "--runs", "2", "--seed", "3", "--shard", "0/3", "--log",
          (dir / "b.log").string()},
         "more shards than runs"},
        {{"benchmark", "--scene", "2link-boxes", "--runs", "2", "--seed", "3", "--shard", "3/3", "--log",
          (dir / "b.log").string()},
         "--shard \"3/3\": expected K/N"},
    };
    for (const Case& c : cases) {
        std::string line;
        for (const std::string& a : c.args) line += a + " ";
        SCOPED_TRACE(line);
        const CliRun r = runCli(c.args);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "b.log"));
    EXPECT_FALSE(fs::exists(dir / "p"));
}

/// The runs of one benchmark log, as "planner run_index: status length checks" lines, read from
/// OMPL's log format (the properties listed, then one line of values per run).
std::vector<std::string> runsOf(const std::string& log) {
    std::vector<std::string> out;
    std::istringstream in(log);
    std::string line, planner;
    std::vector<std::string> properties;
    while (std::getline(in, line)) {
        if (line.rfind("geometric_", 0) == 0) {
            planner = line;
            properties.clear();
            std::getline(in, line);  // "0 common properties"
            const int common = std::stoi(line);
            for (int i = 0; i < common; ++i) std::getline(in, line);
            std::getline(in, line);  // "N properties for each run"
            const int n = std::stoi(line);
            for (int i = 0; i < n; ++i) {
                std::getline(in, line);
                properties.push_back(line);
            }
            std::getline(in, line);  // "R runs"
            const int runs = std::stoi(line);
            for (int r = 0; r < runs; ++r) {
                std::getline(in, line);
                std::vector<std::string> values;
                std::istringstream fields(line);
                std::string v;
                while (std::getline(fields, v, ';')) {
                    const std::size_t first = v.find_first_not_of(' ');
                    values.push_back(first == std::string::npos ? std::string() : v.substr(first));
                }
                std::string index, kept;
                for (std::size_t p = 0; p < properties.size() && p < values.size(); ++p) {
                    if (properties[p] == "run_index INTEGER") index = values[p];
                    for (const char* key : {"status ENUM", "solution length REAL", "state_checks INTEGER",
                                            "motion_checks INTEGER", "moves INTEGER"})
                        if (properties[p] == key) kept += " " + values[p];
                }
                out.push_back(planner + " " + index + ":" + kept);
            }
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

GTEST_TEST(Shards, BenchmarkShardsAreTheUnshardedRunsRunByRun) {
    const fs::path dir = cliScratch() / "shards-benchmark";
    fs::create_directories(dir);
    const std::vector<std::string> base = {"benchmark", "--scene", "2link-boxes", "--planners", "OSP,PDFS,RRTConnect",
                                           "--runs",    "6",       "--seed",      "11"};
    const CliRun whole = runCli(with(base, {"--log", (dir / "whole.log").string()}));
    ASSERT_EQ(whole.exitCode, 0) << whole.err;
    std::vector<std::string> sharded;
    for (int k = 0; k < 3; ++k) {
        const fs::path log = dir / ("b" + std::to_string(k) + ".log");
        const CliRun r = runCli(with(base, {"--shard", std::to_string(k) + "/3", "--log", log.string()}));
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const std::vector<std::string> runs = runsOf(readWhole(log));
        EXPECT_EQ(runs.size(), 6u);  // 3 planners x runs 2k, 2k+1
        sharded.insert(sharded.end(), runs.begin(), runs.end());
    }
    std::sort(sharded.begin(), sharded.end());
    const std::vector<std::string> unsharded = runsOf(readWhole(dir / "whole.log"));
    ASSERT_EQ(unsharded.size(), 18u);
    for (const std::string& r : unsharded)  // status, length and checks read for every run
        EXPECT_GE(std::count(r.begin() + static_cast<std::ptrdiff_t>(r.find(':')), r.end(), ' '), 3) << r;
    EXPECT_EQ(sharded, unsharded);
    // Seeded apart: RRTConnect's six runs are not all one run.
    std::set<std::string> rrt;
    for (const std::string& r : unsharded)
        if (r.rfind("geometric_RRTConnect", 0) == 0) rrt.insert(r.substr(r.find(':')));
    EXPECT_GT(rrt.size(), 1u);
}

}  // namespace
