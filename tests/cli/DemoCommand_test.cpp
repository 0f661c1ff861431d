/// `sensorplan demo`: runs every algorithm on the bundled room map and prints one table; finds
/// environments/ next to the executable or through SENSORPLAN_DATA.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/CliRunner.h"

namespace {

using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::runCli;

GTEST_TEST(CliDemo, PrintsOneComparisonTable) {
    const CliRun r = runCli({"demo"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    for (const char* word : {"room-32-32-4.map", "moves", "failed", "marks", "seconds", "covered"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
    // one row per algorithm; the find-goal rows reach the goal, the coverage rows cover everything
    for (const char* row :
         {"\nosp ", "\npdfs ", "\ndfs ", "\ncover-osp ", "\ncover-pdfs ", "\ncover-pdfs-forget ", "\ncell-closing "}) {
        const std::size_t at = r.out.find(row);
        ASSERT_NE(at, std::string::npos) << row << "\n" << r.out;
        const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
        const bool findGoal = line.find("find-goal") != std::string::npos;
        EXPECT_NE(line.find(findGoal ? "reached" : "covered all"), std::string::npos) << line;
    }
}

GTEST_TEST(CliDemo, DataDirectoryFromTheEnvironment) {
    // A data folder copy: the demo must read its map from there.
    namespace fs = std::filesystem;
    const fs::path data = cliScratch() / "data";
    fs::create_directories(data / "maps");
    fs::copy_file(fs::path(SENSORPLAN_DATA_DIR) / "maps" / "room-32-32-4.map", data / "maps" / "room-32-32-4.map",
                  fs::copy_options::overwrite_existing);
    const CliRun ok = runCli({"demo"}, "SENSORPLAN_DATA=" + data.string());
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_NE(ok.out.find(data.string()), std::string::npos) << ok.out;

    // An existing folder without the map: exit 2 naming the missing file.
    const fs::path empty = cliScratch() / "empty-data";
    fs::create_directories(empty);
    const CliRun missing = runCli({"demo"}, "SENSORPLAN_DATA=" + empty.string());
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find((empty / "maps" / "room-32-32-4.map").string()), std::string::npos) << missing.err;
}

}  // namespace
