#include "sensorplan/eval/Report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>

#include <nlohmann/json.hpp>

#include "sensorplan/core/AtomicFile.h"
#include "sensorplan/core/Error.h"

namespace sensorplan::eval {

std::vector<ResultRow> allRows(const std::vector<FigureResult>& results) {
    std::vector<ResultRow> rows;
    for (const FigureResult& r : results) rows.insert(rows.end(), r.rows.begin(), r.rows.end());
    return rows;
}

namespace {

/// Each distinct definition gets a key d1, d2, ... in order of appearance.
struct Keyed {
    std::vector<std::string> keys;                                 // per row
    std::vector<std::pair<std::string, std::string>> definitions;  // (key, text) in order
};

Keyed keyDefinitions(const std::vector<ResultRow>& rows) {
    Keyed k;
    std::map<std::string, std::string> keyOf;
    for (const ResultRow& r : rows) {
        auto it = keyOf.find(r.definition);
        if (it == keyOf.end()) {
            it = keyOf.emplace(r.definition, "d" + std::to_string(keyOf.size() + 1)).first;
            k.definitions.emplace_back(it->second, r.definition);
        }
        k.keys.push_back(it->second);
    }
    return k;
}

std::string measuredWithUnit(const ResultRow& r) {
    std::string measured = formatMeasured(r);
    if (r.unit != "%" && r.unit != "x" && r.unit != "% of problems" && r.unit != "+/-%" && !r.unit.empty())
        measured += " " + r.unit;
    return measured;
}

void printTimes(std::ostream& out, const std::vector<FigureResult>& results) {
    out << "\nTime per figure (wall clock):";
    for (const FigureResult& r : results) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " %s %.1f s;", r.info.id.c_str(), r.seconds);
        out << buf;
    }
    out << '\n';
}

/// The role as the table shows it: the figure's own rows named, supporting rows left blank.
std::string roleText(RowRole role) {
    return role == RowRole::Detail ? "" : toString(role);
}

std::string markdownEscape(const std::string& s) {
    std::string e;
    for (char c : s) e += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
    return e;
}

}  // namespace

void printMarkdown(std::ostream& out, const std::vector<FigureResult>& results) {
    const std::vector<ResultRow> rows = allRows(results);
    const Keyed k = keyDefinitions(rows);
    out << "| figure | quantity | thesis | measured | s.e. | trials | role | def |\n"
           "|---|---|---|---:|---:|---:|---|---|\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const ResultRow& r = rows[i];
        const std::string se = formatStandardError(r);
        out << "| " << r.figure << " | " << markdownEscape(r.quantity) << " | "
            << (r.thesis.empty() ? "-" : markdownEscape(r.thesis)) << " | " << measuredWithUnit(r) << " | "
            << (se.empty() ? "" : se) << " | " << r.trials << " | " << roleText(r.role) << " | " << k.keys[i] << " |\n";
    }
    out << "\nDefinitions:\n\n";
    for (const auto& [key, text] : k.definitions) out << "- **" << key << "**: " << markdownEscape(text) << '\n';
    printTimes(out, results);
}

void printTable(std::ostream& out, const std::vector<FigureResult>& results) {
    const std::vector<ResultRow> rows = allRows(results);
    const Keyed k = keyDefinitions(rows);
    const std::vector<std::string> head{"figure", "quantity", "thesis", "measured", "s.e.", "trials", "role", "def"};
    std::vector<std::vector<std::string>> cells;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const ResultRow& r = rows[i];
        cells.push_back({r.figure, r.quantity, r.thesis.empty() ? "-" : r.thesis, measuredWithUnit(r),
                         formatStandardError(r), std::to_string(r.trials), roleText(r.role), k.keys[i]});
    }
    std::vector<std::size_t> width(head.size());
    for (std::size_t c = 0; c < head.size(); ++c) {
        width[c] = head[c].size();
        for (const auto& row : cells) width[c] = std::max(width[c], row[c].size());
    }
    const auto line = [&](const std::vector<std::string>& row) {
        std::string s;
        for (std::size_t c = 0; c < row.size(); ++c) {
            const bool right = c == 3 || c == 4 || c == 5;
            const std::string pad(width[c] - row[c].size(), ' ');
            s += right ? pad + row[c] : row[c] + (c + 1 < row.size() ? pad : "");
            if (c + 1 < row.size()) s += "  ";
        }
        out << s << '\n';
    };
    line(head);
    std::size_t total = 0;
    for (std::size_t w : width) total += w + 2;
    out << std::string(total - 2, '-') << '\n';
    std::string last;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (!last.empty() && cells[i][0] != last) out << '\n';
        last = cells[i][0];
        line(cells[i]);
    }
    out << "\nDefinitions:\n";
    for (const auto& [key, text] : k.definitions) out << "  " << key << ": " << text << '\n';
    printTimes(out, results);
}

