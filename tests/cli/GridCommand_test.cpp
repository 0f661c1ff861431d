/// `sensorplan grid` and the top-level command line, run as a real process: every bad input gives
/// exit code 2 and a message naming the value; good runs print JSON whose fields agree with one
/// another on every kind of bundled map and on a generated 1000 x 1000 map.
#include <gtest/gtest.h>

#include <fstream>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/CliRunner.h"
#include "common/ParallelCases.h"
#include "sensorplan/io/MovingAiMap.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sensorplan::GridGraph;
using sensorplan::MovingAiMap;
using sensorplan::test::CliRun;
using sensorplan::test::cliScratch;
using sensorplan::test::runCli;

std::string mapPath(const std::string& name) {
    return (fs::path(SENSORPLAN_DATA_DIR) / "maps" / name).string();
}

const std::string kRoom = mapPath("room-32-32-4.map");  // (0,0) is '@'; (1,1) and (30,30) are free

std::string writeText(const std::string& name, const std::string& text) {
    const fs::path p = cliScratch() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

std::string describe(const std::vector<std::string>& args) {
    std::string s = "sensorplan";
    for (const auto& a : args) s += " " + a;
    return s;
}

/// Expects exit code 2 and every fragment in stderr.
void expectUsageError(const std::vector<std::string>& args, const std::vector<std::string>& fragments) {
    const CliRun r = runCli(args);
    EXPECT_EQ(r.exitCode, 2) << describe(args) << "\nstderr: " << r.err;
    EXPECT_FALSE(r.err.empty()) << describe(args);
    for (const auto& f : fragments)
        EXPECT_NE(r.err.find(f), std::string::npos) << describe(args) << "\nstderr lacks \"" << f << "\": " << r.err;
}

/// A test's usage errors, each checked as expectUsageError does, run together when the list goes
/// out of scope on every hardware thread (each case is its own process; most of its time is the
/// dynamic loader's, which two cores halve).
class UsageErrors {
  public:
    UsageErrors() = default;
    UsageErrors(const UsageErrors&) = delete;
    UsageErrors& operator=(const UsageErrors&) = delete;
    ~UsageErrors() {
        sensorplan::testing::forEachCase(
            cases_.size(), [this](std::size_t i) { expectUsageError(cases_[i].first, cases_[i].second); });
    }
    void add(std::vector<std::string> args, std::vector<std::string> fragments) {
        cases_.emplace_back(std::move(args), std::move(fragments));
    }

  private:
    std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases_;
};

std::vector<std::string> grid(const std::string& map, const std::string& algorithm, const std::string& start,
                              std::vector<std::string> more = {}) {
    std::vector<std::string> args = {"grid", "--map", map, "--algorithm", algorithm, "--start", start};
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

// --- help and version

GTEST_TEST(CliTopLevel, HelpListsEverySubcommandAndExitsZero) {
    const CliRun r = runCli({"--help"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* sub : {"grid", "demo"}) EXPECT_NE(r.out.find(sub), std::string::npos) << sub << "\n" << r.out;
    const CliRun g = runCli({"grid", "--help"});
    EXPECT_EQ(g.exitCode, 0) << g.err;
    for (const char* word : {"--map", "--algorithm", "--goal", "--marking", "--log-moves", "cell-closing",
                             "cover-pdfs-forget", "reachable", "ORACLE"})
        EXPECT_NE(g.out.find(word), std::string::npos) << word;
    const CliRun v = runCli({"--version"});
    EXPECT_EQ(v.exitCode, 0) << v.err;
    EXPECT_NE(v.out.find("sensorplan"), std::string::npos) << v.out;
}

GTEST_TEST(CliTopLevel, ParseErrorsExitTwo) {
    UsageErrors errors;
    errors.add({}, {"subcommand"});
    errors.add({"frobnicate"}, {"frobnicate"});
    errors.add({"--bogus"}, {"--bogus"});
    errors.add(grid(kRoom, "osp", "1,1", {"--goal", "30,30", "--frobnicate"}), {"--frobnicate"});
    errors.add({"grid", "--algorithm", "osp", "--start", "1,1", "--goal", "2,2"}, {"--map"});
    errors.add({"grid", "--map", kRoom, "--start", "1,1"}, {"--algorithm"});
    errors.add({"grid", "--map", kRoom, "--algorithm", "osp", "--goal", "2,2"}, {"--start"});
    errors.add({"grid", "--map"}, {"--map"});
}

// --- option values

GTEST_TEST(CliGridErrors, UnknownAlgorithm) {
    UsageErrors errors;
    errors.add(grid(kRoom, "astar", "1,1", {"--goal", "30,30"}), {"--algorithm", "astar", "osp"});
}

GTEST_TEST(CliGridErrors, MalformedCoordinates) {
    UsageErrors errors;
    for (const char* bad : {"3,x", "3", "1,2,3", "99999999999,1", "1,99999999999", ",", "a,b", "", " 1,2"})
        errors.add(grid(kRoom, "osp", bad, {"--goal", "30,30"}), {"--start", "\"" + std::string(bad) + "\""});
    errors.add(grid(kRoom, "osp", "1,1", {"--goal", "30;30"}), {"--goal", "30;30"});
}

GTEST_TEST(CliGridErrors, StartOrGoalOffTheMapOrBlocked) {
    UsageErrors errors;
    errors.add(grid(kRoom, "osp", "32,1", {"--goal", "30,30"}), {"--start 32,1", "outside", "32 x 32"});
    errors.add({"grid", "--map", kRoom, "--algorithm", "osp", "--start=-1,5", "--goal", "30,30"},
               {"--start -1,5", "outside"});
    errors.add(grid(kRoom, "osp", "-1,5", {"--goal", "30,30"}), {"--start -1,5", "outside"});
    errors.add(grid(kRoom, "osp", "0,0", {"--goal", "30,30"}), {"--start 0,0", "blocked", "'@'"});
    errors.add(grid(kRoom, "osp", "1,1", {"--goal", "5,40"}), {"--goal 5,40", "outside"});
    errors.add(grid(kRoom, "osp", "1,1", {"--goal", "30,30", "--goal", "0,4"}), {"--goal 0,4", "'@'"});
    errors.add(grid(kRoom, "cover-osp", "0,0"), {"--start 0,0", "'@'"});
    // another blocked character: the game map marks tree clusters with 'T'
    const MovingAiMap game = MovingAiMap::load(mapPath("game-128-128.map"));
    std::string tree;
    for (int y = 0; y < game.height() && tree.empty(); ++y)
        for (int x = 0; x < game.width() && tree.empty(); ++x)
            if (game.cell(x, y) == 'T') tree = std::to_string(x) + "," + std::to_string(y);
    ASSERT_FALSE(tree.empty());
    errors.add(grid(mapPath("game-128-128.map"), "cover-pdfs", tree), {"--start " + tree, "'T'"});
}

GTEST_TEST(CliGridErrors, GoalsMustMatchTheProblem) {
    UsageErrors errors;
    for (const char* a : {"osp", "pdfs", "dfs"}) errors.add(grid(kRoom, a, "1,1"), {a, "--goal"});
    for (const char* a : {"cover-osp", "cover-pdfs", "cover-pdfs-forget", "cell-closing"})
        errors.add(grid(kRoom, a, "1,1", {"--goal", "30,30"}), {"--goal 30,30", a});
    errors.add(grid(kRoom, "osp", "1,1", {"--goal", "30,30", "--goal", "30,30"}), {"30,30", "more than once"});
}

GTEST_TEST(CliGridErrors, MarkingPreferenceAndSeedValues) {
    UsageErrors errors;
    errors.add(grid(kRoom, "osp", "1,1", {"--goal", "30,30", "--marking", "lazy"}), {"--marking", "lazy"});
    errors.add(grid(kRoom, "cell-closing", "1,1", {"--preference", "sideways"}), {"--preference", "sideways"});
    errors.add(grid(kRoom, "osp", "1,1", {"--goal", "30,30", "--preference", "random"}),
               {"--preference", "random", "cell-closing"});
    errors.add(grid(kRoom, "cell-closing", "1,1", {"--marking", "scratch"}), {"--marking", "scratch"});
    for (const char* seed : {"abc", "-3", "18446744073709551616", "1.5"})
        errors.add(grid(kRoom, "cell-closing", "1,1", {"--preference", "random", "--seed", seed}), {"--seed", seed});
    errors.add(grid(kRoom, "cell-closing", "1,1", {"--seed", "4"}), {"--seed 4", "random"});
}

GTEST_TEST(CliGridErrors, MapFileErrorsNameFileLineAndValue) {
    UsageErrors errors;
    const std::string missing = (cliScratch() / "missing.map").string();
    errors.add(grid(missing, "osp", "1,1", {"--goal", "2,2"}), {missing, "no such file"});
    const std::string header = "type octile\nheight 3\nwidth 4\nmap\n";
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
        {"", {":1:", "empty"}},
        {"type octile\nheight abc\nwidth 4\nmap\n", {":2:", "abc"}},
        {"type octile\nheight -2\nwidth 4\nmap\n", {":2:", "-2"}},
        {"type octile\nheight 3\nwidth 0\nmap\n", {":3:", "width 0"}},
        {"type octile\nheight 3\nwidth 99999999999\nmap\n", {":3:", "99999999999"}},
        {"type octile\nheight 9000\nwidth 9000\nmap\n", {":3:", "81000000"}},
        {"type octile\nhieght 3\nwidth 4\nmap\n", {":2:", "hieght"}},
        {header + "....\n....\n", {":7:", "too few"}},
        {header + "....\n....\n....\n....\n", {":8:", "too many"}},
        {header + "....\n..\n....\n", {":6:", "y=1", "2 characters"}},
        {header + "....\n.." + std::string(1, '\0') + ".\n....\n", {":6:", "0x00"}},
        {header + "....\n\x1b[0m\n....\n", {":6:", "0x1B"}},
        {"type octile\nheight 3\n", {":3:", "file ends"}},
    };
    int i = 0;
    for (const auto& [text, fragments] : cases) {
        const std::string path = writeText("bad" + std::to_string(i++) + ".map", text);
        std::vector<std::string> expected = fragments;
        expected[0] = path + fragments[0];
        errors.add(grid(path, "osp", "1,1", {"--goal", "2,2"}), expected);
    }
}

GTEST_TEST(CliGridErrors, DataDirectoryOverrideMustExist) {
    const CliRun r = runCli({"demo"}, "SENSORPLAN_DATA=/nonexistent/sensorplan-data");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("/nonexistent/sensorplan-data"), std::string::npos) << r.err;
}

// --- good runs: JSON fields and their consistency

struct Xy {
    int x, y;
    bool operator<(const Xy& o) const { return x != o.x ? x < o.x : y < o.y; }
    bool operator==(const Xy& o) const { return x == o.x && y == o.y; }
};

Xy xy(const json& a) {
    return {a.at(0).get<int>(), a.at(1).get<int>()};
}

/// Checks every field of a `grid --json` document against the others and against the map.
void checkConsistent(const json& j, const MovingAiMap& map, bool findGoal, bool logMoves, const std::string& what) {
    SCOPED_TRACE(what);
    for (const char* f : {"algorithm", "map", "start", "goals", "marking", "reached", "unreachable", "covered",
                          "reachable", "moves", "failed_moves", "marks", "plan_seconds", "trajectory"})
        ASSERT_TRUE(j.contains(f)) << "missing field " << f;
    ASSERT_EQ(j.contains("attempts"), logMoves);
    const GridGraph& g = map.grid();
    const json& t = j["trajectory"];
    const auto moves = j["moves"].get<std::uint64_t>();
    ASSERT_EQ(t.size(), moves + 1);
    EXPECT_EQ(t.front(), j["start"]);
    std::set<Xy> distinct;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Xy c = xy(t[i]);
        ASSERT_TRUE(g.inside(c.x, c.y)) << "trajectory step " << i;
        ASSERT_FALSE(g.blocked(g.id(c.x, c.y))) << "trajectory step " << i << " on a blocked cell";
        if (i > 0) {
            const Xy p = xy(t[i - 1]);
            ASSERT_EQ(std::abs(p.x - c.x) + std::abs(p.y - c.y), 1) << "trajectory step " << i << " is no move";
        }
        distinct.insert(c);
    }
    EXPECT_EQ(j["covered"].get<std::uint64_t>(), distinct.size());
    EXPECT_LE(j["covered"].get<std::uint64_t>(), j["reachable"].get<std::uint64_t>());
    if (findGoal) {
        ASSERT_TRUE(j["reached"].is_boolean());
        EXPECT_FALSE(j["goals"].empty());
        if (j["reached"].get<bool>()) {
            bool atGoal = false;
            for (const json& goal : j["goals"]) atGoal = atGoal || xy(goal) == xy(t.back());
            EXPECT_TRUE(atGoal) << "reached, but the trajectory ends at " << t.back();
            EXPECT_FALSE(j["unreachable"].get<bool>());
        }
    } else {
        EXPECT_TRUE(j["goals"].empty());
    }
    if (logMoves) {
        std::uint64_t ok = 0, failed = 0;
        std::size_t step = 0;
        for (const json& a : j["attempts"]) {
            const Xy from = xy(a.at("from")), to = xy(a.at("to"));
            ASSERT_EQ(from, xy(t[step])) << "attempt from a cell the robot was not in";
            if (a.at("ok").get<bool>()) {
                ++ok;
                ASSERT_EQ(to, xy(t[++step]));
            } else {
                ++failed;
            }
        }
        EXPECT_EQ(ok, moves);
        EXPECT_EQ(failed, j["failed_moves"].get<std::uint64_t>());
    }
}

