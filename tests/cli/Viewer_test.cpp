// --viewer on grid, plan and cover: one self-contained HTML page per run, opened in a real headless
// browser (Debian's chromium, which the README's install line and CI install): it plays as many
// frames as the run's trajectory has entries, shows the frame #frame=K asks for, and draws something.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <cairo.h>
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

/// The pages of several runs in one headless chromium (its own profile under cliScratch()): a harness
/// page holds them in 900 x 700 frames, two to a row, and once everything has loaded copies each
/// page's body data (frames, frame) and text into its own DOM, which chromium dumps; then it takes
/// one screenshot of them all. One browser start for every page: the start is most of a run's time.
struct BrowsedPage {
    long frames = -1, frame = -1;  ///< the page's body data-frames and data-frame, -1 if absent
    long errors = -1;              ///< the page's body data-errors: errors and warnings its scripts reported
    std::string text;              ///< the page's body text (innerText), HTML-escaped as dumped
    /// The 3-D view: data-view3d ("drawn" or why not), and as x0, y0, x1, y1 in page pixels its
    /// canvas and where the arm and the obstacles project (empty when the page has none).
    std::string view3d;
    std::vector<long> canvas3d, arm3d, obstacles3d;
};
struct Browsed {
    int status = -1;
    std::vector<BrowsedPage> pages;
    std::string dom, log;
};
constexpr int kPageWidth = 900, kPageHeight = 700, kPagesPerRow = 2;
// The share of a page's area inked (inkedShare) for a page that played: these pages give 0.19-0.27
// (measured), a page whose script failed 0.01 (only its text), chromium's error page for a missing
// file 0.98.
constexpr double kMinInkedShare = 0.08, kMaxInkedShare = 0.6;

/// Four numbers "a,b,c,d" of a data attribute, or none.
std::vector<long> numbers(const std::string& attributes, const std::string& name) {
    std::smatch m;
    if (!std::regex_search(attributes, m, std::regex(name + "=\"(-?[0-9]+),(-?[0-9]+),(-?[0-9]+),(-?[0-9]+)\"")))
        return {};
    return {std::stol(m[1]), std::stol(m[2]), std::stol(m[3]), std::stol(m[4])};
}

/// True when chromium can be started without any network (a network namespace of its own, as root
/// may make one); else browse() points it at a proxy that is not there.
bool canUnshareNetwork() {
    return std::system("unshare -n true >/dev/null 2>&1") == 0;
}

