// Every file the CLI writes goes through one writer (sensorplan/core/AtomicFile.h): a fresh
// temporary beside the target, created exclusively, renamed over it. So a link planted at the old
// predictable PATH.tmp is never followed (the file it points to stays as it was, and PATH.tmp stays
// as it was), two processes writing one path leave one of their files whole (never a mix), and a
// run killed by SIGTERM or SIGINT while it writes leaves no temporary.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"

namespace {

namespace fs = std::filesystem;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
using sensorplan::test::shellQuote;
using sensorplan::test::spawnCli;
using sensorplan::test::waitFor;

const std::string kRoom = std::string(SENSORPLAN_DATA_DIR) + "/maps/room-32-32-4.map";

std::vector<std::string> gridArgs(const std::string& start) {
    return {"grid", "--map", kRoom, "--algorithm", "cover-osp", "--start", start};
}

/// Files in @p folder whose name ends in ".tmp" (the writer's temporaries, or a planted one).
std::vector<std::string> temporaries(const fs::path& folder) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(folder))
        if (e.path().extension() == ".tmp") out.push_back(e.path().filename().string());
    return out;
}

struct Output {
    std::string name;                ///< the case, for messages
    std::vector<std::string> args;   ///< the command line, without the output flag
    std::string flag;                ///< the output flag
    fs::path target;                 ///< the file it writes
    bool folder = false;             ///< the flag names the target's folder (--plots, --out)
    std::vector<std::string> other;  ///< a second run's command line, writing other bytes (concurrency)
    int pairs = 20;                  ///< concurrent pairs: fewer for the slow commands
};

/// One run per output flag, each writing into @p folder.
std::vector<Output> everyOutputFlag(const fs::path& folder) {
    const std::vector<std::string> plan = {"plan", "--scene", "2link-boxes", "--planner"};
    const std::vector<std::string> reproduce = {"reproduce", "--figure", "7-10", "--trials", "2", "--seed"};
    const std::vector<std::string> benchmark = {"benchmark", "--scene", "2link-boxes", "--runs",
                                                "1",         "--time",  "1",           "--planners"};
    const auto with = [](std::vector<std::string> args, const std::string& last) {
        args.push_back(last);
        return args;
    };
    const std::vector<std::string> demo = {"demo", "--time", "0.2"};
    return {
        {"grid --picture png", gridArgs("1,1"), "--picture", folder / "grid.png", false, gridArgs("30,30")},
        {"grid --picture svg", gridArgs("1,1"), "--picture", folder / "grid.svg", false, gridArgs("30,30")},
        {"grid --viewer", gridArgs("1,1"), "--viewer", folder / "grid.html", false, gridArgs("30,30")},
        {"plan --picture", with(plan, "OSP"), "--picture", folder / "plan.png", false, with(plan, "PDFS"), 10},
        {"plan --viewer", with(plan, "OSP"), "--viewer", folder / "plan.html", false, with(plan, "PDFS"), 10},
        {"benchmark --log", with(benchmark, "OSP"), "--log", folder / "b.log", false, with(benchmark, "RRTConnect"), 5},
        {"reproduce --csv", with(reproduce, "1"), "--csv", folder / "rows.csv", false, with(reproduce, "2"), 5},
        {"reproduce --plots", with(reproduce, "1"), "--plots", folder / "plots" / "fig7-10.png", true,
         with(reproduce, "2"), 5},
        {"demo --out", demo, "--out", folder / "demo" / "demo.json", true, demo, 5},
    };
}

/// @p o's command line (its second run's when @p second) writing to @p target.
std::vector<std::string> commandLine(const Output& o, const fs::path& target, bool second = false) {
    std::vector<std::string> args = second ? o.other : o.args;
    args.insert(args.end(), {o.flag, (o.folder ? target.parent_path() : target).string()});
    return args;
}

