/// The README's two commands are the project's contract with a fresh machine (DESIGN.md): the first
/// installs, builds and runs the demo, the second installs, builds and runs ctest, and .ci/run runs
/// exactly the second.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/CliRunner.h"

namespace {

using sensorplan::test::readWhole;

/// The contents of the ```sh blocks of @p text, in order.
std::vector<std::string> shellBlocks(const std::string& text) {
    std::vector<std::string> blocks;
    std::size_t at = 0;
    while ((at = text.find("```sh\n", at)) != std::string::npos) {
        const std::size_t begin = at + 6, end = text.find("\n```", begin);
        if (end == std::string::npos) break;
        blocks.push_back(text.substr(begin, end - begin));
        at = end + 4;
    }
    return blocks;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

GTEST_TEST(ReadmeCommands, TwoCommandsAndCiRunsTheSecond) {
    const std::filesystem::path root = SENSORPLAN_SOURCE_DIR;
    const std::string readme = readWhole(root / "README.md");
    const std::vector<std::string> blocks = shellBlocks(readme);
    ASSERT_GE(blocks.size(), 2u) << "README.md lacks its two commands";
    const std::string& demo = blocks[0];
    const std::string& suite = blocks[1];
    const std::string install = "apt-get update && apt-get install -y ";
    EXPECT_EQ(demo.rfind(install, 0), 0u) << demo;
    EXPECT_EQ(suite.rfind(install, 0), 0u) << suite;
    EXPECT_EQ(demo.find('\n'), std::string::npos) << "the first command is one line";
    EXPECT_EQ(suite.find('\n'), std::string::npos) << "the second command is one line";
    EXPECT_TRUE(endsWith(demo, "&& cmake --build build -j2 && build/bin/sensorplan demo")) << demo;
    EXPECT_TRUE(endsWith(suite, "&& cmake --build build -j2 && ctest --test-dir build --output-on-failure")) << suite;
    // Both install the same packages and build the same way.
    EXPECT_EQ(demo.substr(0, demo.rfind(" && build/bin")), suite.substr(0, suite.rfind(" && ctest")));
    for (const char* package : {"libompl-dev", "libfcl-dev", "libccd-dev", "libeigen3-dev", "libassimp-dev",
                                "nlohmann-json3-dev", "libcli11-dev", "libgtest-dev", "libboost-serialization-dev"})
        EXPECT_NE(demo.find(std::string(" ") + package + " "), std::string::npos) << package;

    const std::string ci = readWhole(root / ".ci" / "run");
    EXPECT_NE(ci.find("set -euo pipefail"), std::string::npos);
    EXPECT_NE(ci.find("DEBIAN_FRONTEND=noninteractive"), std::string::npos);
    EXPECT_NE(ci.find("\n" + suite + "\n"), std::string::npos) << ".ci/run does not run the README's second command";
    const auto perms = std::filesystem::status(root / ".ci" / "run").permissions();
    EXPECT_NE(perms & std::filesystem::perms::owner_exec, std::filesystem::perms::none) << ".ci/run is not executable";
}

}  // namespace