/// Opens each of @p addresses ("file.html#frame=K...", relative to cliScratch()) in the harness;
/// the screenshot goes to @p png. @p offline: with no network at all (unshare -n, else every
/// request sent to a closed port). @p seconds: how long chromium may take before it is killed (WebGL
/// pages drawn in software on a machine loaded by the suite's other tests took more than a minute).
Browsed browse(const std::vector<std::string>& addresses, const fs::path& png, bool offline = false,
               int seconds = 180) {
    std::string frames;
    for (std::size_t i = 0; i < addresses.size(); ++i)
        frames += "<iframe id=\"page" + std::to_string(i) + "\" src=\"" + addresses[i] + "\"></iframe>";
    const std::string harness =
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><style>body{margin:0;width:" +
        std::to_string(kPageWidth * kPagesPerRow) + "px} iframe{width:" + std::to_string(kPageWidth) +
        "px;height:" + std::to_string(kPageHeight) + "px;border:0;float:left;display:block}</style></head><body>" +
        frames +
        "<script>window.addEventListener(\"load\", () => {\n"
        "  for (const f of document.querySelectorAll(\"iframe\")) {\n"
        "    const d = f.contentDocument, out = document.createElement(\"pre\");\n"
        "    out.id = \"result-\" + f.id;\n"
        "    if (d && d.body) {\n"
        "      out.dataset.frames = d.body.dataset.frames || \"-1\";\n"
        "      out.dataset.frame = d.body.dataset.frame || \"-1\";\n"
        "      out.dataset.errors = d.body.dataset.errors || \"-1\";\n"
        "      const r = f.getBoundingClientRect(), v = d.body.dataset;\n"
        "      out.dataset.view3d = v.view3d || \"\";\n"
        "      if (v.view3dRect) {\n"
        "        const c = v.view3dRect.split(\",\").map(Number);\n"
        "        const x = r.left + c[0], y = r.top + c[1];\n"
        "        out.dataset.canvas = [x, y, x + c[2], y + c[3]].join(\",\");\n"
        "        for (const k of [\"Arm\", \"Obstacles\"]) {\n"
        "          const b = v[\"view3d\" + k].split(\",\").map(Number);\n"
        "          out.dataset[k.toLowerCase()] = [x + b[0], y + b[1], x + b[2], y + b[3]].join(\",\");\n"
        "        }\n"
        "      }\n"
        "      out.textContent = d.body.innerText;\n"
        "    }\n"
        "    document.body.appendChild(out);\n"
        "  }\n"
        "});</script></body></html>\n";
    const fs::path page = cliScratch() / "viewer-harness.html";
    {
        std::ofstream out(page);
        out << harness;
    }
    const fs::path base = cliScratch() / "chromium";
    const int rows = static_cast<int>((addresses.size() + kPagesPerRow - 1) / kPagesPerRow);
    // With no D-Bus on the machine chromium waits for one at start; "disabled:" saves ~0.6 s a run.
    // --allow-file-access-from-files lets the harness read its file:// frames.
    // WebGL (the 3-D view) through SwiftShader, chromium's software renderer.
    const bool unshare = offline && canUnshareNetwork();
    const std::string cmd =
        std::string("DBUS_SESSION_BUS_ADDRESS=disabled: DBUS_SYSTEM_BUS_ADDRESS=disabled: ") +
        (unshare ? "unshare -n " : "") + "timeout " + std::to_string(seconds) + " " + shellQuote(chromium()) +
        " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --hide-scrollbars" +
        (offline && !unshare ? " --proxy-server=http://127.0.0.1:9 --proxy-bypass-list=\"<-loopback>\"" : "") +
        " --allow-file-access-from-files --user-data-dir=" + shellQuote((base.string() + ".profile")) +
        " --window-size=" + std::to_string(kPageWidth * kPagesPerRow) + "," + std::to_string(kPageHeight * rows) +
        " --screenshot=" + shellQuote(png.string()) + " --dump-dom " + shellQuote("file://" + page.string()) +
        " </dev/null >" + shellQuote(base.string() + ".dom") + " 2>" + shellQuote(base.string() + ".log");
    Browsed b;
    b.status = std::system(cmd.c_str());
    b.dom = readWhole(base.string() + ".dom");
    b.log = readWhole(base.string() + ".log");
    for (std::size_t i = 0; i < addresses.size(); ++i) {
        BrowsedPage p;
        std::smatch m;
        const std::regex pre("<pre id=\"result-page" + std::to_string(i) + "\"([^>]*)>([\\s\\S]*?)</pre>");
        if (std::regex_search(b.dom, m, pre)) {
            const std::string attributes = m[1].str();
            p.text = m[2].str();
            std::smatch a;
            if (std::regex_search(attributes, a, std::regex("data-frames=\"(-?[0-9]+)\""))) p.frames = std::stol(a[1]);
            if (std::regex_search(attributes, a, std::regex("data-frame=\"(-?[0-9]+)\""))) p.frame = std::stol(a[1]);
            if (std::regex_search(attributes, a, std::regex("data-errors=\"(-?[0-9]+)\""))) p.errors = std::stol(a[1]);
            if (std::regex_search(attributes, a, std::regex("data-view3d=\"([^\"]*)\""))) p.view3d = a[1];
            p.canvas3d = numbers(attributes, "data-canvas");
            p.arm3d = numbers(attributes, "data-arm");
            p.obstacles3d = numbers(attributes, "data-obstacles");
        }
        b.pages.push_back(std::move(p));
    }
    return b;
}

/// The share of page @p i's area in @p png (the harness's screenshot) drawn in colour: pixels far
/// from both white and the page's background (#f6f6f4). A page whose drawing failed (white, or only
/// its text) gives a few per cent at most.
double inkedShare(const fs::path& png, std::size_t i) {
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        return -1;
    }
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int x0 = static_cast<int>(i % kPagesPerRow) * kPageWidth,
              y0 = static_cast<int>(i / kPagesPerRow) * kPageHeight;
    long inked = 0, total = 0;
    for (int y = y0; y < std::min(h, y0 + kPageHeight); ++y)
        for (int x = x0; x < std::min(w, x0 + kPageWidth); ++x) {
            const std::uint32_t px = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
            const int r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, bl = px & 0xff;
            const int fromWhite = (255 - r) + (255 - g) + (255 - bl);
            const int fromBackground = std::abs(r - 246) + std::abs(g - 246) + std::abs(bl - 244);
            ++total;
            if (std::min(fromWhite, fromBackground) > 24) ++inked;
        }
    cairo_surface_destroy(s);
    return total ? static_cast<double>(inked) / static_cast<double>(total) : 0.0;
}