namespace {
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}
}  // namespace

void writeJson(std::ostream& out, const std::vector<ResultRow>& rows) {
    nlohmann::json array = nlohmann::json::array();
    for (const ResultRow& r : rows)
        array.push_back(
            {{"figure", r.figure},
             {"quantity", r.quantity},
             {"thesis", r.thesis.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.thesis)},
             {"measured", r.measured},
             {"unit", r.unit},
             {"trials", r.trials},
             {"definition", r.definition},
             {"standard_error", r.standardError ? nlohmann::json(*r.standardError) : nlohmann::json(nullptr)},
             {"role", toString(r.role)}});
    out << array.dump(2) << '\n';
}

void writeCsv(std::ostream& out, const std::vector<ResultRow>& rows) {
    out << "figure,quantity,thesis,measured,unit,trials,definition,standard_error,role\n";
    for (const ResultRow& r : rows) {
        char measured[64], se[64] = "";
        std::snprintf(measured, sizeof measured, "%.10g", r.measured);
        if (r.standardError) std::snprintf(se, sizeof se, "%.10g", *r.standardError);
        out << csvField(r.figure) << ',' << csvField(r.quantity) << ',' << csvField(r.thesis) << ',' << measured << ','
            << csvField(r.unit) << ',' << r.trials << ',' << csvField(r.definition) << ',' << se << ','
            << toString(r.role) << '\n';
    }
}

void saveCsv(const std::string& path, const std::vector<ResultRow>& rows) {
    writeFileAtomically("--csv \"" + path + "\"", path, [&rows](std::ostream& out) { writeCsv(out, rows); });
}

std::vector<std::string> writePictures(const std::vector<FigureResult>& results, const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw InputError("--plots \"" + dir + "\": cannot create the directory" +
                         (ec ? " (" + ec.message() + ")" : ""));
    std::vector<std::string> written;
    for (const FigureResult& r : results)
        for (const FigurePicture& p : r.pictures)
            for (const char* ext : {".png", ".svg"}) {
                const std::string path = (std::filesystem::path(dir) / (p.name + ext)).string();
                try {
                    p.draw(path);
                } catch (const InputError& e) {
                    throw InputError("--plots \"" + dir + "\": " + e.what());
                }
                written.push_back(path);
            }
    return written;
}

Parsed<std::size_t> parseTrials(const std::string& text) {
    if (const auto v = decimalUnsigned(text, 1000000); v && *v >= 1)
        return Parsed<std::size_t>::read(static_cast<std::size_t>(*v));
    return Parsed<std::size_t>::refused("expected a whole number of trials from 1 to 1000000");
}

Parsed<std::uint64_t> parseSeed(const std::string& text) {
    if (const auto v = decimalUnsigned(text)) return Parsed<std::uint64_t>::read(*v);
    return Parsed<std::uint64_t>::refused("expected an integer from 0 to 18446744073709551615");
}

Parsed<unsigned> parseThreads(const std::string& text) {
    if (const auto v = decimalUnsigned(text, 256)) return Parsed<unsigned>::read(static_cast<unsigned>(*v));
    return Parsed<unsigned>::refused("expected an integer from 0 (one per core) to 256");
}

}  // namespace sensorplan::eval
