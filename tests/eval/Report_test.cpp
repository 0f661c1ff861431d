// Output of `sensorplan reproduce`: option parsing, CSV, the table, pictures into a directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/ScratchDir.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/eval/Report.h"

namespace sensorplan::eval {
namespace {

template <class F>
std::string inputError(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

/// Expects @p parse to refuse every text of @p bad, without a throw, giving @p reason.
template <class Parse>
void expectRefused(Parse parse, std::initializer_list<const char*> bad, const std::string& reason) {
    for (const char* text : bad) {
        const auto p = parse(text);
        EXPECT_FALSE(p.value.has_value()) << "'" << text << "'";
        EXPECT_EQ(p.reason, reason) << "'" << text << "'";
    }
}

// The reproduce command's numbers: values read whole, every other shape (signs, blanks, fractions,
// hex, words, out of range, overflow) refused with the reason the CLI puts after `OPTION "TEXT": `.
TEST(Report, ParseTrials) {
    EXPECT_EQ(parseTrials("1").value, 1u);
    EXPECT_EQ(parseTrials("750").value, 750u);
    EXPECT_EQ(parseTrials("1000000").value, 1000000u);
    EXPECT_TRUE(parseTrials("750").reason.empty());
    expectRefused(parseTrials,
                  {"0", "-1", "abc", "1e3", "", "12x", "1000001", " 5", "5 ", "+5", "0x10", "18446744073709551616",
                   "99999999999999999999999"},
                  "expected a whole number of trials from 1 to 1000000");
}

TEST(Report, ParseSeed) {
    EXPECT_EQ(parseSeed("0").value, 0u);
    EXPECT_EQ(parseSeed("1").value, 1u);
    EXPECT_EQ(parseSeed("18446744073709551615").value, UINT64_MAX);
    expectRefused(parseSeed, {"18446744073709551616", "99999999999999999999", "-3", "", "1.5", "seed", " 1"},
                  "expected an integer from 0 to 18446744073709551615");
}

TEST(Report, ParseThreads) {
    EXPECT_EQ(parseThreads("0").value, 0u);
    EXPECT_EQ(parseThreads("8").value, 8u);
    EXPECT_EQ(parseThreads("256").value, 256u);
    expectRefused(parseThreads, {"257", "1000", "4294967296", "-1", "", "two", "8 "},
                  "expected an integer from 0 (one per core) to 256");
}

std::vector<FigureResult> sample() {
    FigureResult r;
    r.info = {"7-11", "OSP vs P-DFS", 1000, "setup"};
    r.rows.push_back({"7-11", "moves, \"quoted\", with commas", "5.23%", 4.5, "%", 1000, "line one\nline two", 1.25,
                      RowRole::Headline});
    r.rows.push_back({"7-11", "mean OSP moves", "", 19.4, "moves", 1000, "plain"});
    r.seconds = 1.5;
    return {r};
}

TEST(Report, CsvQuotesFields) {
    std::ostringstream out;
    writeCsv(out, allRows(sample()));
    const std::string csv = out.str();
    EXPECT_EQ(csv.rfind("figure,quantity,thesis,measured,unit,trials,definition,standard_error,role\n", 0), 0u);
    EXPECT_NE(csv.find("7-11,\"moves, \"\"quoted\"\", with commas\",5.23%,4.5,%,1000,\"line one\nline "
                       "two\",1.25,headline\n"),
              std::string::npos)
        << csv;
    EXPECT_NE(csv.find("7-11,mean OSP moves,,19.4,moves,1000,plain,,detail\n"), std::string::npos) << csv;
}

TEST(Report, JsonHasEveryFieldAndNullForNoThesisValue) {
    std::ostringstream out;
    writeJson(out, allRows(sample()));
    const nlohmann::json rows = nlohmann::json::parse(out.str());
    ASSERT_TRUE(rows.is_array());
    ASSERT_EQ(rows.size(), allRows(sample()).size());
    bool sawNull = false, sawQuoted = false;
    for (const auto& r : rows) {
        for (const char* key :
             {"figure", "quantity", "thesis", "measured", "unit", "trials", "definition", "standard_error", "role"})
            EXPECT_TRUE(r.contains(key)) << key << " missing in " << r.dump();
        if (r["quantity"] == "mean OSP moves") {
            sawNull = true;
            EXPECT_TRUE(r["thesis"].is_null());
            EXPECT_DOUBLE_EQ(r["measured"].get<double>(), 19.4);
            EXPECT_TRUE(r["standard_error"].is_null());
            EXPECT_EQ(r["role"], "detail");
        }
        if (r["thesis"] == "5.23%") {
            sawQuoted = r["quantity"] == "moves, \"quoted\", with commas";
            EXPECT_DOUBLE_EQ(r["standard_error"].get<double>(), 1.25);
            EXPECT_EQ(r["role"], "headline");
        }
    }
    EXPECT_TRUE(sawNull);
    EXPECT_TRUE(sawQuoted);
}

TEST(Report, TableShowsThesisBesideMeasured) {
    std::ostringstream out;
    printTable(out, sample());
    const std::string t = out.str();
    EXPECT_NE(t.find("5.23%"), std::string::npos);
    EXPECT_NE(t.find("+4.50%"), std::string::npos);
    EXPECT_NE(t.find("1.25"), std::string::npos) << "the standard error beside the value: " << t;
    EXPECT_NE(t.find("headline"), std::string::npos) << t;
    EXPECT_NE(t.find("19.4 moves"), std::string::npos) << t;
    EXPECT_NE(t.find("d1: line one"), std::string::npos);
    EXPECT_NE(t.find("7-11 1.5 s"), std::string::npos);
}

TEST(Report, UnwritableTargetsNameThePath) {
    const testing::ScratchDir dir("report-test");
    const auto tmp = dir / "file";
    { std::ofstream(tmp) << "x"; }
    const std::string underFile = (tmp / "sub").string();
    EXPECT_NE(inputError([&] { writePictures(sample(), underFile); }).find(underFile), std::string::npos);
    EXPECT_NE(inputError([&] { saveCsv(underFile + "/rows.csv", allRows(sample())); }).find(underFile),
              std::string::npos);
}

}  // namespace
}  // namespace sensorplan::eval