/// The viewer data of a page written by --viewer (its <script type="application/json"> block).
nlohmann::json pageData(const std::string& html) {
    const std::string open = "<script type=\"application/json\" id=\"run-data\">";
    const std::size_t a = html.find(open);
    if (a == std::string::npos) return nlohmann::json();
    const std::size_t from = a + open.size(), to = html.find("</script>", from);
    return nlohmann::json::parse(html.substr(from, to - from), nullptr, false);
}

/// Nothing the page would fetch: no address, no src= attribute, no stylesheet link or CSS import,
/// outside the inlined three.js (whose strings name XML namespaces and loaders the page does not
/// use: that it fetches nothing either is what opening the pages offline shows).
::testing::AssertionResult isSelfContained(const std::string& page) {
    std::string html = page;
    const std::string library = "<script id=\"three-library\">";
    if (const auto at = html.find(library); at != std::string::npos)
        html.erase(at + library.size(), html.find("</script>", at) - at - library.size());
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
// --json and --viewer; then every page in one headless chromium at #frame=K (a middle frame; the
// last one for RRTConnect's short path), the grid page also at #cell=X,Y, the agent's cell there.
// Expect the result JSON printed, the page self-contained with no .tmp left beside it, data-frames
// equal to the JSON trajectory's length, data-frame equal to K, the counter "K / N", most of each
// page's area drawn in the screenshot, and on the grid page the hover line giving the cell's mark at
// frame K as the page's per-frame mark changes add up to.
GTEST_TEST(Viewer, EveryKindOfRunPlaysInAHeadlessBrowserFrameByFrame) {
    ASSERT_TRUE(haveChromium()) << kNoChromium;
    struct Case {
        std::string name;
        std::vector<std::string> args;
    };
    struct Outcome {  // of the run, for the browser
        long frames = 0, frame = 0;
        std::string address, expectedHover;
    };
    const std::string room = (fs::path(SENSORPLAN_DATA_DIR) / "maps" / "room-32-32-4.map").string();
    const std::vector<Case> cases = {
        {"grid", {"grid", "--map", room, "--algorithm", "osp", "--start", "1,1", "--goal", "30,30"}},
        {"plan-osp", {"plan", "--scene", "2link-boxes"}},
        {"plan-rrtconnect",
         {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--seed", "7", "--time", "2"}},
        {"cover-osp", {"cover", "--scene", "2link-boxes", "--no-oracle"}},
    };
    std::vector<Outcome> outcomes(cases.size());
    sensorplan::testing::forEachCase(cases.size(), [&](std::size_t k) {
        const Case& c = cases[k];
        Outcome& o = outcomes[k];
        const fs::path page = cliScratch() / ("viewer-" + c.name + ".html");
        std::vector<std::string> args = c.args;
        args.insert(args.end(), {"--json", "--viewer", page.string()});
        const auto run = runCli(args);
        ASSERT_EQ(run.exitCode, 0) << c.name << ": " << run.err;
        const auto result = nlohmann::json::parse(run.out, nullptr, false);
        ASSERT_FALSE(result.is_discarded()) << c.name << ": " << run.out;
        o.frames = static_cast<long>(result.at("trajectory").size());
        ASSERT_GE(o.frames, 2) << c.name << ": too short a run to step through";
        ASSERT_TRUE(fs::exists(page)) << c.name;
        EXPECT_FALSE(fs::exists(page.string() + ".tmp")) << c.name;
        const std::string html = readWhole(page);
        EXPECT_TRUE(isSelfContained(html)) << c.name;
        o.frame = c.name == "plan-rrtconnect" ? o.frames : (o.frames + 1) / 2;
        o.address = page.filename().string() + "#frame=" + std::to_string(o.frame);
        if (c.name != "grid") return;
        EXPECT_GT(result.at("failed_moves").get<int>(), 0) << "no failed move to flash";
        // The agent's cell at frame K and its mark there: frame K's marks are frames 1..K's changes.
        const auto& at = result.at("trajectory").at(static_cast<std::size_t>(o.frame - 1));
        const long x = at.at(0).get<long>(), y = at.at(1).get<long>();
        const nlohmann::json data = pageData(html);
        ASSERT_TRUE(data.is_object()) << "no viewer data in the grid page";
        ASSERT_TRUE(data.at("marks_by_frame").is_array()) << data.value("marks_note", std::string("?"));
        ASSERT_EQ(static_cast<long>(data.at("marks_by_frame").size()), o.frames);
        const long cell = y * data.at("width").get<long>() + x;
        long mark = -1;
        for (long f = 0; f < o.frame; ++f) {
            const auto& changes = data.at("marks_by_frame").at(static_cast<std::size_t>(f));
            for (std::size_t i = 0; i + 1 < changes.size(); i += 2)
                if (changes[i].get<long>() == cell) mark = changes[i + 1].get<long>();
        }
        ASSERT_GT(mark, 0) << "the agent's cell is unmarked or the goal before the last frame";
        o.address += "&cell=" + std::to_string(x) + "," + std::to_string(y);
        o.expectedHover = "cell (" + std::to_string(x) + ", " + std::to_string(y) + "): free, visits 1 up to frame " +
                          std::to_string(o.frame) + ", mark " + std::to_string(mark) + " at frame " +
                          std::to_string(o.frame);
    });

    std::vector<std::string> addresses;
    for (const Outcome& o : outcomes) addresses.push_back(o.address);
    const fs::path png = cliScratch() / "viewer-pages.png";
    const Browsed b = browse(addresses, png);
    ASSERT_EQ(b.status, 0) << "chromium failed:\n" << b.log;
    const sensorplan::testing::PngHeader h = sensorplan::testing::readPngHeader(png);
    ASSERT_TRUE(h.png) << png << " is not a PNG";
    ASSERT_EQ(h.width, static_cast<unsigned>(kPageWidth * kPagesPerRow));
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const Case& c = cases[k];
        const Outcome& o = outcomes[k];
        const BrowsedPage& p = b.pages[k];
        EXPECT_EQ(p.frames, o.frames) << c.name << ": the DOM:\n" << b.dom.substr(0, 2000);
        EXPECT_EQ(p.frame, o.frame) << c.name;
        EXPECT_NE(p.text.find(std::to_string(o.frame) + " / " + std::to_string(o.frames)), std::string::npos)
            << c.name << ": no frame counter \"" << o.frame << " / " << o.frames << "\" in:\n"
            << p.text;
        if (!o.expectedHover.empty()) {
            EXPECT_NE(p.text.find(o.expectedHover), std::string::npos)
                << c.name << ": no \"" << o.expectedHover << "\" in:\n"
                << p.text;
        }
        const double inked = inkedShare(png, k);
        EXPECT_GT(inked, kMinInkedShare) << c.name << ": too little of the page drawn in " << png;
        EXPECT_LT(inked, kMaxInkedShare) << c.name << ": not the viewer's picture in " << png;
    }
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
    // A budget of NaN passed CLI11's range check (no comparison with NaN is true) and wrote a page.
    for (const char* budget : {"nan", "-nan"}) {
        const auto nan = runCli({"plan", "--scene", "2link-boxes", "--viewer", (cliScratch() / "nan.html").string(),
                                 "--viewer-mb", budget});
        EXPECT_EQ(nan.exitCode, 2) << nan.err;
        EXPECT_NE(nan.err.find("--viewer-mb"), std::string::npos) << nan.err;
        EXPECT_TRUE(nan.out.empty()) << "ran anyway: " << nan.out;
    }
}

}  // namespace

// Setup: `cover --scene horn-3` (2,840 frames, 2,170 failed moves; a 0.32 MB page) with --viewer-mb
// 0.15, and the same run's whole page. Expect the thinned page within 150,000 bytes, saying what it
// left out (sampling, caption), its kept frames increasing from the first to the last, every kept
// frame's failed moves, the cleaned cells' visits those of every frame (the whole page's count),
// and the page playing in the browser: its counter K / shown at its last frame, the status line
// naming the run's frame.
GTEST_TEST(Viewer, ALongRunsPageIsThinnedToItsBudgetAndStillPlays) {
    ASSERT_TRUE(haveChromium()) << kNoChromium;
    const fs::path thin = cliScratch() / "viewer-thin.html", whole = cliScratch() / "viewer-whole.html";
    const auto small = runCli(
        {"cover", "--scene", "horn-3", "--no-oracle", "--json", "--viewer", thin.string(), "--viewer-mb", "0.15"});
    ASSERT_EQ(small.exitCode, 0) << small.err;
    const auto big = runCli({"cover", "--scene", "horn-3", "--no-oracle", "--viewer", whole.string()});
    ASSERT_EQ(big.exitCode, 0) << big.err;
    const nlohmann::json result = nlohmann::json::parse(small.out);
    const std::size_t frames = result.at("trajectory").size();
    ASSERT_GT(fs::file_size(whole), 150000u) << "the whole page fits: nothing to thin";
    EXPECT_LE(fs::file_size(thin), 150000u);
    const std::string html = readWhole(thin);
    EXPECT_TRUE(isSelfContained(html));
    const nlohmann::json d = pageData(html), w = pageData(readWhole(whole));
    ASSERT_TRUE(d.is_object() && w.is_object());
    EXPECT_FALSE(w.contains("sampling"));
    ASSERT_TRUE(d.contains("sampling"));
    const auto& s = d.at("sampling");
    const std::size_t shown = d.at("arms").size();
    EXPECT_EQ(s.at("frames").get<std::size_t>(), frames);
    EXPECT_EQ(s.at("shown").get<std::size_t>(), shown);
    EXPECT_LT(shown, frames);
    EXPECT_EQ(s.at("failed_moves").get<long>(), result.at("failed_moves").get<long>());
    EXPECT_NE(d.at("caption").get<std::string>().find("This page shows " + std::to_string(shown) + " of the run's " +
                                                      std::to_string(frames) + " frames"),
              std::string::npos);
    const auto& kept = d.at("frame_moves");
    ASSERT_EQ(kept.size(), shown);
    EXPECT_EQ(kept.front().get<std::size_t>(), 1u);
    EXPECT_EQ(kept.back().get<std::size_t>(), frames);
    for (std::size_t k = 1; k < kept.size(); ++k) EXPECT_LT(kept[k - 1].get<long>(), kept[k].get<long>());
    // Each kept frame's failed moves, as the whole page has them (frames renumbered).
    std::multiset<long> keptFailures, wholeFailures;
    for (std::size_t k = 0; k + 2 < d.at("failed").size(); k += 3)
        keptFailures.insert(kept.at(d.at("failed")[k].get<std::size_t>() - 1).get<long>());
    std::set<long> keptFrames;
    for (const auto& f : kept) keptFrames.insert(f.get<long>());
    for (std::size_t k = 0; k + 2 < w.at("failed").size(); k += 3)
        if (keptFrames.count(w.at("failed")[k].get<long>())) wholeFailures.insert(w.at("failed")[k].get<long>());
    EXPECT_FALSE(keptFailures.empty());
    EXPECT_EQ(keptFailures, wholeFailures);
    EXPECT_EQ(s.at("failed_shown").get<std::size_t>(), keptFailures.size());
    // Visits per cell: the kept frames' cells and the dropped frames' (visits_between) are every frame's.
    std::map<long, long> thinVisits, wholeVisits;
    for (const auto& c : w.at("cells"))
        if (c.get<long>() >= 0) ++wholeVisits[c.get<long>()];
    for (std::size_t k = 0; k < shown; ++k) {
        if (d.at("cells")[k].get<long>() >= 0) ++thinVisits[d.at("cells")[k].get<long>()];
        const auto& between = d.at("visits_between")[k];
        for (std::size_t b = 0; b + 1 < between.size(); b += 2)
            thinVisits[between[b].get<long>()] += between[b + 1].get<long>();
    }
    EXPECT_EQ(thinVisits, wholeVisits);

    const fs::path png = cliScratch() / "viewer-thin.png";
    const Browsed b = browse({thin.filename().string() + "#frame=" + std::to_string(shown)}, png);
    ASSERT_EQ(b.status, 0) << "chromium failed:\n" << b.log;
    const BrowsedPage& p = b.pages.at(0);
    EXPECT_EQ(p.frames, static_cast<long>(shown));
    EXPECT_EQ(p.frame, static_cast<long>(shown));
    EXPECT_NE(p.text.find(std::to_string(shown) + " / " + std::to_string(shown)), std::string::npos) << p.text;
    EXPECT_NE(p.text.find("(frame " + std::to_string(frames) + " of the run's " + std::to_string(frames) + ")"),
              std::string::npos)
        << p.text;
    const double inked = inkedShare(png, 0);
    EXPECT_GT(inked, kMinInkedShare);
    EXPECT_LT(inked, kMaxInkedShare);
}

namespace {

/// Counts the pixels of @p png inside @p box (x0, y0, x1, y1) for which @p keep(r, g, b) holds; the
/// box's area goes to @p area.
template <class Keep>
long countPixels(const fs::path& png, const std::vector<long>& box, Keep keep, long& area) {
    area = 0;
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS || box.size() != 4) {
        cairo_surface_destroy(s);
        return -1;
    }
    const long w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    long n = 0;
    for (long y = std::max(0L, box[1]); y < std::min(h, box[3]); ++y)
        for (long x = std::max(0L, box[0]); x < std::min(w, box[2]); ++x) {
            const std::uint32_t px = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
            ++area;
            if (keep(static_cast<int>((px >> 16) & 0xff), static_cast<int>((px >> 8) & 0xff),
                     static_cast<int>(px & 0xff)))
                ++n;
        }
    cairo_surface_destroy(s);
    return n;
}

/// The pixels that differ (by more than 48 in r + g + b) between the boxes @p a and @p b of @p png
/// (the same size), and their area.
long differingPixels(const fs::path& png, const std::vector<long>& a, const std::vector<long>& b, long& area) {
    area = 0;
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS || a.size() != 4 || b.size() != 4) {
        cairo_surface_destroy(s);
        return -1;
    }
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const long w = std::min(a[2] - a[0], b[2] - b[0]), h = std::min(a[3] - a[1], b[3] - b[1]);
    long n = 0;
    const auto at = [&](long x, long y) { return *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x); };
    for (long y = 0; y < h; ++y)
        for (long x = 0; x < w; ++x) {
            const std::uint32_t p = at(a[0] + x, a[1] + y), q = at(b[0] + x, b[1] + y);
            int d = 0;
            for (int shift : {0, 8, 16})
                d += std::abs(static_cast<int>((p >> shift) & 0xff) - static_cast<int>((q >> shift) & 0xff));
            ++area;
            if (d > 48) ++n;
        }
    cairo_surface_destroy(s);
    return n;
}

