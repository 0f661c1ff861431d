// `sensorplan reproduce` end to end: exit codes, JSON rows, CSV and plot files.
// The binary is SENSORPLAN_CLI, or the environment variable of that name when set.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

CliRun reproduce(const std::string& args) {
#ifdef SENSORPLAN_CLI
    std::string cli = SENSORPLAN_CLI;
#else
    std::string cli = "sensorplan";
#endif
    if (const char* env = std::getenv("SENSORPLAN_CLI")) cli = env;
    // One folder per test process: ctest -j runs the cases of this file side by side.
    const fs::path dir = fs::temp_directory_path() / ("sensorplan_reproduce_cli-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path out = dir / "stdout", err = dir / "stderr";
    const std::string command =
        "'" + cli + "' reproduce " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int status = std::system(command.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

TEST(ReproduceCli, UnknownFigureExitsTwoNamingIt) {
    const CliRun r = reproduce("--figure 7-11 --figure 7-99 --trials 2");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("7-99"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown figure"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(ReproduceCli, BadTrialsExitTwo) {
    for (const char* bad : {"0", "abc", "-5", "2.5"}) {
        const CliRun r = reproduce(std::string("--figure 7-10 --trials ") + bad);
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_NE(r.err.find("--trials"), std::string::npos) << r.err;
    }
    const CliRun both = reproduce("--figure 7-10 --trials 2 --json --csv x.csv");
    EXPECT_EQ(both.code, 2);
    EXPECT_NE(both.err.find("--csv"), std::string::npos) << both.err;
    const CliRun seed = reproduce("--figure 7-10 --trials 2 --seed x1");
    EXPECT_EQ(seed.code, 2);
}

TEST(ReproduceCli, JsonRowsCarryEveryFieldAndRepeatPerSeed) {
    const CliRun r = reproduce("--figure 7-11 --figure 7-21 --trials 5 --seed 9 --json");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json rows = nlohmann::json::parse(r.out);
    ASSERT_TRUE(rows.is_array());
    ASSERT_GE(rows.size(), 10u);
    for (const auto& row : rows) {
        for (const char* key : {"figure", "quantity", "thesis", "measured", "unit", "trials", "definition"})
            EXPECT_TRUE(row.contains(key)) << key << " in " << row.dump();
        EXPECT_TRUE(row["measured"].is_number());
        EXPECT_TRUE(row["thesis"].is_string() || row["thesis"].is_null());
    }
    EXPECT_EQ(rows[0]["figure"], "7-11");
    EXPECT_EQ(rows[0]["thesis"], "5.23%");
    EXPECT_EQ(rows[0]["trials"], 5);
    EXPECT_EQ(rows.back()["figure"], "7-21");
    const CliRun again = reproduce("--figure 7-11 --figure 7-21 --trials 5 --seed 9 --json --threads 1");
    EXPECT_EQ(again.out, r.out);
}

TEST(ReproduceCli, WritesCsvAndPlots) {
    const fs::path dir = fs::temp_directory_path() / ("sensorplan_reproduce_files-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const fs::path csv = dir / "rows.csv", plots = dir / "plots";
    fs::create_directories(dir);
    const CliRun r =
        reproduce("--figure 7-10 --trials 4 --csv '" + csv.string() + "' --plots '" + plots.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(slurp(csv).rfind("figure,quantity,thesis,measured,unit,trials,definition\n7-10,", 0), 0u);
    EXPECT_EQ(slurp(plots / "fig7-10.png").substr(1, 3), "PNG");
    EXPECT_NE(slurp(plots / "fig7-10.svg").find("<svg"), std::string::npos);
    const CliRun table = reproduce("--figure 7-10 --trials 4");
    ASSERT_EQ(table.code, 0) << table.err;
    EXPECT_NE(table.out.find("3.97%"), std::string::npos) << table.out;
    EXPECT_NE(table.out.find("Definitions:"), std::string::npos);
    fs::remove_all(dir);
}

}  // namespace
