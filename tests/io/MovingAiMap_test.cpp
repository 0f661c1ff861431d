/// Moving AI map files: every malformed input is refused with "FILE:LINE: message naming the value",
/// every bundled map parses with its announced size, a generated 1000 x 1000 map parses, and the
/// writer round-trips.
#include "sensorplan/io/MovingAiMap.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "sensorplan/core/Error.h"

namespace {

namespace fs = std::filesystem;
using sensorplan::GridGraph;
using sensorplan::InputError;
using sensorplan::MovingAiMap;

/// A scratch folder for this test program, removed at exit.
const fs::path& scratch() {
    static const fs::path dir = [] {
        fs::path d = fs::temp_directory_path() / ("sensorplan-io-test-" + std::to_string(::getpid()));
        fs::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(fs::temp_directory_path() / ("sensorplan-io-test-" + std::to_string(::getpid())), ec);
        });
        return d;
    }();
    return dir;
}

std::string writeFile(const std::string& name, const std::string& bytes) {
    const fs::path p = scratch() / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << bytes;
    return p.string();
}

/// Loads @p text from a file named @p name and expects an InputError whose message starts with
/// "FILE:LINE:" and contains every one of @p fragments.
void expectRefused(const std::string& name, const std::string& text, int line,
                   const std::vector<std::string>& fragments) {
    const std::string path = writeFile(name, text);
    try {
        MovingAiMap::load(path);
        ADD_FAILURE() << name << ": accepted, expected an InputError";
    } catch (const InputError& e) {
        const std::string message = e.what();
        const std::string where = path + ":" + std::to_string(line) + ": ";
        EXPECT_EQ(message.rfind(where, 0), 0u)
            << name << ": message does not start with \"" << where << "\": " << message;
        for (const std::string& f : fragments)
            EXPECT_NE(message.find(f), std::string::npos) << name << ": message lacks \"" << f << "\": " << message;
    }
}

const char* kHeader4x3 = "type octile\nheight 3\nwidth 4\nmap\n";

// --- files that cannot be read

GTEST_TEST(MovingAiMapLoad, MissingFileNamesThePath) {
    const std::string path = (scratch() / "does-not-exist.map").string();
    try {
        MovingAiMap::load(path);
        FAIL() << "accepted a missing file";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
    }
}

