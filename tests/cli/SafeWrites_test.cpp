// Every file the CLI writes goes through one writer (sensorplan/core/AtomicFile.h): a fresh
// temporary beside the target, created exclusively, renamed over it. So a link planted at the old
// predictable PATH.tmp is never followed (the file it points to stays as it was, and PATH.tmp stays
// as it was), two processes writing one path leave one of their files whole (never a mix), and a
// run killed by SIGTERM or SIGINT while it writes leaves no temporary.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "common/CliRunner.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using sensorplan::test::cliBinary;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
using sensorplan::test::shellQuote;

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
    std::string name;               ///< the case, for messages
    std::vector<std::string> args;  ///< the command line, without the output flag
    std::string flag;               ///< the output flag
    fs::path target;                ///< the file it writes
    bool folder = false;            ///< the flag names the target's folder (--plots, --out)
};

/// One run per output flag, each writing into @p folder.
std::vector<Output> everyOutputFlag(const fs::path& folder) {
    const std::vector<std::string> plan = {"plan", "--scene", "2link-boxes", "--planner", "OSP"};
    const std::vector<std::string> reproduce = {"reproduce", "--figure", "7-10", "--trials", "2"};
    return {
        {"grid --picture png", gridArgs("1,1"), "--picture", folder / "grid.png"},
        {"grid --picture svg", gridArgs("1,1"), "--picture", folder / "grid.svg"},
        {"grid --viewer", gridArgs("1,1"), "--viewer", folder / "grid.html"},
        {"plan --picture", plan, "--picture", folder / "plan.png"},
        {"plan --viewer", plan, "--viewer", folder / "plan.html"},
        {"benchmark --log",
         {"benchmark", "--scene", "2link-boxes", "--planners", "OSP", "--runs", "1", "--time", "1"},
         "--log",
         folder / "b.log"},
        {"reproduce --csv", reproduce, "--csv", folder / "rows.csv"},
        {"reproduce --plots", reproduce, "--plots", folder / "plots" / "fig7-10.png", true},
        {"demo --out", {"demo", "--time", "0.2"}, "--out", folder / "demo" / "demo.json", true},
    };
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
        std::vector<std::string> args = o.args;
        args.insert(args.end(), {o.flag, (o.folder ? o.target.parent_path() : o.target).string()});
        const auto r = runCli(args);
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

/// Starts `sensorplan args` with @p env added, stdout and stderr to /dev/null. @return its pid.
pid_t spawnCli(const std::vector<std::string>& args, const std::vector<std::string>& env) {
    std::vector<std::string> argv = {cliBinary()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> argvp;
    for (std::string& a : argv) argvp.push_back(a.data());
    argvp.push_back(nullptr);
    std::vector<std::string> environment(env);
    for (char** e = environ; *e != nullptr; ++e) environment.emplace_back(*e);
    std::vector<char*> envp;
    for (std::string& e : environment) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    // The signals at their defaults in the child, whatever the test runner set.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attr, &all);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = -1;
    const int spawned = posix_spawn(&pid, argvp[0], &actions, &attr, argvp.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    return spawned == 0 ? pid : -1;
}

int waitFor(pid_t pid) {
    int status = -1;
    while (waitpid(pid, &status, 0) == -1 && errno == EINTR) {
    }
    return status;
}

// Setup: for a PNG, an SVG and a viewer page, 20 pairs of processes writing the same path at once,
// the two of a pair drawing different runs (start 1,1 and 30,30), each pausing 30 ms between
// writing its temporary and renaming it (SENSORPLAN_TEST_WRITE_PAUSE_MS) so their writes overlap.
// Oracle: each of the two runs alone, written to its own file. Expect both processes to exit 0 and
// the file, after each pair, to be byte for byte one of the two runs' files (a whole file, never a
// mix), and no temporary left.
GTEST_TEST(SafeWrites, TwoConcurrentWritersLeaveOneWholeFile) {
    const fs::path root = cliScratch() / "concurrent";
    fs::remove_all(root);
    fs::create_directories(root);
    for (const std::string flag : {"png", "svg", "html"}) {
        const std::string option = flag == "html" ? "--viewer" : "--picture";
        std::string reference[2];
        const std::string starts[2] = {"1,1", "30,30"};
        for (int k = 0; k < 2; ++k) {
            const fs::path alone = root / ("alone" + std::to_string(k) + "." + flag);
            std::vector<std::string> args = gridArgs(starts[k]);
            args.insert(args.end(), {option, alone.string()});
            const auto r = runCli(args);
            ASSERT_EQ(r.exitCode, 0) << r.err;
            reference[k] = readWhole(alone);
        }
        ASSERT_NE(reference[0], reference[1]) << flag << ": the two runs must differ for the oracle to tell";
        const fs::path shared = root / ("shared." + flag);
        int seen[2] = {0, 0};
        for (int pair = 0; pair < 20; ++pair) {
            pid_t pids[2];
            for (int k = 0; k < 2; ++k) {
                std::vector<std::string> args = gridArgs(starts[k]);
                args.insert(args.end(), {option, shared.string()});
                pids[k] = spawnCli(args, {"SENSORPLAN_TEST_WRITE_PAUSE_MS=30"});
                ASSERT_GT(pids[k], 0);
            }
            for (pid_t pid : pids) {
                const int status = waitFor(pid);
                EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << flag << " pair " << pair;
            }
            const std::string written = readWhole(shared);
            const bool whole = written == reference[0] || written == reference[1];
            EXPECT_TRUE(whole) << flag << " pair " << pair << ": " << written.size() << " bytes, neither run's file ("
                               << reference[0].size() << " or " << reference[1].size() << " bytes)";
            if (whole) ++seen[written == reference[0] ? 0 : 1];
        }
        EXPECT_EQ(seen[0] + seen[1], 20) << flag;
        EXPECT_TRUE(temporaries(root).empty()) << flag << ": " << temporaries(root).front();
    }
}

// Setup: grid --viewer and --picture (png) made to pause 20 s between writing the temporary and
// renaming it; once the temporary is on disk, the process gets SIGTERM (then, in a second run,
// SIGINT). Expect the process killed by that signal (the handler re-raises it), no temporary
// left in the folder, and no target file.
GTEST_TEST(SafeWrites, AKilledRunLeavesNoTemporary) {
    const fs::path root = cliScratch() / "killed";
    for (const int sig : {SIGTERM, SIGINT}) {
        for (const std::string option : {"--viewer", "--picture"}) {
            fs::remove_all(root);
            fs::create_directories(root);
            const fs::path target = root / (option == "--viewer" ? "page.html" : "picture.png");
            std::vector<std::string> args = gridArgs("1,1");
            args.insert(args.end(), {option, target.string()});
            const pid_t pid = spawnCli(args, {"SENSORPLAN_TEST_WRITE_PAUSE_MS=20000"});
            ASSERT_GT(pid, 0);
            bool appeared = false;
            for (int i = 0; i < 1500 && !appeared; ++i) {  // up to 15 s for the run and its write to start
                appeared = !temporaries(root).empty();
                if (!appeared) std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            EXPECT_TRUE(appeared) << option << ": no temporary was ever written";
            ::kill(pid, sig);
            const int status = waitFor(pid);
            EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig)
                << option << " signal " << sig << ": status " << status;
            EXPECT_TRUE(temporaries(root).empty())
                << option << " signal " << sig << " left " << temporaries(root).front();
            EXPECT_FALSE(fs::exists(target)) << option;
        }
    }
}

}  // namespace
