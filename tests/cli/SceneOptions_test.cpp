// What the arm subcommands share: --scene takes a file or a bundled name everywhere, --seed repeats
// OMPL's planners, the JSON names the joints and the start configuration, and coverage says how
// many cells it proved unreachable.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "sensorplan/scene/Scene.h"

namespace {

using namespace sensorplan;
using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

const std::string kData = SENSORPLAN_DATA_DIR;

nlohmann::json jsonRun(const std::vector<std::string>& args) {
    return sensorplan::test::jsonOfSuccess(runCli(args));
}

Eigen::VectorXd vectorOf(const nlohmann::json& values) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) q[static_cast<Eigen::Index>(i)] = values[i].get<double>();
    return q;
}

GTEST_TEST(CliSceneOption, EverySubcommandTakesABundledNameAndRefusesAnUnknownOneAlike) {
    const fs::path log = cliScratch() / "bench.log";
    const CliRun b = runCli({"benchmark", "--scene", "2link-boxes", "--planners", "OSP", "--runs", "1", "--time", "5",
                             "--log", log.string()});
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_NE(readWhole(log).find("2link-boxes.yaml"), std::string::npos);  // the resolved file is logged

    const std::vector<std::vector<std::string>> commands = {
        {"plan", "--scene", "no-such-scene"},
        {"cover", "--scene", "no-such-scene"},
        {"benchmark", "--scene", "no-such-scene", "--log", (cliScratch() / "x.log").string()},
        {"demo", "--scene", "no-such-scene", "--out", (cliScratch() / "demo").string()}};
    for (const auto& args : commands) {
        SCOPED_TRACE(args.front());
        const CliRun r = runCli(args);
        EXPECT_EQ(r.exitCode, 2);
        EXPECT_NE(r.err.find("--scene no-such-scene: no such file and no bundled scene of that name"),
                  std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("2link-boxes, 2link-unreachable"), std::string::npos) << r.err;
    }
}

GTEST_TEST(CliSeed, TheSameSeedRepeatsAnOmplPlannerAndTheReportedSeedRepeatsAnUnseededRun) {
    const std::vector<std::string> plan = {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--json"};
    auto seeded = [&](const std::string& seed) {
        std::vector<std::string> args = plan;
        args.insert(args.end(), {"--seed", seed});
        return jsonRun(args);
    };
    const nlohmann::json a = seeded("7"), b = seeded("7");
    EXPECT_EQ(a["seed"], 7);
    EXPECT_EQ(a["reached"], true);
    EXPECT_EQ(a["state_checks"], b["state_checks"]);
    EXPECT_EQ(a["motion_checks"], b["motion_checks"]);
    EXPECT_EQ(a["trajectory"], b["trajectory"]);
    const nlohmann::json c = seeded("8");
    EXPECT_EQ(c["seed"], 8);
    EXPECT_NE(a["trajectory"], c["trajectory"]);  // another seed, another tree

    // Unseeded, OMPL seeds from the clock and says which seed it drew: passing it repeats the run.
    const nlohmann::json free = jsonRun(plan);
    ASSERT_GT(free["seed"].get<std::uint64_t>(), 0u);
    const nlohmann::json repeat = seeded(std::to_string(free["seed"].get<std::uint64_t>()));
    EXPECT_EQ(free["state_checks"], repeat["state_checks"]);
    EXPECT_EQ(free["trajectory"], repeat["trajectory"]);

    for (const char* bad : {"0", "-1", "4294967296", "x"}) {
        SCOPED_TRACE(bad);
        std::vector<std::string> args = plan;
        args.insert(args.end(), {"--seed", bad});
        const CliRun r = runCli(args);
        EXPECT_EQ(r.exitCode, 2);
        EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
    }
}

GTEST_TEST(CliSeed, BenchmarkRecordsTheSeedItWasGiven) {
    const fs::path log = cliScratch() / "seeded.log";
    const CliRun r = runCli({"benchmark", "--scene", "2link-boxes", "--planners", "RRTConnect", "--runs", "2", "--time",
                             "5", "--seed", "7", "--log", log.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(readWhole(log).find("7 is the random seed"), std::string::npos) << readWhole(log);
}

GTEST_TEST(CliJointFields, TheJsonNamesTheJointsAndTheStartConfiguration) {
    const Scene scene = Scene::load((fs::path(kData) / "workcell-6dof.yaml").string());
    // workcell-6dof's start lies midway between lattice values: trajectory[0] (the start vertex) is
    // not the start configuration, which start_configuration gives exactly.
    const nlohmann::json j = jsonRun({"plan", "--scene", "workcell-6dof", "--json"});
    EXPECT_EQ(j["joint_names"], nlohmann::json(scene.jointNames()));
    EXPECT_EQ(vectorOf(j["start_configuration"]), scene.start());
    const Eigen::VectorXd first = vectorOf(j["trajectory"][0]);
    EXPECT_LT((first - scene.configuration(j["start_vertex"].get<VertexId>())).norm(), 1e-12);
    EXPECT_GT((first - scene.start()).norm(), 1e-6);
    EXPECT_EQ(j["trajectory"].size(), j["moves"].get<std::size_t>() + 1);  // unchanged: one entry per vertex

    const nlohmann::json o = jsonRun({"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--json"});
    EXPECT_EQ(o["joint_names"].size(), 2u);
    EXPECT_EQ(o["start_configuration"], nlohmann::json::array({-1.2, 1.0}));
    EXPECT_LT((vectorOf(o["trajectory"][0]) - vectorOf(o["start_configuration"])).norm(), 1e-12);

    const nlohmann::json c = jsonRun({"cover", "--scene", "2link-boxes", "--json"});
    EXPECT_EQ(c["joint_names"].size(), 2u);
    EXPECT_EQ(c["start_configuration"], o["start_configuration"]);
}

GTEST_TEST(CliCoverUnreachable, UnreachableMeansSomeMappedCellsWereProvedUnreachableAndSaysHowMany) {
    for (const char* name : {"2link-boxes", "scara-buckets", "2link-unreachable-wall"}) {
        SCOPED_TRACE(name);
        const nlohmann::json j = jsonRun({"cover", "--scene", name, "--json"});
        ASSERT_TRUE(j.contains("unreachable_cells")) << j.dump();
        const auto mapped = j["mapped_cells"].get<std::uint64_t>();
        const auto covered = j["covered_cells"].get<std::uint64_t>();
        const auto unreachable = j["unreachable_cells"].get<std::uint64_t>();
        EXPECT_EQ(j["stopped"], false);
        EXPECT_EQ(covered, j["reachable_cells"].get<std::uint64_t>());  // every reachable cell cleaned
        EXPECT_EQ(covered + unreachable, mapped);                       // the rest proved unreachable
        EXPECT_EQ(j["unreachable"], unreachable > 0);
    }
    const CliRun text = runCli({"cover", "--scene", "2link-boxes"});
    EXPECT_NE(text.out.find("mapped cells proved unreachable"), std::string::npos) << text.out;
}

}  // namespace
