// `sensorplan reproduce` end to end: exit codes, JSON rows, CSV and plot files.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"
#include "common/ScratchDir.h"
#include "common/ThesisTable.h"

namespace {

namespace fs = std::filesystem;
using sensorplan::test::CliRun;
using sensorplan::test::readWhole;

CliRun reproduce(std::vector<std::string> args) {
    args.insert(args.begin(), "reproduce");
    return sensorplan::test::runCli(args);
}

TEST(CliReproduce, UnknownFigureExitsTwoNamingIt) {
    const CliRun r = reproduce({"--figure", "7-11", "--figure", "7-99", "--trials", "2"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("7-99"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown figure"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(CliReproduce, BadTrialsExitTwo) {
    for (const char* bad : {"0", "abc", "-5", "2.5"}) {
        const CliRun r = reproduce({"--figure", "7-10", "--trials", bad});
        EXPECT_EQ(r.exitCode, 2) << bad;
        EXPECT_NE(r.err.find("--trials"), std::string::npos) << r.err;
    }
    const CliRun both = reproduce({"--figure", "7-10", "--trials", "2", "--json", "--csv", "x.csv"});
    EXPECT_EQ(both.exitCode, 2);
    EXPECT_NE(both.err.find("--csv"), std::string::npos) << both.err;
    const CliRun seed = reproduce({"--figure", "7-10", "--trials", "2", "--seed", "x1"});
    EXPECT_EQ(seed.exitCode, 2);
}

TEST(CliReproduce, JsonRowsCarryEveryFieldAndRepeatPerSeed) {
    const CliRun r = reproduce({"--figure", "7-11", "--figure", "7-21", "--trials", "5", "--seed", "9", "--json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json rows = nlohmann::json::parse(r.out);
    ASSERT_TRUE(rows.is_array());
    ASSERT_GE(rows.size(), 10u);
    for (const auto& row : rows) {
        for (const char* key :
             {"figure", "quantity", "thesis", "measured", "unit", "trials", "definition", "standard_error", "role"})
            EXPECT_TRUE(row.contains(key)) << key << " in " << row.dump();
        EXPECT_TRUE(row["measured"].is_number());
        EXPECT_TRUE(row["thesis"].is_string() || row["thesis"].is_null());
        EXPECT_TRUE(row["standard_error"].is_number() || row["standard_error"].is_null());
        // Every row the figure reports as its number, another statistic or a sensitivity carries
        // a standard error and the thesis's value beside it.
        if (row["role"] != "detail") {
            EXPECT_TRUE(row["standard_error"].is_number()) << row.dump();
            EXPECT_TRUE(row["thesis"].is_string()) << row.dump();
        }
    }
    std::map<std::string, std::map<std::string, int>> roles;  // figure -> role -> rows
    for (const auto& row : rows) ++roles[row["figure"].get<std::string>()][row["role"].get<std::string>()];
    for (const char* figure : {"7-11", "7-21"}) {
        EXPECT_EQ(roles[figure]["headline"], 1) << figure;
        EXPECT_GE(roles[figure]["alternative"], 2) << figure;
        EXPECT_GE(roles[figure]["sensitivity"], 1) << figure;
    }
    EXPECT_EQ(rows[0]["role"], "headline");
    EXPECT_EQ(rows[0]["figure"], "7-11");
    // The headline's thesis value is the one docs/RESULTS.md records for the figure.
    const auto thesis = sensorplan::testing::thesisTable();
    ASSERT_TRUE(thesis.count("7-11")) << "docs/RESULTS.md's summary table lacks 7-11";
    EXPECT_EQ(rows[0]["thesis"], thesis.at("7-11"));
    EXPECT_EQ(rows[0]["trials"], 5);
    EXPECT_EQ(rows.back()["figure"], "7-21");
    const CliRun again =
        reproduce({"--figure", "7-11", "--figure", "7-21", "--trials", "5", "--seed", "9", "--json", "--threads", "1"});
    EXPECT_EQ(again.out, r.out);
}

TEST(CliReproduce, WritesCsvAndPlots) {
    const sensorplan::testing::ScratchDir dir("reproduce-files");
    const fs::path csv = dir / "rows.csv", plots = dir / "plots";
    const CliRun r = reproduce({"--figure", "7-10", "--trials", "4", "--csv", csv.string(), "--plots", plots.string()});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(
        readWhole(csv).rfind("figure,quantity,thesis,measured,unit,trials,definition,standard_error,role\n7-10,", 0),
        0u);
    EXPECT_NE(readWhole(csv).find(",sensitivity\n"), std::string::npos) << "the sensitivity rows are in the CSV";
    EXPECT_EQ(readWhole(plots / "fig7-10.png").substr(1, 3), "PNG");
    EXPECT_NE(readWhole(plots / "fig7-10.svg").find("<svg"), std::string::npos);
    const CliRun table = reproduce({"--figure", "7-10", "--trials", "4"});
    ASSERT_EQ(table.exitCode, 0) << table.err;
    const auto thesis = sensorplan::testing::thesisTable();
    ASSERT_TRUE(thesis.count("7-10")) << "docs/RESULTS.md's summary table lacks 7-10";
    EXPECT_NE(table.out.find(thesis.at("7-10")), std::string::npos) << table.out;
    EXPECT_NE(table.out.find("Definitions:"), std::string::npos);
    EXPECT_NE(table.out.find("sensitivity, f ~ U[0, 0.1]"), std::string::npos) << table.out;
}

}  // namespace