GTEST_TEST(MovingAiMapLoad, DirectoryIsRefused) {
    try {
        MovingAiMap::load(scratch().string());
        FAIL() << "accepted a directory";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(scratch().string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
    }
}

GTEST_TEST(MovingAiMapLoad, EmptyFile) {
    expectRefused("empty.map", "", 1, {"empty file", "type"});
}

// --- header keys

GTEST_TEST(MovingAiMapHeader, MisspeltOrMissingKeys) {
    expectRefused("typ.map", "typ octile\nheight 3\nwidth 4\nmap\n....\n....\n....\n", 1, {"\"typ octile\""});
    expectRefused("Type.map", "Type octile\nheight 3\nwidth 4\nmap\n....\n....\n....\n", 1, {"\"Type octile\""});
    expectRefused("no-type.map", "height 3\nwidth 4\nmap\n....\n....\n....\n", 1, {"\"height 3\"", "type"});
    expectRefused("heigth.map", "type octile\nheigth 3\nwidth 4\nmap\n....\n....\n....\n", 2, {"\"heigth 3\""});
    expectRefused("swapped.map", "type octile\nwidth 4\nheight 3\nmap\n....\n....\n....\n", 2,
                  {"\"width 4\"", "height"});
    expectRefused("widht.map", "type octile\nheight 3\nwidht 4\nmap\n....\n....\n....\n", 3, {"\"widht 4\""});
    expectRefused("maps.map", "type octile\nheight 3\nwidth 4\nmaps\n....\n....\n....\n", 4, {"\"maps\""});
    expectRefused("no-map.map", "type octile\nheight 3\nwidth 4\n....\n....\n....\n", 4, {"\"....\"", "map"});
    expectRefused("blank-first.map", "\ntype octile\nheight 3\nwidth 4\nmap\n", 1, {"empty line"});
    expectRefused("no-type-word.map", "type\nheight 3\nwidth 4\nmap\n....\n....\n....\n", 1, {"type", "no value"});
    expectRefused("type-extra.map", "type octile x\nheight 3\nwidth 4\nmap\n....\n....\n....\n", 1, {"\"x\""});
}

GTEST_TEST(MovingAiMapHeader, BadNumbers) {
    auto withHeight = [](const std::string& h) { return "type octile\nheight " + h + "\nwidth 4\nmap\n....\n"; };
    expectRefused("h-abc.map", withHeight("abc"), 2, {"height", "\"abc\"", "not a whole number"});
    expectRefused("h-4x.map", withHeight("4x"), 2, {"\"4x\""});
    expectRefused("h-float.map", withHeight("3.5"), 2, {"\"3.5\""});
    expectRefused("h-neg.map", withHeight("-3"), 2, {"height -3", "negative"});
    expectRefused("h-zero.map", withHeight("0"), 2, {"height 0", "positive"});
    expectRefused("h-overflow.map", withHeight("99999999999"), 2, {"height 99999999999", "too large"});
    expectRefused("h-huge.map", withHeight(std::string(60, '9')), 2, {"height 9999", "too large"});
    expectRefused("h-extra.map", withHeight("3 4"), 2, {"\"4\""});
    expectRefused("h-none.map", "type octile\nheight\nwidth 4\nmap\n", 2, {"height", "no value"});
    expectRefused("w-abc.map", "type octile\nheight 1\nwidth abc\nmap\n....\n", 3, {"width", "\"abc\""});
    expectRefused("w-neg.map", "type octile\nheight 1\nwidth -1\nmap\n....\n", 3, {"width -1"});
    expectRefused("w-zero.map", "type octile\nheight 1\nwidth 0\nmap\n\n", 3, {"width 0"});
    expectRefused("w-overflow.map", "type octile\nheight 1\nwidth 99999999999\nmap\n", 3, {"width 99999999999"});
}

GTEST_TEST(MovingAiMapHeader, TooManyCells) {
    // Each dimension is fine on its own; the product exceeds GridGraph::kMaxCells.
    expectRefused("too-large.map", "type octile\nheight 10000\nwidth 10000\nmap\n", 3,
                  {"10000 x 10000", "100000000 cells", std::to_string(GridGraph::kMaxCells)});
}

// --- map rows

GTEST_TEST(MovingAiMapRows, TooFewRows) {
    expectRefused("few.map", std::string(kHeader4x3) + "....\n....\n", 7, {"too few map rows", "2 of the 3"});
    expectRefused("few-trailing-blank.map", std::string(kHeader4x3) + "....\n....\n\n\n", 7, {"2 of the 3"});
    expectRefused("no-rows.map", kHeader4x3, 5, {"0 of the 3"});
}

GTEST_TEST(MovingAiMapRows, TooManyRows) {
    expectRefused("many.map", std::string(kHeader4x3) + "....\n....\n....\n@@@@\n", 8,
                  {"too many map rows", "\"@@@@\""});
    expectRefused("many-after-blank.map", std::string(kHeader4x3) + "....\n....\n....\n\nxy\n", 9, {"\"xy\""});
}

GTEST_TEST(MovingAiMapRows, RowOfTheWrongLength) {
    expectRefused("short-row.map", std::string(kHeader4x3) + "....\n...\n....\n", 6,
                  {"row y=1", "3 characters", "expected 4"});
    expectRefused("long-row.map", std::string(kHeader4x3) + "....\n....\n.....\n", 7, {"row y=2", "5 characters"});
    expectRefused("empty-row.map", std::string(kHeader4x3) + "....\n\n....\n", 6, {"row y=1", "0 characters"});
}

GTEST_TEST(MovingAiMapRows, TruncatedFile) {
    expectRefused("cut-header.map", "type octile\nheight 3\n", 3, {"file ends", "width"});
    expectRefused("cut-header-mid.map", "type octile\nhei", 2, {"\"hei\""});
    expectRefused("cut-row.map", std::string(kHeader4x3) + "....\n....\n..", 7, {"row y=2", "2 characters"});
    expectRefused("cut-before-map.map", "type octile\nheight 3\nwidth 4\n", 4, {"file ends", "map"});
}

// --- binary content

GTEST_TEST(MovingAiMapBytes, ControlAndNonAsciiBytesNameLineAndByte) {
    expectRefused("nul.map", std::string(kHeader4x3) + "....\n..\0.\n....\n" + std::string(1, '\0'), 6,
                  {"binary content", "0x00", "NUL", "column 3"});
    expectRefused("nul-header.map", std::string("type oct\0ile\nheight 3\n", 22), 1, {"0x00"});
    expectRefused("ctrl.map", std::string(kHeader4x3) + "....\n....\n.\x01..\n", 7, {"0x01"});
    expectRefused("tab.map", "type\toctile\nheight 3\nwidth 4\nmap\n....\n....\n....\n", 1, {"0x09", "tab"});
    expectRefused("lone-cr.map", std::string(kHeader4x3) + "....\r....\n....\n", 5, {"0x0D"});
    expectRefused("del.map", std::string(kHeader4x3) + "....\n....\n...\x7F\n", 7, {"0x7F"});
    expectRefused("utf8.map", std::string(kHeader4x3) + "....\n..\xC3\xA9\n....\n", 6, {"non-ASCII", "0xC3"});
    expectRefused("bom.map", "\xEF\xBB\xBFtype octile\nheight 3\nwidth 4\nmap\n....\n....\n....\n", 1, {"0xEF"});
    expectRefused("elf.map",
                  std::string("\x7F"
                              "ELF\x02\x01\x01\0\0",
                              9),
                  1, {"0x7F"});
}

// --- what is accepted

GTEST_TEST(MovingAiMapParse, CharactersAndSize) {
    const MovingAiMap m = MovingAiMap::load(writeFile("ok.map", std::string(kHeader4x3) + ".GS@\nTW x\n....\n"));
    EXPECT_EQ(m.type(), "octile");
    EXPECT_EQ(m.width(), 4);
    EXPECT_EQ(m.height(), 3);
    const GridGraph& g = m.grid();
    EXPECT_FALSE(g.blocked(g.id(0, 0)));  // .
    EXPECT_FALSE(g.blocked(g.id(1, 0)));  // G
    EXPECT_FALSE(g.blocked(g.id(2, 0)));  // S
    EXPECT_TRUE(g.blocked(g.id(3, 0)));   // @
    EXPECT_TRUE(g.blocked(g.id(0, 1)));   // T
    EXPECT_TRUE(g.blocked(g.id(1, 1)));   // W
    EXPECT_TRUE(g.blocked(g.id(2, 1)));   // space
    EXPECT_TRUE(g.blocked(g.id(3, 1)));   // x
    EXPECT_EQ(m.cell(1, 1), 'W');
    for (int x = 0; x < 4; ++x) EXPECT_FALSE(g.blocked(g.id(x, 2)));
}

GTEST_TEST(MovingAiMapParse, CrlfTrailingEmptyLinesAndNoFinalNewline) {
    const std::string rows = "@...\n.@..\n..@.\n";
    std::string crlf;
    for (char c : std::string(kHeader4x3) + rows) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const std::vector<std::string> variants = {
        std::string(kHeader4x3) + rows,
        crlf,
        std::string(kHeader4x3) + rows + "\n\n\n",
        crlf + "\r\n\r\n",
        std::string(kHeader4x3) + rows.substr(0, rows.size() - 1),
        "type  octile  \nheight 03\nwidth 4\nmap \n" + rows,
    };
    for (std::size_t i = 0; i < variants.size(); ++i) {
        const MovingAiMap m = MovingAiMap::load(writeFile("variant" + std::to_string(i) + ".map", variants[i]));
        EXPECT_EQ(m.width(), 4) << "variant " << i;
        EXPECT_EQ(m.height(), 3) << "variant " << i;
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(m.grid().blocked(m.grid().id(k, k))) << "variant " << i;
        EXPECT_FALSE(m.grid().blocked(m.grid().id(3, 0))) << "variant " << i;
    }
}

GTEST_TEST(MovingAiMapParse, ParseFromTextNamesTheGivenName) {
    try {
        MovingAiMap::parse("type octile\nheight x\n", "inline-text");
        FAIL() << "accepted height x";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("inline-text:2: ", 0), 0u) << e.what();
    }
}