// The 3-D view's colours (viewer.html), as Lambert shading and the obstacles' transparency over
// white leave them: the arm blue, the obstacles orange-brown.
bool armBlue(int r, int g, int b) {
    return b > r + 40 && b > g + 25;
}
bool obstacleBrown(int r, int g, int b) {
    return r > b + 35 && r > g + 15;
}

/// A sphere of @p radius as an OBJ of @p rings x 2 @p rings quads (4 @p rings^2 triangles, less the poles').
void writeSphereObj(const fs::path& path, double radius, int rings) {
    std::ofstream out(path);
    const double pi = 3.14159265358979323846;
    for (int i = 0; i <= rings; ++i)
        for (int j = 0; j < 2 * rings; ++j) {
            const double t = pi * i / rings, p = pi * j / rings;
            out << "v " << radius * std::sin(t) * std::cos(p) << ' ' << radius * std::sin(t) * std::sin(p) << ' '
                << radius * std::cos(t) << '\n';
        }
    const auto id = [rings](int i, int j) { return i * 2 * rings + (j % (2 * rings)) + 1; };
    for (int i = 0; i < rings; ++i)
        for (int j = 0; j < 2 * rings; ++j) {
            if (i > 0) out << "f " << id(i, j) << ' ' << id(i + 1, j) << ' ' << id(i, j + 1) << '\n';
            if (i + 1 < rings) out << "f " << id(i, j + 1) << ' ' << id(i + 1, j) << ' ' << id(i + 1, j + 1) << '\n';
        }
}

}  // namespace

