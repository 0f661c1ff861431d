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
    std::string text;              ///< the page's body text (innerText), HTML-escaped as dumped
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

/// Opens each of @p addresses ("file.html#frame=K...", relative to cliScratch()) in the harness;
/// the screenshot goes to @p png.
Browsed browse(const std::vector<std::string>& addresses, const fs::path& png) {
    std::string frames;
    for (std::size_t i = 0; i < addresses.size(); ++i)
        frames += "<iframe id=\"page" + std::to_string(i) + "\" src=\"" + addresses[i] + "\"></iframe>";
    const std::string harness = "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><style>body{margin:0;width:" +
                                std::to_string(kPageWidth * kPagesPerRow) +
                                "px} iframe{width:" + std::to_string(kPageWidth) +
                                "px;height:" + std::to_string(kPageHeight) +
                                "px;border:0;float:left;display:block}</style></head><body>" + frames +
                                "<script>window.addEventListener(\"load\", () => {\n"
                                "  for (const f of document.querySelectorAll(\"iframe\")) {\n"
                                "    const d = f.contentDocument, out = document.createElement(\"pre\");\n"
                                "    out.id = \"result-\" + f.id;\n"
                                "    if (d && d.body) {\n"
                                "      out.dataset.frames = d.body.dataset.frames || \"-1\";\n"
                                "      out.dataset.frame = d.body.dataset.frame || \"-1\";\n"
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
    const std::string cmd =
        "DBUS_SESSION_BUS_ADDRESS=disabled: DBUS_SYSTEM_BUS_ADDRESS=disabled: timeout 60 " + shellQuote(chromium()) +
        " --headless --no-sandbox --disable-gpu --hide-scrollbars --allow-file-access-from-files --user-data-dir=" +
        shellQuote((base.string() + ".profile")) + " --window-size=" + std::to_string(kPageWidth * kPagesPerRow) + "," +
        std::to_string(kPageHeight * rows) + " --screenshot=" + shellQuote(png.string()) + " --dump-dom " +
        shellQuote("file://" + page.string()) + " </dev/null >" + shellQuote(base.string() + ".dom") + " 2>" +
        shellQuote(base.string() + ".log");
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
