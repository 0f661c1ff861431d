#pragma once
/// @file Runs the real sensorplan binary (SENSORPLAN_CLI) and captures its exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sensorplan::test {

struct CliRun {
    int exitCode = -1;  ///< the process's exit status; 128 + signal number when it was killed
    std::string out;
    std::string err;
};

/// A scratch folder for this test program (one per process), removed at exit.
inline const std::filesystem::path& cliScratch() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() / ("sensorplan-cli-test-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(
                std::filesystem::temp_directory_path() / ("sensorplan-cli-test-" + std::to_string(::getpid())), ec);
        });
        return d;
    }();
    return dir;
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

/// Runs `SENSORPLAN_CLI args...` through the shell with stdin from /dev/null. @p envPrefix is put
/// before the command verbatim (e.g. "SENSORPLAN_DATA=/x").
inline CliRun runCli(const std::vector<std::string>& args, const std::string& envPrefix = "") {
    static int counter = 0;
    const auto base = cliScratch() / ("run" + std::to_string(++counter));
    std::string cmd = envPrefix.empty() ? "" : envPrefix + " ";
    cmd += shellQuote(SENSORPLAN_CLI);
    for (const std::string& a : args) cmd += " " + shellQuote(a);
    cmd += " </dev/null >" + shellQuote(base.string() + ".out") + " 2>" + shellQuote(base.string() + ".err");
    const int status = std::system(cmd.c_str());
    CliRun r;
    if (status != -1 && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    if (status != -1 && WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
    r.out = readWhole(base.string() + ".out");
    r.err = readWhole(base.string() + ".err");
    return r;
}

}  // namespace sensorplan::test