json runJson(const std::vector<std::string>& args) {
    const CliRun r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << describe(args) << "\nstderr: " << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    try {
        json j = json::parse(r.out);
        // Computation only, within the process's wall time (and not negative: cell closing's is
        // not clamped).
        if (j.contains("plan_seconds")) {
            EXPECT_GE(j["plan_seconds"].get<double>(), 0.0) << describe(args);
            EXPECT_LE(j["plan_seconds"].get<double>(), r.seconds) << describe(args);
        }
        return j;
    } catch (const json::exception& e) {
        ADD_FAILURE() << describe(args) << ": not JSON (" << e.what() << "): " << r.out.substr(0, 200);
        return json::object();
    }
}

GTEST_TEST(CliGridRun, JsonHasEveryFieldWithTheRightValues) {
    const MovingAiMap room = MovingAiMap::load(kRoom);
    const json j = runJson(grid(kRoom, "osp", "1,1", {"--goal", "30,30", "--goal", "30,29", "--json", "--log-moves"}));
    ASSERT_FALSE(j.empty());
    EXPECT_EQ(j["algorithm"], "osp");
    EXPECT_EQ(j["map"], kRoom);
    EXPECT_EQ(j["start"], json::array({1, 1}));
    EXPECT_EQ(j["goals"], json::parse("[[30,30],[30,29]]"));
    EXPECT_EQ(j["marking"], "adaptive");  // kDefaultMarking, the one default
    EXPECT_EQ(j["reached"], true);
    EXPECT_GT(j["moves"].get<int>(), 0);
    EXPECT_GT(j["marks"].get<int>(), 0);
    ASSERT_NO_FATAL_FAILURE(checkConsistent(j, room, true, true, "osp on room"));

    const json s = runJson(grid(kRoom, "pdfs", "1,1", {"--goal", "30,30", "--marking", "scratch", "--json"}));
    EXPECT_EQ(s["marking"], "scratch");
    ASSERT_NO_FATAL_FAILURE(checkConsistent(s, room, true, false, "pdfs scratch on room"));

    // Focused marking: the same moves as the other markings, with its name in the record.
    for (const std::string alg : {"osp", "pdfs"}) {
        const json f = runJson(grid(kRoom, alg, "1,1", {"--goal", "30,30", "--marking", "focused", "--json"}));
        const json i = runJson(grid(kRoom, alg, "1,1", {"--goal", "30,30", "--json"}));
        EXPECT_EQ(f["marking"], "focused");
        EXPECT_EQ(f["trajectory"], i["trajectory"]) << alg;
        EXPECT_EQ(f["failed_moves"], i["failed_moves"]) << alg;
        EXPECT_GT(f["marks"].get<int>(), 0);
        ASSERT_NO_FATAL_FAILURE(checkConsistent(f, room, true, false, alg + " focused on room"));
    }

    const json c = runJson(grid(kRoom, "cell-closing", "1,1", {"--preference", "random", "--seed", "9", "--json"}));
    EXPECT_EQ(c["preference"], "random");
    EXPECT_EQ(c["seed"], 9);
    EXPECT_TRUE(c["reached"].is_null());
    ASSERT_NO_FATAL_FAILURE(checkConsistent(c, room, false, false, "cell-closing on room"));
}

