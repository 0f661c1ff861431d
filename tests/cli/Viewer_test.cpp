// --viewer on grid, plan and cover: one self-contained HTML page per run, opened in a real headless
// browser (Debian's chromium, which the README's install line and CI install): it plays as many
// frames as the run's trajectory has entries, shows the frame #frame=K asks for, and draws something.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/CliRunner.h"
#include "common/ParallelCases.h"
#include "common/PngHeader.h"

namespace {

namespace fs = std::filesystem;
using sensorplan::test::cliScratch;
using sensorplan::test::readWhole;
using sensorplan::test::runCli;
using sensorplan::test::shellQuote;

std::string chromium() {
    const char* env = std::getenv("SENSORPLAN_CHROMIUM");
    return env != nullptr && *env != '\0' ? env : "chromium";
}

bool haveChromium() {
    return std::system(("command -v " + shellQuote(chromium()) + " >/dev/null 2>&1").c_str()) == 0;
}

const char* const kNoChromium =
    "chromium is not installed: the viewer tests open the pages in a headless browser. Install it with "
    "`apt-get install -y chromium` (it is on the README's install line and in .ci/run), or point "
    "SENSORPLAN_CHROMIUM at a Chromium binary.";

struct Browsed {
    int status = -1;
    std::string dom;
    std::string log;
};

/// Opens file://@p page#frame=@p frame in headless chromium (its own profile under cliScratch()),
/// dumps the DOM once the page has loaded and takes a 900 x 700 screenshot to @p png, in one run.
Browsed browse(const fs::path& page, long frame, const fs::path& png, const std::string& tag) {
    const fs::path base = cliScratch() / ("chromium-" + tag);
    // With no D-Bus on the machine chromium waits for one at start; "disabled:" saves ~0.6 s a run.
    const std::string cmd =
        "DBUS_SESSION_BUS_ADDRESS=disabled: DBUS_SYSTEM_BUS_ADDRESS=disabled: timeout 60 " + shellQuote(chromium()) +
        " --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir=" +
        shellQuote((base.string() + ".profile")) + " --window-size=900,700 --screenshot=" + shellQuote(png.string()) +
        " --dump-dom " + shellQuote("file://" + page.string() + "#frame=" + std::to_string(frame)) + " </dev/null >" +
        shellQuote(base.string() + ".dom") + " 2>" + shellQuote(base.string() + ".log");
    Browsed b;
    b.status = std::system(cmd.c_str());
    b.dom = readWhole(base.string() + ".dom");
    b.log = readWhole(base.string() + ".log");
    return b;
}

/// The value of data-NAME="..." on the dumped <body>, or -1.
long bodyData(const std::string& dom, const std::string& name) {
    std::smatch m;
    if (!std::regex_search(dom, m, std::regex("<body[^>]*\\sdata-" + name + "=\"(-?[0-9]+)\""))) return -1;
    return std::stol(m[1].str());
}

/// A 900 x 700 PNG well above what a blank page gives: chromium's screenshot of an empty page at
/// that size is 3.3 kB; these pages' are 30-60 kB (measured), so 12 kB leaves room both ways.
::testing::AssertionResult isDrawnScreenshot(const fs::path& path) {
    if (!fs::exists(path)) return ::testing::AssertionFailure() << path << " was not written";
    const sensorplan::testing::PngHeader h = sensorplan::testing::readPngHeader(path);
    if (!h.png) return ::testing::AssertionFailure() << path << " is not a PNG";
    if (h.width != 900 || h.height != 700 || h.bytes < 12000)
        return ::testing::AssertionFailure() << path << ": " << h.width << " x " << h.height << " px, " << h.bytes
                                             << " bytes (a blank page gives about 3300)";
    return ::testing::AssertionSuccess();
}

/// Nothing the page would fetch: no address, no src= attribute, no stylesheet link or CSS import.
::testing::AssertionResult isSelfContained(const std::string& html) {
    std::string lower = html;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* needle : {"http://", "https://", "src=", "<link", "@import", "url("})
        if (const auto at = lower.find(needle); at != std::string::npos)
            return ::testing::AssertionFailure()
                   << "the page holds \"" << needle << "\": ..." << html.substr(at > 60 ? at - 60 : 0, 160) << "...";
    if (lower.find("<script type=\"application/json\"") == std::string::npos)
        return ::testing::AssertionFailure() << "no <script type=\"application/json\"> data block";
    return ::testing::AssertionSuccess();
}

