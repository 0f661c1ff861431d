#pragma once
/// @file The thesis's values as docs/RESULTS.md's summary table lists them ("| fig. | quantity |
/// thesis | measured ..."): an independent record for tests of the values the experiments carry, so
/// neither can drift from the other unnoticed. (Comparing a row's value with a literal copied from
/// the code that produced it proves nothing.)
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace sensorplan::testing {

/// Figure id -> the thesis cell of its first row in the summary table of docs/RESULTS.md; empty
/// when the file or the table is missing (the caller's assertions then say so).
inline std::map<std::string, std::string> thesisTable() {
    std::ifstream in(std::filesystem::path(SENSORPLAN_SOURCE_DIR) / "docs" / "RESULTS.md");
    std::map<std::string, std::string> table;
    bool inTable = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("| fig. | quantity | thesis |", 0) == 0) {
            inTable = true;
            continue;
        }
        if (!inTable) continue;
        if (line.empty() || line[0] != '|') break;  // the table ends
        std::vector<std::string> cells;
        std::istringstream row(line.substr(1));
        for (std::string cell; std::getline(row, cell, '|');) {
            const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
            cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
        }
        if (cells.size() < 3 || cells[0].empty() || cells[0][0] == '-') continue;  // the |---| line
        table.emplace(cells[0], cells[2]);                                         // first row wins
    }
    return table;
}

}  // namespace sensorplan::testing