GTEST_TEST(CliGridRun, SummaryWithoutJson) {
    const CliRun r = runCli(grid(kRoom, "pdfs", "1,1", {"--goal", "30,30"}));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* word : {"pdfs", "goal reached", "moves", "marks", "reachable"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;
    EXPECT_THROW(json::parse(r.out), json::exception);
}

/// The first and the last passable cell in row-major order.
std::pair<std::string, std::string> corners(const MovingAiMap& map) {
    std::string first, last;
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x)
            if (!map.grid().blocked(map.grid().id(x, y))) {
                const std::string c = std::to_string(x) + "," + std::to_string(y);
                if (first.empty()) first = c;
                last = c;
            }
    return {first, last};
}

GTEST_TEST(CliGridRun, EveryAlgorithmOnEveryBundledMapKind) {
    const std::vector<const char*> maps = {"random-32-32-20.map", "random-64-64-20.map",        "maze-32-32-2.map",
                                           "room-32-32-4.map",    "warehouse-10-20-10-2-1.map", "game-128-128.map",
                                           "empty-16-16.map"};
    const std::vector<const char*> algorithms = {
        "osp", "pdfs", "dfs", "cover-osp", "cover-pdfs", "cover-pdfs-forget", "cell-closing"};
    // One CLI process per (map, algorithm), as many at once as the machine has hardware threads.
    sensorplan::testing::forEachCase(maps.size() * algorithms.size(), [&](std::size_t k) {
        const char* name = maps[k / algorithms.size()];
        const char* a = algorithms[k % algorithms.size()];
        const std::string path = mapPath(name);
        const MovingAiMap map = MovingAiMap::load(path);
        const auto [start, goal] = corners(map);
        const bool findGoal = std::string(a) == "osp" || std::string(a) == "pdfs" || std::string(a) == "dfs";
        std::vector<std::string> more = {"--json", "--log-moves"};
        if (findGoal) more.insert(more.end(), {"--goal", goal});
        const json j = runJson(grid(path, a, start, more));
        if (j.empty()) return;
        ASSERT_NO_FATAL_FAILURE(checkConsistent(j, map, findGoal, true, std::string(a) + " on " + name));
        // A find-goal run ends either at the goal or with a proof that it cannot be reached;
        // the coverage algorithms visit every reachable cell on these maps.
        if (findGoal)
            EXPECT_TRUE(j["reached"].get<bool>() || j["unreachable"].get<bool>()) << a << " on " << name;
        else
            EXPECT_EQ(j["covered"], j["reachable"]) << a << " on " << name;
    });
}

