// The same seed gives the same JSON, byte for byte once the timing fields are taken out: across two
// runs of grid, plan (the sensor-based OSP and a sampling planner seeded through --seed) and cover,
// and across --threads values of reproduce. (The scene's task groups, built on every hardware
// thread for large graphs, are compared thread count by thread count in
// tests/cspace/joint_lattice_test.cpp, JointLatticeTaskGroups.TheSameGroupsOnEveryThreadCount.)
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"

namespace {

using sensorplan::test::runCli;

/// @p j without the members that measure time (seconds, plan_seconds, wall_seconds, ...), at any depth.
nlohmann::json withoutTimings(nlohmann::json j) {
    if (j.is_object()) {
        nlohmann::json out = nlohmann::json::object();
        for (auto it = j.begin(); it != j.end(); ++it) {
            const std::string& key = it.key();
            if (key.size() >= 7 && key.compare(key.size() - 7, 7, "seconds") == 0) continue;
            out[key] = withoutTimings(it.value());
        }
        return out;
    }
    if (j.is_array()) {
        for (auto& e : j) e = withoutTimings(e);
    }
    return j;
}

/// The JSON the CLI prints for @p args, timings removed, as text; fails the test on a bad exit.
std::string jsonOf(const std::vector<std::string>& args) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << args[0] << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << args[0] << ": not JSON: " << r.out.substr(0, 200);
    return withoutTimings(j).dump();
}

// Setup: each of grid (a bundled map: OSP, and cell-closing with seeded random tie-breaks), plan (OSP; RRTConnect with
// --seed 7), cover (OSP) and reproduce (fig. 7-10, 3 trials, seed 5) run twice, reproduce with
// --threads 1, 2 and 0 (one per core). Expect the JSON of the runs of one command to be identical
// once the timing fields are removed, and the timing filter to have removed only timings (the
// documents still hold their results).
GTEST_TEST(Determinism, TheSameSeedGivesTheSameJsonAcrossRunsAndThreads) {
    const std::string map = std::string(SENSORPLAN_DATA_DIR) + "/maps/room-32-32-4.map";
    const std::vector<std::vector<std::string>> commands = {
        {"grid", "--map", map, "--algorithm", "osp", "--start", "1,1", "--goal", "30,30", "--json"},
        {"grid", "--map", map, "--algorithm", "cell-closing", "--start", "1,1", "--preference", "random", "--seed",
         "11", "--json"},
        {"plan", "--scene", "2link-boxes", "--json"},
        {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--seed", "7", "--json"},
        {"cover", "--scene", "2link-boxes", "--json"},
    };
    for (const auto& c : commands) {
        const std::string first = jsonOf(c), second = jsonOf(c);
        EXPECT_EQ(first, second) << c[0] << " " << c[1] << " " << c[2];
        EXPECT_GT(first.size(), 100u) << first;
    }
    const std::vector<std::string> reproduce = {"reproduce", "--figure", "7-10", "--trials",
                                                "3",         "--seed",   "5",    "--json"};
    auto withThreads = [&](const char* n) {
        std::vector<std::string> a = reproduce;
        a.insert(a.end(), {"--threads", n});
        return jsonOf(a);
    };
    const std::string one = withThreads("1");
    EXPECT_EQ(withThreads("2"), one);
    EXPECT_EQ(withThreads("0"), one);
    EXPECT_EQ(jsonOf(reproduce), one);
    EXPECT_NE(one.find("\"measured\""), std::string::npos) << one;
}

// Setup: a document with timing members at three depths. Expect only those removed.
GTEST_TEST(Determinism, TheTimingFilterRemovesTimingsOnly) {
    const nlohmann::json j = {{"plan_seconds", 1.5},
                              {"moves", 3},
                              {"runs", {{{"seconds", 2}, {"path", {1, 2}}}}},
                              {"inner", {{"wall_seconds", 0.1}, {"second", 4}}}};
    EXPECT_EQ(withoutTimings(j).dump(), R"({"inner":{"second":4},"moves":3,"runs":[{"path":[1,2]}]})");
}

}  // namespace