// Setup: plan (OSP) on panda-shelf (1,488 moves) and on ur5-table-bins (6 moves), and plan on
// 2link-boxes with its mesh pillar replaced by a sphere mesh of 39,600 triangles and --viewer-mb
// 1.3; the two arm pages opened in one headless chromium with no network (its own network namespace,
// or every request sent to a closed port), each at frame 1 and at its last frame.
// Expect every page self-contained outside the inlined three.js; each opened, its 3-D view drawn
// ("drawn") with no error or warning from its scripts, arm-blue pixels on at least 3% of the box where the arm
// projects and obstacle-brown on 5% of the obstacles' box; the 3-D canvas at frame 1 and at the last
// frame differing on at least 1% of its pixels, the arm projecting elsewhere; the mesh page within
// 1.3 MB, its mesh decimated (fewer triangles shown than it has, every index a vertex).
GTEST_TEST(Viewer3d, ArmRunsAreDrawnIn3dPosedFrameByFrameWithNoNetwork) {
    ASSERT_TRUE(haveChromium()) << kNoChromium;
    const fs::path sphere = cliScratch() / "viewer3d-sphere.obj";
    writeSphereObj(sphere, 0.9, 100);
    std::string boxes = readWhole(fs::path(SENSORPLAN_DATA_DIR) / "2link-boxes.yaml");
    const std::string pillar = "file: meshes/cylinder.stl, scale: [3, 3, 3], xyz: [-6.5, -3.5, 0]";
    ASSERT_NE(boxes.find(pillar), std::string::npos) << "2link-boxes.yaml changed: its pillar is not there";
    boxes.replace(boxes.find(pillar), pillar.size(), "file: " + sphere.string() + ", xyz: [-6.5, -3.5, 0]");
    const fs::path meshScene = cliScratch() / "viewer3d-sphere.yaml";
    {
        std::ofstream out(meshScene);
        out << boxes;
    }
    struct Case {
        std::string name;
        std::vector<std::string> args;
        long frames = 0;
    };
    std::vector<Case> cases = {{"panda-shelf", {"plan", "--scene", "panda-shelf"}},
                               {"ur5-table-bins", {"plan", "--scene", "ur5-table-bins"}},
                               {"sphere-mesh", {"plan", "--scene", meshScene.string(), "--viewer-mb", "1.3"}}};
    sensorplan::testing::forEachCase(cases.size(), [&](std::size_t k) {
        Case& c = cases[k];
        std::vector<std::string> args = c.args;
        const fs::path page = cliScratch() / ("viewer3d-" + c.name + ".html");
        args.insert(args.end(), {"--json", "--viewer", page.string()});
        const auto run = runCli(args);
        ASSERT_EQ(run.exitCode, 0) << c.name << ": " << run.err;
        c.frames = static_cast<long>(nlohmann::json::parse(run.out).at("trajectory").size());
        const std::string html = readWhole(page);
        EXPECT_TRUE(isSelfContained(html)) << c.name;
        const nlohmann::json d = pageData(html);
        ASSERT_TRUE(d.is_object() && d.contains("view3d")) << c.name << ": no 3-D data";
        EXPECT_EQ(static_cast<long>(d.at("poses").size()), static_cast<long>(d.at("arms").size())) << c.name;
        if (c.name != "sphere-mesh") return;
        EXPECT_LE(html.size(), 1'300'000u);
        const auto& v = d.at("view3d");
        ASSERT_TRUE(v.contains("decimation")) << "the sphere was not decimated";
        EXPECT_EQ(v.at("decimation").at("triangles").get<long>(), 39600);
        EXPECT_LT(v.at("decimation").at("shown").get<long>(), 39600);
        for (const auto& g : v.at("geometries")) {
            if (g.at("type") != "mesh") continue;
            const std::size_t vertices = g.at("v").size() / 3;
            EXPECT_GT(g.at("t").size(), 0u);
            for (const auto& i : g.at("t")) ASSERT_LT(i.get<std::size_t>(), vertices);
        }
    });
    ASSERT_GE(cases[0].frames, 2);
    ASSERT_GE(cases[1].frames, 2);
    const std::vector<std::string> addresses = {
        "viewer3d-panda-shelf.html#frame=1",
        "viewer3d-panda-shelf.html#frame=" + std::to_string(cases[0].frames),
        "viewer3d-ur5-table-bins.html#frame=1",
        "viewer3d-ur5-table-bins.html#frame=" + std::to_string(cases[1].frames),
    };
    const fs::path png = cliScratch() / "viewer3d-pages.png";
    const Browsed b = browse(addresses, png, true);
    ASSERT_EQ(b.status, 0) << "chromium failed:\n" << b.log;
    EXPECT_EQ(b.log.find("Uncaught"), std::string::npos) << b.log;
    for (std::size_t k = 0; k < addresses.size(); ++k) {
        const BrowsedPage& p = b.pages[k];
        EXPECT_EQ(p.view3d, "drawn") << addresses[k] << ": the DOM:\n" << b.dom.substr(0, 2000);
        EXPECT_EQ(p.errors, 0) << addresses[k];
        ASSERT_EQ(p.canvas3d.size(), 4u) << addresses[k];
        long area = 0;
        const long arm = countPixels(png, p.arm3d, armBlue, area);
        EXPECT_GT(arm, area * 3 / 100) << addresses[k] << ": " << arm << " arm pixels of " << area << " in " << png;
        const long walls = countPixels(png, p.obstacles3d, obstacleBrown, area);
        EXPECT_GT(walls, area * 5 / 100) << addresses[k] << ": " << walls << " obstacle pixels of " << area;
    }
    for (std::size_t k : {0u, 2u}) {
        long area = 0;
        const long moved = differingPixels(png, b.pages[k].canvas3d, b.pages[k + 1].canvas3d, area);
        EXPECT_GT(moved, area / 100) << addresses[k] << " and " << addresses[k + 1] << ": " << moved << " of " << area
                                     << " pixels differ in " << png;
        EXPECT_NE(b.pages[k].arm3d, b.pages[k + 1].arm3d) << addresses[k];
    }
}