GTEST_TEST(CliGridRun, GoalSetEndsAtTheFirstGoalReached) {
    const MovingAiMap room = MovingAiMap::load(kRoom);
    // (2,1) is next to the start; (30,30) far away: reaching (2,1) must end the run after one move.
    const json j = runJson(grid(kRoom, "pdfs", "1,1", {"--goal", "30,30", "--goal", "2,1", "--json"}));
    ASSERT_NO_FATAL_FAILURE(checkConsistent(j, room, true, false, "goal set"));
    EXPECT_EQ(j["reached"], true);
    EXPECT_EQ(j["trajectory"].back(), json::array({2, 1}));
    EXPECT_EQ(j["moves"], 1);
}

GTEST_TEST(CliGridRun, UnreachableGoalIsProved) {
    // A 5 x 3 map whose right column is walled off.
    const std::string path = writeText("walled.map", "type octile\nheight 3\nwidth 5\nmap\n...@.\n...@.\n...@.\n");
    const MovingAiMap map = MovingAiMap::load(path);
    for (const char* a : {"osp", "pdfs", "dfs"}) {
        const json j = runJson(grid(path, a, "0,0", {"--goal", "4,1", "--json"}));
        ASSERT_NO_FATAL_FAILURE(checkConsistent(j, map, true, false, a));
        EXPECT_EQ(j["reached"], false) << a;
        EXPECT_EQ(j["unreachable"], true) << a;
        EXPECT_EQ(j["reachable"], 9) << a;
    }
}

