// Every write the CLI makes is checked and reported: a log, viewer or demo.json that cannot be
// written is exit 2 naming the option, the path and the reason (never OMPL's fallback file, never
// "written" for a file that is not); a result that never reached stdout is exit 2 with a message.
// And the inputs a hostile replay found passing: endless time budgets, a folder or an overlong name
// as a scene, a scene of two YAML documents, a 100 kB option value echoed whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/CliRunner.h"

namespace {

namespace fs = std::filesystem;
using sensorplan::test::cliBinary;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
using sensorplan::test::shellQuote;

/// Runs the CLI with stdout redirected as @p redirect says ("> /dev/full", ">&-"); stderr kept.
sensorplan::test::CliRun runWithStdout(const std::vector<std::string>& args, const std::string& redirect) {
    const fs::path err = cliScratch() / "stdout-test.err";
    std::string cmd = shellQuote(cliBinary());
    for (const std::string& a : args) cmd += " " + shellQuote(a);
    cmd += " </dev/null " + redirect + " 2>" + shellQuote(err.string());
    const int status = std::system(cmd.c_str());
    sensorplan::test::CliRun r;
    if (status != -1 && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    r.err = readWhole(err);
    return r;
}

// Setup: benchmark --log naming a folder, a file in a folder that does not exist, and /dev/full,
// run in a scratch working directory. Expect exit 2 naming --log, the path and the reason; no
// "log written"; and no ompl_*.log fallback file in the working directory.
GTEST_TEST(WriteErrors, ABenchmarkLogThatCannotBeWrittenIsAnErrorNotOmplsFallbackFile) {
    const fs::path work = cliScratch() / "benchmark-cwd";
    fs::create_directories(work);
    const std::vector<std::pair<std::string, std::string>> cases = {
        {work.string(), "is a folder"},
        {(work / "missing" / "b.log").string(), "does not exist"},
        {"/dev/full", "No space left on device"},
    };
    for (const auto& [log, reason] : cases) {
        const auto r = runCli(
            {"benchmark", "--scene", "2link-boxes", "--planners", "OSP", "--runs", "1", "--time", "1", "--log", log},
            "cd " + shellQuote(work.string()) + " &&");
        EXPECT_EQ(r.exitCode, 2) << log << ": " << r.err;
        EXPECT_NE(r.err.find("--log \"" + log + "\""), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
        EXPECT_EQ(r.out.find("log written"), std::string::npos) << r.out;
    }
    for (const auto& e : fs::directory_iterator(work))
        EXPECT_NE(e.path().filename().string().rfind("ompl_", 0), 0u) << "OMPL's fallback log: " << e.path();
}

// Setup: demo with --out a folder holding a folder named demo.json. Expect exit 2 naming demo.json
// and "is a folder".
GTEST_TEST(WriteErrors, ADemoJsonThatCannotBeWrittenIsAnError) {
    const fs::path out = cliScratch() / "demo-out";
    fs::create_directories(out / "demo.json");
    const auto r = runCli({"demo", "--out", out.string(), "--time", "0.2"});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("demo.json"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
}

// Setup: reproduce --plots into a new folder; into a path that is a file; into a folder where the
// plot's name is taken by a folder; and --csv naming a folder. Expect the plots written whole (the
// PNG and SVG, no PATH.tmp left beside them), and exit 2 for each bad path naming the option, the
// path and the reason: the file and the folder refused before the experiment runs (no output),
// the taken name when the plot is written, with nothing half-written left.
GTEST_TEST(WriteErrors, PlotsAndCsvAreWrittenWholeOrRefusedNamingThePath) {
    const fs::path root = cliScratch() / "plots";
    fs::remove_all(root);
    fs::create_directories(root);
    const std::vector<std::string> figure = {"reproduce", "--figure", "7-10", "--trials", "2"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = figure;
        a.insert(a.end(), extra.begin(), extra.end());
        return runCli(a);
    };
    const fs::path good = root / "good";
    const auto ok = with({"--plots", good.string()});
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(good)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"fig7-10.png", "fig7-10.svg"}));

    const fs::path file = root / "a-file";
    std::ofstream(file) << "x";
    const auto onFile = with({"--plots", file.string()});
    EXPECT_EQ(onFile.exitCode, 2) << onFile.err;
    EXPECT_NE(onFile.err.find("--plots \"" + file.string() + "\": cannot create the directory"), std::string::npos)
        << onFile.err;
    EXPECT_TRUE(onFile.out.empty()) << onFile.out;

    const fs::path taken = root / "taken";
    fs::create_directories(taken / "fig7-10.png");
    const auto onTaken = with({"--plots", taken.string()});
    EXPECT_EQ(onTaken.exitCode, 2) << onTaken.err;
    EXPECT_NE(onTaken.err.find("--plots \"" + taken.string() + "\": picture \"" + (taken / "fig7-10.png").string() +
                               "\": cannot write the file"),
              std::string::npos)
        << onTaken.err;
    for (const auto& e : fs::directory_iterator(taken))
        EXPECT_NE(e.path().extension(), ".tmp") << "half-written: " << e.path();

    const auto csv = with({"--csv", root.string()});
    EXPECT_EQ(csv.exitCode, 2) << csv.err;
    EXPECT_NE(csv.err.find("--csv \"" + root.string() + "\": is a folder"), std::string::npos) << csv.err;
    EXPECT_TRUE(csv.out.empty()) << csv.out;
}

// Setup: plan with stdout on /dev/full, and with stdout closed. Expect exit 2 and a message on
// stderr saying standard output could not be written (and why, where it can be told).
GTEST_TEST(WriteErrors, AResultThatNeverReachedStandardOutputIsAnError) {
    const auto full = runWithStdout({"plan", "--scene", "2link-boxes", "--json"}, ">/dev/full");
    EXPECT_EQ(full.exitCode, 2) << full.err;
    EXPECT_NE(full.err.find("cannot write to standard output"), std::string::npos) << full.err;
    const auto closed = runWithStdout({"plan", "--scene", "2link-boxes", "--json"}, ">&-");
    EXPECT_EQ(closed.exitCode, 2) << closed.err;
    EXPECT_NE(closed.err.find("cannot write to standard output: it is closed"), std::string::npos) << closed.err;
}

// Setup: --time of 1e10, inf, nan, 0 and -1 on plan (RRTConnect), demo and benchmark. Expect each
// refused with exit 2 naming --time, the value and the largest allowed (1e6 s).
GTEST_TEST(WriteErrors, TimeBudgetsAreFiniteAndCapped) {
    for (const char* t : {"1e10", "inf", "nan", "0", "-1"}) {
        for (const std::vector<std::string>& base :
             {std::vector<std::string>{"plan", "--scene", "2link-boxes", "--planner", "RRTConnect"},
              std::vector<std::string>{"benchmark", "--scene", "2link-boxes", "--planners", "OSP", "--runs", "1",
                                       "--log", (cliScratch() / "t.log").string()},
              std::vector<std::string>{"demo", "--out", (cliScratch() / "demo-time").string()}}) {
            std::vector<std::string> args = base;
            args.insert(args.end(), {"--time", t});
            const auto r = runCli(args);
            EXPECT_EQ(r.exitCode, 2) << base[0] << " --time " << t << ": " << r.err;
            EXPECT_NE(r.err.find("--time"), std::string::npos) << r.err;
            EXPECT_TRUE(r.out.empty()) << base[0] << " --time " << t << " ran: " << r.out.substr(0, 200);
        }
    }
    const auto r = runCli({"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--time", "1e10"});
    EXPECT_NE(r.err.find("at most 1000000"), std::string::npos) << r.err;
}

// Setup: --scene naming a folder, a 300-character name, and a file of two YAML documents; grid with
// a 100 kB --start. Expect exit 2 each: "is a folder", "File name too long" with the name cut to a
// prefix, the line where the second document starts, and an error far shorter than the value.
GTEST_TEST(WriteErrors, SceneArgumentsAndLongValuesGetPreciseBoundedMessages) {
    const auto folder = runCli({"plan", "--scene", cliScratch().string()});
    EXPECT_EQ(folder.exitCode, 2);
    EXPECT_NE(folder.err.find("is a folder, not a scene file"), std::string::npos) << folder.err;

    const std::string longName(300, 'a');
    const auto tooLong = runCli({"plan", "--scene", longName});
    EXPECT_EQ(tooLong.exitCode, 2);
    EXPECT_NE(tooLong.err.find("File name too long"), std::string::npos) << tooLong.err;
    EXPECT_NE(tooLong.err.find("(300 characters)"), std::string::npos) << tooLong.err;
    EXPECT_LT(tooLong.err.size(), 400u);

    const fs::path twoDocs = cliScratch() / "two-documents.yaml";
    { std::ofstream(twoDocs) << "name: a\n---\nname: b\n"; }
    const auto docs = runCli({"plan", "--scene", twoDocs.string()});
    EXPECT_EQ(docs.exitCode, 2);
    EXPECT_NE(docs.err.find(twoDocs.string() + ":3:"), std::string::npos) << docs.err;
    EXPECT_NE(docs.err.find("2 YAML documents"), std::string::npos) << docs.err;

    const std::string room = (fs::path(SENSORPLAN_DATA_DIR) / "maps" / "room-32-32-4.map").string();
    const std::string huge(100000, '7');
    const auto start = runCli({"grid", "--map", room, "--algorithm", "osp", "--start", huge, "--goal", "30,30"});
    EXPECT_EQ(start.exitCode, 2);
    EXPECT_NE(start.err.find("--start"), std::string::npos) << start.err.substr(0, 300);
    EXPECT_LT(start.err.size(), 2000u) << "the 100 kB value is echoed: " << start.err.size() << " bytes";
}

}  // namespace