// --- the bundled maps

/// Counts the blocked cells of a map file independently of the parser (plain line splitting).
std::uint64_t countBlocked(const std::string& path, int height) {
    std::ifstream in(path);
    std::string line;
    for (int i = 0; i < 4; ++i) std::getline(in, line);
    std::uint64_t blocked = 0;
    for (int y = 0; y < height && std::getline(in, line); ++y)
        for (char c : line) blocked += (c == '.' || c == 'G' || c == 'S' || c == '\r') ? 0 : 1;
    return blocked;
}

GTEST_TEST(MovingAiMapBundled, EveryBundledMapParsesWithItsSize) {
    const fs::path dir = fs::path(SENSORPLAN_DATA_DIR) / "maps";
    const std::map<std::string, std::pair<int, int>> expected = {
        {"empty-16-16.map", {16, 16}},
        {"random-32-32-20.map", {32, 32}},
        {"random-64-64-20.map", {64, 64}},
        {"room-32-32-4.map", {32, 32}},
        {"maze-32-32-2.map", {32, 32}},
        {"game-128-128.map", {128, 128}},
        {"warehouse-10-20-10-2-1.map", {161, 63}},
    };
    for (const auto& [name, size] : expected) {
        const std::string path = (dir / name).string();
        ASSERT_TRUE(fs::exists(path)) << path;
        const MovingAiMap m = MovingAiMap::load(path);
        EXPECT_EQ(m.width(), size.first) << name;
        EXPECT_EQ(m.height(), size.second) << name;
        std::uint64_t blocked = 0;
        for (sensorplan::VertexId v = 0; v < m.grid().idBound(); ++v) blocked += m.grid().blocked(v) ? 1 : 0;
        EXPECT_EQ(blocked, countBlocked(path, size.second)) << name;
        if (name == "empty-16-16.map") {
            EXPECT_EQ(blocked, 0u);
        } else {
            EXPECT_GT(blocked, 0u) << name;
        }
    }
    // Any map added later must parse too.
    std::size_t count = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".map") continue;
        ++count;
        EXPECT_NO_THROW(MovingAiMap::load(entry.path().string())) << entry.path();
    }
    EXPECT_GE(count, expected.size());
}