/// An open 1000 x 1000 area: scattered rectangles over about 15% of the cells, corners kept free.
std::string largeMap() {
    const fs::path p = cliScratch() / "open-1000-1000.map";
    if (fs::exists(p)) return p.string();
    const int n = 1000;
    GridGraph g(n, n);
    std::uint64_t state = 12345;
    auto next = [&state]() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<int>(state >> 33);
    };
    for (int i = 0; i < n * n / 250; ++i) {
        const int x0 = next() % n, y0 = next() % n, w = 1 + next() % 8, h = 1 + next() % 8;
        for (int y = y0; y < std::min(n, y0 + h); ++y)
            for (int x = x0; x < std::min(n, x0 + w); ++x) g.setBlocked(g.id(x, y));
    }
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) {
            g.setBlocked(g.id(x, y), false);
            g.setBlocked(g.id(n - 1 - x, n - 1 - y), false);
        }
    sensorplan::writeMovingAiMap(g, p.string());
    return p.string();
}

GTEST_TEST(CliGridRun, Large1000x1000MapOspAndPdfs) {
    const std::string path = largeMap();
    const MovingAiMap map = MovingAiMap::load(path);
    for (const char* a : {"osp", "pdfs"}) {
        const json j = runJson(grid(path, a, "2,3", {"--goal", "996,997", "--json", "--log-moves"}));
        if (j.empty()) continue;
        ASSERT_NO_FATAL_FAILURE(checkConsistent(j, map, true, true, std::string(a) + " on 1000 x 1000"));
        EXPECT_EQ(j["reached"], true) << a;
        EXPECT_GT(j["reachable"].get<int>(), 700000) << a;
    }
}