// Setup: a grid run with failed moves (osp across room-32-32-4), plan on 2link-boxes with OSP and
// with RRTConnect (an OMPL planner: its path, nothing cleaned), and cover on 2link-boxes, each with
// --json and --viewer; then each page in headless chromium at #frame=K (a middle frame; the last
// one for RRTConnect's short path). Expect the result JSON printed, the page self-contained with
// no .tmp left beside it, data-frames equal to the JSON trajectory's length, data-frame equal to K
// and a screenshot that is not blank.
GTEST_TEST(Viewer, EveryKindOfRunPlaysInAHeadlessBrowserFrameByFrame) {
    ASSERT_TRUE(haveChromium()) << kNoChromium;
    struct Case {
        std::string name;
        std::vector<std::string> args;
    };
    const std::string room = (fs::path(SENSORPLAN_DATA_DIR) / "maps" / "room-32-32-4.map").string();
    const std::vector<Case> cases = {
        {"grid", {"grid", "--map", room, "--algorithm", "osp", "--start", "1,1", "--goal", "30,30"}},
        {"plan-osp", {"plan", "--scene", "2link-boxes"}},
        {"plan-rrtconnect",
         {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--seed", "7", "--time", "2"}},
        {"cover-osp", {"cover", "--scene", "2link-boxes", "--no-oracle"}},
    };
    sensorplan::testing::forEachCase(cases.size(), [&](std::size_t k) {
        const Case& c = cases[k];
        const fs::path page = cliScratch() / ("viewer-" + c.name + ".html");
        std::vector<std::string> args = c.args;
        args.insert(args.end(), {"--json", "--viewer", page.string()});
        const auto run = runCli(args);
        ASSERT_EQ(run.exitCode, 0) << c.name << ": " << run.err;
        const auto result = nlohmann::json::parse(run.out, nullptr, false);
        ASSERT_FALSE(result.is_discarded()) << c.name << ": " << run.out;
        const long n = static_cast<long>(result.at("trajectory").size());
        ASSERT_GE(n, 2) << c.name << ": too short a run to step through";
        if (c.name == "grid") {
            EXPECT_GT(result.at("failed_moves").get<int>(), 0) << "no failed move to flash";
        }

        ASSERT_TRUE(fs::exists(page)) << c.name;
        EXPECT_FALSE(fs::exists(page.string() + ".tmp")) << c.name;
        EXPECT_TRUE(isSelfContained(readWhole(page))) << c.name;

        const long frame = c.name == "plan-rrtconnect" ? n : (n + 1) / 2;
        const fs::path png = cliScratch() / ("viewer-" + c.name + ".png");
        const Browsed b = browse(page, frame, png, c.name);
        ASSERT_EQ(b.status, 0) << c.name << ": chromium failed:\n" << b.log;
        EXPECT_EQ(bodyData(b.dom, "frames"), n) << c.name << ": the DOM:\n" << b.dom.substr(0, 2000);
        EXPECT_EQ(bodyData(b.dom, "frame"), frame) << c.name;
        EXPECT_NE(b.dom.find(std::to_string(frame) + " / " + std::to_string(n)), std::string::npos)
            << c.name << ": no frame counter \"" << frame << " / " << n << "\"";
        EXPECT_TRUE(isDrawnScreenshot(png)) << c.name;
    });
}

// Setup: --viewer with a path not ending in .html, and one in a folder that does not exist, on
// grid and on plan. Expect the first refused before anything runs (exit 2, --viewer and the path
// named, nothing on stdout); the second to print the result first and then exit 2 naming --viewer
// and the path.
GTEST_TEST(Viewer, ABadViewerPathIsRefusedBeforeTheRunAndAnUnwritableOneAfterTheResult) {
    const std::string room = (fs::path(SENSORPLAN_DATA_DIR) / "maps" / "room-32-32-4.map").string();
    const std::vector<std::vector<std::string>> runs = {
        {"grid", "--map", room, "--algorithm", "osp", "--start", "1,1", "--goal", "30,30", "--json"},
        {"plan", "--scene", "2link-boxes", "--json"},
        {"cover", "--scene", "2link-boxes", "--json", "--no-oracle"},
    };
    for (const auto& base : runs) {
        const std::string htm = (cliScratch() / "x.htm").string();
        std::vector<std::string> args = base;
        args.insert(args.end(), {"--viewer", htm});
        const auto bad = runCli(args);
        EXPECT_EQ(bad.exitCode, 2) << base[0] << ": " << bad.err;
        EXPECT_NE(bad.err.find("--viewer"), std::string::npos) << bad.err;
        EXPECT_NE(bad.err.find(htm), std::string::npos) << bad.err;
        EXPECT_NE(bad.err.find(".html"), std::string::npos) << bad.err;
        EXPECT_TRUE(bad.out.empty()) << base[0] << ": ran anyway: " << bad.out;

        const std::string missing = "/nonexistent-dir-sensorplan/run.html";
        args = base;
        args.insert(args.end(), {"--viewer", missing});
        const auto unwritable = runCli(args);
        EXPECT_EQ(unwritable.exitCode, 2) << base[0] << ": " << unwritable.err;
        EXPECT_NE(unwritable.err.find("--viewer"), std::string::npos) << unwritable.err;
        EXPECT_NE(unwritable.err.find(missing), std::string::npos) << unwritable.err;
        const auto result = nlohmann::json::parse(unwritable.out, nullptr, false);
        EXPECT_FALSE(result.is_discarded()) << base[0] << ": the result was lost: " << unwritable.out;
    }
}

}  // namespace
