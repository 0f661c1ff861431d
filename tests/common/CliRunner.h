#pragma once
/// @file Runs the real sensorplan binary and captures its exit code, stdout and stderr: the one CLI
/// runner of the tests. The binary is SENSORPLAN_CLI (the build's), or the environment variable of
/// that name when set (to test an installed binary).
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/ScratchDir.h"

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

/// Runs `sensorplan args...` through the shell (every argument quoted) with stdin from /dev/null.
/// @p envPrefix is put before the command verbatim (e.g. "SENSORPLAN_DATA=/x"). Safe to call from
/// several threads at once (each run has its own output files).
inline CliRun runCli(const std::vector<std::string>& args, const std::string& envPrefix = "") {
    static std::atomic<int> counter{0};
    const auto base = cliScratch() / ("run" + std::to_string(++counter));
    std::string cmd = envPrefix.empty() ? "" : envPrefix + " ";
    cmd += shellQuote(cliBinary());
    for (const std::string& a : args) cmd += " " + shellQuote(a);
    cmd += " </dev/null >" + shellQuote(base.string() + ".out") + " 2>" + shellQuote(base.string() + ".err");
    const auto t0 = std::chrono::steady_clock::now();
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (status != -1 && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    if (status != -1 && WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
    r.out = readWhole(base.string() + ".out");
    r.err = readWhole(base.string() + ".err");
    return r;
}

}  // namespace sensorplan::test