// Setup: the 1000 x 1000 map, corner to corner, with --time 0.001 for OSP with scratch marking
// (a full sweep after every change), D* Lite and cell closing, each of which takes far longer on it.
// Expect every run stopped by the limit (stopped: true, the goal neither reached nor proved
// unreachable), its trajectory consistent with its moves, and exit 0; --time 0 and nan refused.
GTEST_TEST(CliGridRun, TimeLimitStopsTheRun) {
    const std::string path = largeMap();
    const MovingAiMap map = MovingAiMap::load(path);
    const std::vector<std::vector<std::string>> runs = {
        grid(path, "osp", "2,3", {"--goal", "996,997", "--marking", "scratch"}),
        grid(path, "dstar-lite", "2,3", {"--goal", "996,997"}),
        grid(path, "cell-closing", "2,3"),
    };
    sensorplan::testing::forEachCase(runs.size(), [&](std::size_t i) {
        std::vector<std::string> args = runs[i];
        args.insert(args.end(), {"--time", "0.001", "--json", "--log-moves"});
        const json j = runJson(args);
        if (j.empty()) return;
        const bool findGoal = i < 2;
        ASSERT_NO_FATAL_FAILURE(checkConsistent(j, map, findGoal, true, describe(args)));
        EXPECT_EQ(j["stopped"], true) << describe(args);
        EXPECT_EQ(j["unreachable"], false) << describe(args);
        if (findGoal) {
            EXPECT_EQ(j["reached"], false) << describe(args);
        }
    });
    UsageErrors errors;
    for (const char* bad : {"0", "nan", "-2", "1e7"})
        errors.add(grid(kRoom, "osp", "1,1", {"--goal", "30,30", "--time", bad}),
                   {"--time", "must be a positive number of seconds, at most 1000000"});
}