// --- a large generated map and the writer

/// An open 1000 x 1000 area with scattered rectangular obstacles (deterministic).
GridGraph openArea(int size, std::uint32_t seed) {
    GridGraph g(size, size);
    std::uint64_t state = seed;
    auto next = [&state]() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<std::uint32_t>(state >> 33);
    };
    for (int i = 0; i < size * size / 200; ++i) {
        const int x0 = static_cast<int>(next() % size), y0 = static_cast<int>(next() % size);
        const int w = 1 + static_cast<int>(next() % 8), h = 1 + static_cast<int>(next() % 8);
        for (int y = y0; y < std::min(size, y0 + h); ++y)
            for (int x = x0; x < std::min(size, x0 + w); ++x) g.setBlocked(g.id(x, y));
    }
    return g;
}

GTEST_TEST(MovingAiMapLarge, Generated1000x1000MapRoundTrips) {
    const GridGraph original = openArea(1000, 7);
    const std::string path = (scratch() / "open-1000-1000.map").string();
    sensorplan::writeMovingAiMap(original, path);
    const MovingAiMap m = MovingAiMap::load(path);
    ASSERT_EQ(m.width(), 1000);
    ASSERT_EQ(m.height(), 1000);
    std::uint64_t blocked = 0, mismatches = 0;
    for (sensorplan::VertexId v = 0; v < original.idBound(); ++v) {
        blocked += original.blocked(v) ? 1 : 0;
        mismatches += original.blocked(v) != m.grid().blocked(v) ? 1 : 0;
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(blocked, 50000u);   // open-ish: a real share of obstacles ...
    EXPECT_LT(blocked, 400000u);  // ... but mostly free
}

GTEST_TEST(MovingAiMapWrite, TextRoundTripsAndIsInTheFormat) {
    GridGraph g(5, 2);
    g.setBlocked(g.id(1, 0));
    g.setBlocked(g.id(4, 1));
    const MovingAiMap m = MovingAiMap::fromGrid(g);
    EXPECT_EQ(m.text(), "type octile\nheight 2\nwidth 5\nmap\n.@...\n....@\n");
    const MovingAiMap back = MovingAiMap::parse(m.text(), "round-trip");
    EXPECT_TRUE(back.grid().blocked(back.grid().id(1, 0)));
    EXPECT_TRUE(back.grid().blocked(back.grid().id(4, 1)));
    EXPECT_FALSE(back.grid().blocked(back.grid().id(0, 0)));
}

GTEST_TEST(MovingAiMapWrite, RefusesWhatTheFormatCannotHold) {
    GridGraph g(3, 3);
    g.cutEdge(g.id(0, 0), g.id(1, 0));
    EXPECT_THROW(MovingAiMap::fromGrid(g), std::invalid_argument);
    EXPECT_THROW(MovingAiMap::fromGrid(GridGraph(2, 2), "two words"), std::invalid_argument);
    EXPECT_THROW(MovingAiMap::fromGrid(GridGraph(2, 2), ""), std::invalid_argument);
}

GTEST_TEST(MovingAiMapWrite, UnwritablePathNamesIt) {
    const std::string path = (scratch() / "no-such-dir" / "x.map").string();
    try {
        sensorplan::writeMovingAiMap(GridGraph(2, 2), path);
        FAIL() << "wrote into a missing folder";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

}  // namespace
