#pragma once
/// @file Runs the real sensorplan binary and captures its exit code, stdout and stderr: the one CLI
/// runner of the tests. The binary is SENSORPLAN_CLI (the build's), or the environment variable of
/// that name when set (to test an installed binary).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/ScratchDir.h"

extern char** environ;

namespace sensorplan::test {

struct CliRun {
    int exitCode = -1;  ///< the process's exit status; 128 + signal number when it was killed
    std::string out;
    std::string err;
    double seconds = 0.0;  ///< wall time of the whole run, shell included: bounds any time it reports
};

/// A scratch folder for this test process (unique to it), removed at exit.
inline const std::filesystem::path& cliScratch() {
    static const sensorplan::testing::ScratchDir dir("cli-test");
    return dir.path();
}

inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

inline std::string readWhole(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::string cliBinary() {
    if (const char* env = std::getenv("SENSORPLAN_CLI")) return env;
#ifdef SENSORPLAN_CLI
    return SENSORPLAN_CLI;
#else
    return "sensorplan";
#endif
}

/// @p envPrefix split into words, when it is only plain words (no quote, `$`, backslash, glob or
/// shell operator): then the shell would do nothing with it but split it, and runCli can spawn the
/// command itself. Leading `NAME=value` words are the environment, the rest is the command's start.
inline bool plainWords(const std::string& envPrefix, std::vector<std::string>& env, std::vector<std::string>& argv) {
    std::istringstream in(envPrefix);
    for (std::string w; in >> w;) {
        if (w.find_first_of("'\"\\$`*?[]{}~#&|;<>()!") != std::string::npos) return false;
        const std::size_t eq = w.find('=');
        const bool assignment =
            argv.empty() && eq != std::string::npos && eq > 0 &&
            w.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") == eq;
        (assignment ? env : argv).push_back(w);
    }
    return true;
}

/// The environment a child gets: this process's, with @p assignments (NAME=value) replacing
/// same-named entries.
inline std::vector<std::string> childEnvironment(const std::vector<std::string>& assignments) {
    std::vector<std::string> environment;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        const std::string name = entry.substr(0, entry.find('='));
        bool replaced = false;
        for (const std::string& a : assignments) replaced = replaced || a.compare(0, name.size() + 1, name + "=") == 0;
        if (!replaced) environment.push_back(entry);
    }
    environment.insert(environment.end(), assignments.begin(), assignments.end());
    return environment;
}

/// Starts @p argv with @p assignments in its environment (childEnvironment), stdin from /dev/null,
/// stdout and stderr to @p outPath and @p errPath (created or truncated), and every signal at its
/// default and unblocked in the child, whatever the test runner set. A bare program name (the
/// prefix's "timeout", an installed "sensorplan") is looked up in PATH, as the shell does. Does not
/// wait (waitFor). @return the pid, or -1 with @p error set to posix_spawnp's error number.
inline pid_t spawnProcess(std::vector<std::string> argv, const std::vector<std::string>& assignments,
                          const std::string& outPath, const std::string& errPath, int& error) {
    std::vector<char*> argvp;
    for (std::string& a : argv) argvp.push_back(a.data());
    argvp.push_back(nullptr);
    std::vector<std::string> environment = childEnvironment(assignments);
    std::vector<char*> envp;
    for (std::string& e : environment) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attr, &all);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = -1;
    error = posix_spawnp(&pid, argvp[0], &actions, &attr, argvp.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    return error == 0 ? pid : -1;
}

/// Starts `sensorplan args...` with @p assignments in its environment, stdout and stderr to
/// /dev/null, and does not wait: for tests that signal a run or race two of them. @return its pid, or -1.
inline pid_t spawnCli(const std::vector<std::string>& args, const std::vector<std::string>& assignments = {}) {
    std::vector<std::string> argv = {cliBinary()};
    argv.insert(argv.end(), args.begin(), args.end());
    int error = 0;
    return spawnProcess(std::move(argv), assignments, "/dev/null", "/dev/null", error);
}

/// Waits for the child @p pid, through interruptions. @return its wait status (-1 when there is none).
inline int waitFor(pid_t pid) {
    int status = -1;
    while (waitpid(pid, &status, 0) == -1 && errno == EINTR) {
    }
    return status;
}

/// Runs `sensorplan args...` with stdin from /dev/null, stdout and stderr to files, as the shell
/// line `envPrefix 'sensorplan' 'arg'... </dev/null >out 2>err` would, and waits for it.
/// @p envPrefix is put before the command verbatim (e.g. "SENSORPLAN_DATA=/x", "timeout -k 5 30").
/// The process is spawned directly (spawnProcess), without a shell in between: the shell's start was
/// a tenth of a short run's cost, over some 500 runs in the suite; a prefix that needs a shell (any
/// quoting or expansion) still goes through `sh -c`. Safe to call from several threads at once
/// (each run has its own output files).
inline CliRun runCli(const std::vector<std::string>& args, const std::string& envPrefix = "") {
    static std::atomic<int> counter{0};
    const auto base = cliScratch() / ("run" + std::to_string(++counter));
    const std::string outPath = base.string() + ".out", errPath = base.string() + ".err";
    std::vector<std::string> env, argv;
    const bool direct = plainWords(envPrefix, env, argv);
    if (!direct) {
        argv = {"/bin/sh", "-c", envPrefix + " " + shellQuote(cliBinary())};
        for (const std::string& a : args) argv.back() += " " + shellQuote(a);
    } else {
        argv.push_back(cliBinary());
        argv.insert(argv.end(), args.begin(), args.end());
    }
    const std::string program = argv[0];
    const auto t0 = std::chrono::steady_clock::now();
    int spawned = 0;
    const pid_t pid = spawnProcess(std::move(argv), env, outPath, errPath, spawned);
    const int status = pid > 0 ? waitFor(pid) : -1;
    CliRun r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (spawned != 0) {
        r.exitCode = 127;  // what the shell gave for a command it could not run
        r.err = "runCli: cannot run " + program + ": " + std::strerror(spawned) + "\n";
        return r;
    }
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
    r.out = readWhole(outPath);
    r.err = readWhole(errPath);
    return r;
}

}  // namespace sensorplan::test