GTEST_TEST(CliGridPicture, DrawsPngAndSvgAndRefusesOtherExtensions) {
    // A run with --picture writes an image the extension names; its JSON is unchanged (no attempts
    // list unless --log-moves). Another extension is bad input: exit 2 naming the file.
    for (const char* ext : {".png", ".svg"}) {
        const std::string file = (cliScratch() / (std::string("exploration") + ext)).string();
        const CliRun r = runCli({"grid", "--map", kRoom, "--algorithm", "pdfs", "--start", "1,1", "--goal", "30,30",
                                 "--json", "--picture", file});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::ifstream in(file, std::ios::binary);
        std::string head(8, '\0');
        in.read(&head[0], 8);
        if (std::string(ext) == ".png")
            EXPECT_EQ(head.substr(1, 3), "PNG");
        else
            EXPECT_NE(head.find("<?xml"), std::string::npos) << head;
        EXPECT_EQ(r.out.find("\"attempts\""), std::string::npos);
    }
    const CliRun bad = runCli(
        {"grid", "--map", kRoom, "--algorithm", "osp", "--start", "1,1", "--goal", "30,30", "--picture", "x.jpg"});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("x.jpg"), std::string::npos) << bad.err;
}

}  // namespace

// --- dstar-lite: D* Lite, the baseline of OSP (search/DStarLite.h)

GTEST_TEST(CliGridDStarLite, JsonAddsExpansionsAndMatchesOspMoves) {
    for (const char* name : {"room-32-32-4.map", "maze-32-32-2.map", "random-64-64-20.map"}) {
        const std::string path = mapPath(name);
        const MovingAiMap map = MovingAiMap::load(path);
        const auto [start, goal] = corners(map);
        const json d = runJson(grid(path, "dstar-lite", start, {"--goal", goal, "--json", "--log-moves"}));
        ASSERT_FALSE(d.empty()) << name;
        ASSERT_NO_FATAL_FAILURE(checkConsistent(d, map, true, true, std::string("dstar-lite on ") + name));
        EXPECT_EQ(d["algorithm"], "dstar-lite");
        EXPECT_EQ(d["marking"], "none");
        EXPECT_EQ(d["problem"], "find-goal");
        ASSERT_TRUE(d.contains("expansions"));
        EXPECT_TRUE(d["reached"].get<bool>() || d["unreachable"].get<bool>()) << name;
        if (d["reached"].get<bool>()) {
            EXPECT_GT(d["expansions"].get<std::uint64_t>(), 0u) << name;
            EXPECT_GT(d["marks"].get<std::uint64_t>(), 0u) << name;
        }
        // OSP's document has no "expansions"; the runs agree on the outcome (and, with the same
        // tie-break, move for move: see tests/search/dstar_lite_test.cpp).
        const json o = runJson(grid(path, "osp", start, {"--goal", goal, "--json"}));
        EXPECT_FALSE(o.contains("expansions"));
        EXPECT_EQ(o["reached"], d["reached"]) << name;
        EXPECT_EQ(o["reachable"], d["reachable"]) << name;
    }
}

GTEST_TEST(CliGridDStarLite, SummaryGoalSetUnreachableAndRefusals) {
    const CliRun r = runCli(grid(kRoom, "dstar-lite", "1,1", {"--goal", "30,30"}));
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* word : {"dstar-lite", "goal reached", "moves", "expansions", "g and rhs"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word << "\n" << r.out;

    const MovingAiMap room = MovingAiMap::load(kRoom);
    const json j = runJson(grid(kRoom, "dstar-lite", "1,1", {"--goal", "30,30", "--goal", "2,1", "--json"}));
    ASSERT_NO_FATAL_FAILURE(checkConsistent(j, room, true, false, "dstar-lite goal set"));
    EXPECT_EQ(j["trajectory"].back(), json::array({2, 1}));
    EXPECT_EQ(j["moves"], 1);

    const std::string walled =
        writeText("walled-dstar.map", "type octile\nheight 3\nwidth 5\nmap\n...@.\n...@.\n...@.\n");
    const json u = runJson(grid(walled, "dstar-lite", "0,0", {"--goal", "4,1", "--json"}));
    EXPECT_EQ(u["reached"], false);
    EXPECT_EQ(u["unreachable"], true);

    expectUsageError(grid(kRoom, "dstar-lite", "1,1"), {"dstar-lite", "--goal"});
    expectUsageError(grid(kRoom, "dstar-lite", "1,1", {"--goal", "30,30", "--marking", "scratch"}),
                     {"--marking scratch", "dstar-lite"});
    const CliRun help = runCli({"grid", "--help"});
    EXPECT_NE(help.out.find("dstar-lite"), std::string::npos);
    EXPECT_NE(help.out.find("expansions"), std::string::npos);
}