// Setup: for each output flag, a symbolic link planted at TARGET.tmp pointing to a victim file,
// and (for the pictures) a folder planted at TARGET.tmp beside a second target, and beside a target
// that is a folder. Expect each run to succeed, the victim's bytes unchanged, TARGET a regular file
// (not a link), the planted link and folders still there (after the failed write too, exit 2 "is
// a folder"), and no other temporary left.
GTEST_TEST(SafeWrites, APlantedTmpLinkIsNeverFollowedForAnyOutputFlag) {
    const fs::path root = cliScratch() / "planted";
    fs::remove_all(root);
    fs::create_directories(root / "plots");
    fs::create_directories(root / "demo");
    const fs::path victim = root / "victim.txt";
    { std::ofstream(victim) << "the victim's bytes\n"; }
    for (const Output& o : everyOutputFlag(root)) {
        const fs::path planted = o.target.string() + ".tmp";
        fs::remove(planted);
        fs::create_symlink(victim, planted);
        const auto r = runCli(commandLine(o, o.target));
        ASSERT_EQ(r.exitCode, 0) << o.name << ": " << r.err;
        EXPECT_EQ(readWhole(victim), "the victim's bytes\n") << o.name << " wrote through " << planted;
        EXPECT_TRUE(fs::is_symlink(planted)) << o.name << " removed the planted link";
        EXPECT_FALSE(fs::is_symlink(o.target)) << o.name;
        EXPECT_TRUE(fs::is_regular_file(o.target)) << o.name;
        EXPECT_GT(fs::file_size(o.target), 0u) << o.name;
        fs::remove(planted);
        const std::vector<std::string> left = temporaries(o.target.parent_path());
        EXPECT_TRUE(left.empty()) << o.name << " left " << left.front();
    }
    // A folder named TARGET.tmp is not ours: it stays, the picture is written all the same.
    const fs::path picture = root / "folder-beside.png";
    fs::create_directories(picture.string() + ".tmp");
    std::vector<std::string> args = gridArgs("1,1");
    args.insert(args.end(), {"--picture", picture.string()});
    const auto r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_directory(picture.string() + ".tmp"));
    EXPECT_TRUE(fs::is_regular_file(picture));
    // A failed write (the target is a folder) leaves it too.
    const fs::path taken = root / "taken.png";
    fs::create_directories(taken);
    fs::create_directories(taken.string() + ".tmp");
    args = gridArgs("1,1");
    args.insert(args.end(), {"--picture", taken.string()});
    const auto failed = runCli(args);
    EXPECT_EQ(failed.exitCode, 2) << failed.err;
    EXPECT_NE(failed.err.find("is a folder"), std::string::npos) << failed.err;
    EXPECT_TRUE(fs::is_directory(taken.string() + ".tmp"));
}

/// What makes a file of @p o whole, up to what differs from run to run. Most outputs repeat byte for
/// byte (the bytes themselves). Benchmark's log carries timings, estimates and addresses: its lines
/// with every number masked, each run's line of progress samples emptied (OMPL samples the progress
/// properties every 0.05 s of a solve, so a run slowed by a loaded machine or a sanitizer has more
/// samples, "#,#,#,#,#,;#,#,#,#,#,;", and a run under 0.05 s an empty line), and a run of equal
/// masked lines as one.
/// demo.json carries timings and OMPL's planners' outcomes within 0.2 s: whether it parses, its
/// top-level keys and its arrays' sizes.
std::string shape(const Output& o, const std::string& bytes) {
    if (o.flag == "--log") {  // addresses first: 0x55d3e41f91f0 would be masked to a varying #x#d#e#f#f#
        const std::string addressesMasked = std::regex_replace(bytes, std::regex("0x[0-9a-fA-F]+"), "#");
        std::istringstream masked(std::regex_replace(addressesMasked, std::regex("[-+]?[0-9][0-9.eE+-]*"), "#"));
        std::string out, previous;
        const std::regex progressRow("[#,;]*;");
        for (std::string line; std::getline(masked, line);) {
            if (std::regex_match(line, progressRow)) line.clear();  // as a run without samples writes it
            if (out.empty() || line != previous) out += line + "\n";
            previous = line;
        }
        return out;
    }
    if (o.flag != "--out") return bytes;
    const nlohmann::json j = nlohmann::json::parse(bytes, nullptr, /*allow_exceptions=*/false);
    if (!j.is_object() || bytes.empty() || bytes.back() != '\n') return "not a whole JSON object";
    std::string out;
    for (const auto& [key, value] : j.items())
        out += key + ":" + (value.is_array() ? std::to_string(value.size()) : value.type_name()) + " ";
    return out;
}

/// The first line where @p a and @p b differ, both sides, for messages.
std::string firstDifference(const std::string& a, const std::string& b) {
    std::istringstream x(a), y(b);
    for (int line = 1; x || y; ++line) {
        std::string p, q;
        std::getline(x, p);
        std::getline(y, q);
        if (p != q) return "line " + std::to_string(line) + ": \"" + p + "\" vs \"" + q + "\"";
    }
    return "none";
}