// Setup: plan (OSP) on panda-shelf, whose written start (Franka's ready pose) is no lattice vertex,
// with --json, --viewer and --picture; then the same scene with the start written as the vertex
// the first run started from (its trajectory's first entry). Expect the first page to hold the
// written start, the vertex's arm (frame 1's) and the motion between them from the written start's
// tool point to the vertex's, and the first picture to draw more of the start's green (the written
// start dashed, the motion) than the second; the second page to have no motion.
GTEST_TEST(Viewer, PictureAndViewerDrawTheWrittenStartItsVertexAndTheMotionBetween) {
    const fs::path dir = cliScratch();
    const auto run = [&](const std::string& scene, const std::string& name) {
        const auto r = runCli({"plan", "--scene", scene, "--json", "--viewer", (dir / (name + ".html")).string(),
                               "--picture", (dir / (name + ".png")).string()});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(r.out, nullptr, false);
    };
    const nlohmann::json first = run("panda-shelf", "start-written");
    ASSERT_FALSE(first.is_discarded());
    const nlohmann::json d = pageData(readWhole(dir / "start-written.html"));
    ASSERT_TRUE(d.is_object());
    ASSERT_TRUE(d.at("start_motion").is_array()) << "no motion from the written start to its vertex";
    const auto& motion = d.at("start_motion");
    const auto& written = d.at("start_arm");
    const auto& vertex = d.at("start_vertex_arm");
    ASSERT_GE(motion.size(), 4u);
    const auto tool = [](const nlohmann::json& flat) {
        return std::make_pair(flat[flat.size() - 2].get<double>(), flat[flat.size() - 1].get<double>());
    };
    EXPECT_EQ(std::make_pair(motion[0].get<double>(), motion[1].get<double>()), tool(written));
    EXPECT_EQ(tool(motion), tool(vertex));
    EXPECT_EQ(vertex, d.at("arms").at(0)) << "the vertex drawn is not where frame 1 has the arm";
    EXPECT_NE(written, vertex);
    // The same scene, its start written as that vertex: nothing between them to draw.
    std::string yaml = readWhole(fs::path(SENSORPLAN_DATA_DIR) / "arms" / "panda-shelf.yaml");
    const std::string line = "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]";
    ASSERT_NE(yaml.find(line), std::string::npos) << "panda-shelf.yaml's start changed";
    yaml.replace(yaml.find(line), line.size(), "start: " + first.at("trajectory").at(0).dump());
    yaml.replace(yaml.find("urdf: urdf/"), 11,
                 "urdf: " + (fs::path(SENSORPLAN_DATA_DIR) / "arms" / "urdf").string() + "/");
    const fs::path onVertex = dir / "panda-shelf-on-vertex.yaml";
    {
        std::ofstream out(onVertex);
        out << yaml;
    }
    run(onVertex.string(), "start-vertex");
    const nlohmann::json v = pageData(readWhole(dir / "start-vertex.html"));
    ASSERT_TRUE(v.is_object());
    EXPECT_TRUE(v.at("start_motion").is_null());
    // The start's green (kStart 0.10, 0.60, 0.20) on more pixels where the written start and its motion are drawn.
    const auto green = [](int r, int g, int b) {
        return std::abs(r - 26) <= 8 && std::abs(g - 153) <= 8 && std::abs(b - 51) <= 8;
    };
    long area = 0;
    const std::vector<long> all = {0, 0, 100000, 100000};
    const long withMotion = countPixels(dir / "start-written.png", all, green, area);
    const long without = countPixels(dir / "start-vertex.png", all, green, area);
    EXPECT_GT(withMotion, without + 50) << withMotion << " green pixels with the written start, " << without
                                        << " without";
}
