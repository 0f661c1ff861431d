// `sensorplan reactive` through the real CLI binary: its JSON, its bad input, its picture and viewer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>

#include <nlohmann/json.hpp>

#include "common/CliJson.h"
#include "common/CliRunner.h"
#include "common/PngHeader.h"

namespace {

using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
namespace fs = std::filesystem;

const std::string kData = SENSORPLAN_DATA_DIR;

// Setup: `reactive --scene scara-buckets --json --rate 20` (a bundled name, 20 Hz to be quick).
// Expect: every documented field; covered == reachable (the oracle), ended by the doors; the visits
// add up to the cells entered (moves + the start) and max_visits is their maximum.
GTEST_TEST(CliReactive, JsonHasTheFieldsAndCoversTheBucketsScene) {
    const CliRun r = runCli({"reactive", "--scene", "scara-buckets", "--json", "--rate", "20"});
    const nlohmann::json j = sensorplan::test::jsonOfSuccess(r);
    for (const char* field : {"covered_cells", "reachable_cells", "max_visits", "visits", "contacts", "path_length",
                              "control_steps", "terminated_by", "moves", "failed_moves", "closed_cells"})
        ASSERT_TRUE(j.contains(field)) << field << " missing: " << j.dump();
    EXPECT_EQ(j["terminated_by"], "doors");
    EXPECT_EQ(j["covered_cells"], j["reachable_cells"]);
    EXPECT_GT(j["reachable_cells"].get<int>(), 100);
    const std::vector<int> visits = j["visits"].get<std::vector<int>>();
    EXPECT_EQ(visits.size(), 18u * 18u);
    EXPECT_EQ(std::accumulate(visits.begin(), visits.end(), 0), j["moves"].get<int>() + 1);
    EXPECT_EQ(*std::max_element(visits.begin(), visits.end()), j["max_visits"].get<int>());
    EXPECT_GT(j["contacts"].get<int>(), 0);
    EXPECT_GT(j["path_length"].get<double>(), 10.0);
    EXPECT_GT(j["control_steps"].get<int>(), 0);
}

// Setup: a scene path that does not exist; a scene whose arm is planar; --rate 0 and nan.
// Expect: exit 2, each message naming the file (and field and value) or the option.
GTEST_TEST(CliReactive, BadInputExitsTwoNamingFileFieldAndValue) {
    const CliRun missing = runCli({"reactive", "--scene", "no/such/scene.yaml"});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("no/such/scene.yaml"), std::string::npos) << missing.err;
    const CliRun planar = runCli({"reactive", "--scene", kData + "/2link-boxes.yaml"});
    EXPECT_EQ(planar.exitCode, 2);
    EXPECT_NE(planar.err.find("2link-boxes.yaml: arm.type: planar"), std::string::npos) << planar.err;
    const CliRun rate = runCli({"reactive", "--scene", "scara-buckets", "--rate", "0"});
    EXPECT_EQ(rate.exitCode, 2);
    EXPECT_NE(rate.err.find("--rate"), std::string::npos) << rate.err;
    // NaN passed CLI11's range check (every comparison with it is false) and ended as an internal error.
    const CliRun nanRate = runCli({"reactive", "--scene", "scara-buckets", "--rate", "nan"});
    EXPECT_EQ(nanRate.exitCode, 2) << nanRate.err;
    EXPECT_NE(nanRate.err.find("--rate"), std::string::npos) << nanRate.err;
    EXPECT_NE(nanRate.err.find("nan"), std::string::npos) << nanRate.err;
    const CliRun picture = runCli({"reactive", "--scene", "scara-buckets", "--picture", "x.gif"});
    EXPECT_EQ(picture.exitCode, 2);
    EXPECT_NE(picture.err.find("x.gif"), std::string::npos) << picture.err;
}

// Setup: the empty scene (fig. 3-3) with --picture PNG and --viewer HTML.
// Expect: a PNG of the picture's size; an HTML page with the run's data embedded.
GTEST_TEST(CliReactive, WritesThePictureAndTheViewer) {
    const fs::path png = cliScratch() / "reactive-empty.png", html = cliScratch() / "reactive-empty.html";
    const CliRun r = runCli(
        {"reactive", "--scene", "scara-empty", "--rate", "20", "--picture", png.string(), "--viewer", html.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const sensorplan::testing::PngHeader h = sensorplan::testing::readPngHeader(png);
    EXPECT_TRUE(h.png);
    EXPECT_GT(h.width, 300u);
    EXPECT_GT(h.bytes, 10000u);
    const std::string page = readWhole(html);
    EXPECT_NE(page.find("reactive controller"), std::string::npos);
    EXPECT_NE(page.find("\"cells\""), std::string::npos);
    EXPECT_NE(r.out.find("covered"), std::string::npos) << r.out;
}

}  // namespace