// Setup: for every output flag of the planted-link test, pairs of processes writing the same path
// at once (20 for grid, 10 for plan, 5 for benchmark, reproduce and demo: the slow ones), the
// two of a pair drawing different runs (grid start 1,1 and 30,30, plan OSP and PDFS, benchmark OSP
// and RRTConnect, reproduce seed 1 and 2; demo's two alike, its timings differ by themselves), each
// pausing 30 ms between writing its temporary and renaming it (SENSORPLAN_TEST_WRITE_PAUSE_MS) so
// their writes overlap. Oracle: each of the two runs alone, written to a folder of its own, and the
// two different (shape: the log's numbers masked, demo.json parsed). Expect both processes to exit
// 0 and the file, after each pair, to be one of the two runs' files (a whole file, never a mix),
// and no temporary left.
GTEST_TEST(SafeWrites, TwoConcurrentWritersLeaveOneWholeFile) {
    const fs::path root = cliScratch() / "concurrent";
    fs::remove_all(root);
    const std::vector<Output> shared = everyOutputFlag(root / "shared");
    const std::vector<Output> alone[2] = {everyOutputFlag(root / "alone0"), everyOutputFlag(root / "alone1")};
    for (std::size_t i = 0; i < shared.size(); ++i) {
        const Output& o = shared[i];
        std::string reference[2];
        for (int k = 0; k < 2; ++k) {
            fs::create_directories(alone[k][i].target.parent_path());
            const auto r = runCli(commandLine(o, alone[k][i].target, k == 1));
            ASSERT_EQ(r.exitCode, 0) << o.name << ": " << r.err;
            reference[k] = shape(o, readWhole(alone[k][i].target));
            ASSERT_FALSE(reference[k].empty()) << o.name;
        }
        ASSERT_NE(reference[0], "not a whole JSON object") << o.name;
        if (o.other != o.args) {
            ASSERT_NE(reference[0], reference[1]) << o.name << ": the two runs must differ for the oracle to tell";
        }
        fs::create_directories(o.target.parent_path());
        int seen[2] = {0, 0};
        for (int pair = 0; pair < o.pairs; ++pair) {
            pid_t pids[2];
            for (int k = 0; k < 2; ++k) {
                pids[k] = spawnCli(commandLine(o, o.target, k == 1), {"SENSORPLAN_TEST_WRITE_PAUSE_MS=30"});
                ASSERT_GT(pids[k], 0);
            }
            for (pid_t pid : pids) {
                const int status = waitFor(pid);
                EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << o.name << " pair " << pair;
            }
            const std::string written = readWhole(o.target);
            const std::string got = shape(o, written);
            const bool whole = got == reference[0] || got == reference[1];
            EXPECT_TRUE(whole) << o.name << " pair " << pair << ": " << written.size() << " bytes, neither run's file ("
                               << reference[0].size() << " or " << reference[1].size()
                               << " bytes of shape), first difference " << firstDifference(got, reference[0]) << ", "
                               << firstDifference(got, reference[1]);
            if (whole) ++seen[got == reference[0] ? 0 : 1];
        }
        EXPECT_EQ(seen[0] + seen[1], o.pairs) << o.name;
        const std::vector<std::string> left = temporaries(o.target.parent_path());
        EXPECT_TRUE(left.empty()) << o.name << " left " << left.front();
    }
}

// Setup: every output flag of the planted-link test, made to pause 20 s between writing the
// temporary and renaming it; once a temporary is in the target's folder (demo and --plots write
// pictures before it: the first of them), the process gets SIGTERM (then, in a second run, SIGINT).
// Expect the process killed by that signal (the handler re-raises it), no temporary left in the
// folder, and no target file.
GTEST_TEST(SafeWrites, AKilledRunLeavesNoTemporary) {
    const fs::path root = cliScratch() / "killed";
    for (const int sig : {SIGTERM, SIGINT}) {
        for (const Output& o : everyOutputFlag(root)) {
            fs::remove_all(root);
            fs::create_directories(o.target.parent_path());
            const fs::path folder = o.target.parent_path();
            const pid_t pid = spawnCli(commandLine(o, o.target), {"SENSORPLAN_TEST_WRITE_PAUSE_MS=20000"});
            ASSERT_GT(pid, 0);
            bool appeared = false;
            for (int i = 0; i < 6000 && !appeared; ++i) {  // up to 60 s for the run and its write to start
                appeared = !temporaries(folder).empty();
                if (!appeared) std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            EXPECT_TRUE(appeared) << o.name << ": no temporary was ever written";
            ::kill(pid, sig);
            const int status = waitFor(pid);
            EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig)
                << o.name << " signal " << sig << ": status " << status;
            const std::vector<std::string> left = temporaries(folder);
            EXPECT_TRUE(left.empty()) << o.name << " signal " << sig << " left " << left.front();
            EXPECT_FALSE(fs::exists(o.target)) << o.name;
        }
    }
}

}  // namespace
