#include "GridReport.h"

#include "ProofBound.h"
#include "RunJson.h"

#include <cstdio>
#include <limits>
#include <ostream>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::cli {

namespace {

/// Parses a decimal integer (optional '-') that fills all of @p s; false on anything else or overflow.
bool parseInt(const std::string& s, int& out) {
    std::size_t i = 0;
    const bool negative = !s.empty() && s[0] == '-';
    if (negative) i = 1;
    if (i == s.size()) return false;
    long long value = 0;
    for (; i < s.size(); ++i) {
        if (s[i] < '0' || s[i] > '9') return false;
        value = value * 10 + (s[i] - '0');
        if (value > std::numeric_limits<int>::max()) return false;
    }
    out = static_cast<int>(negative ? -value : value);
    return true;
}

nlohmann::ordered_json cellJson(const GridGraph& grid, VertexId v) {
    return nlohmann::ordered_json::array({grid.x(v), grid.y(v)});
}

}  // namespace

GridCell parseCell(const std::string& text, const std::string& option) {
    const std::string prefix = option + " \"" + quotedPrefix(text, 40) + "\": ";
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) throw InputError(prefix + "expected X,Y (column,row), e.g. 3,4");
    if (text.find(',', comma + 1) != std::string::npos)
        throw InputError(prefix + "expected exactly two numbers X,Y, got more");
    const std::string xs = text.substr(0, comma), ys = text.substr(comma + 1);
    GridCell c;
    if (!parseInt(xs, c.x)) throw InputError(prefix + "X \"" + quotedPrefix(xs, 40) + "\" is not an integer in range");
    if (!parseInt(ys, c.y)) throw InputError(prefix + "Y \"" + quotedPrefix(ys, 40) + "\" is not an integer in range");
    return c;
}

nlohmann::ordered_json toJson(const GridRunReport& report, const MovingAiMap& map, bool withArrays) {
    const GridGraph& grid = map.grid();
    const GridRunSpec& spec = report.spec;
    const SearchResult& r = report.result;
    const CellClosingResult& closing = report.cellClosing;
    const bool findGoal = isFindGoal(spec.algorithm);
    const bool cellClosing = spec.algorithm == GridAlgorithm::CellClosing;
    const bool dstarLite = spec.algorithm == GridAlgorithm::DStarLite;

    nlohmann::ordered_json j;
    j["algorithm"] = toString(spec.algorithm);
    j["map"] = map.name();
    j["width"] = grid.width();
    j["height"] = grid.height();
    j["start"] = nlohmann::ordered_json::array({spec.start.x, spec.start.y});
    j["goals"] = nlohmann::ordered_json::array();
    for (const GridCell& c : spec.goals) j["goals"].push_back(nlohmann::ordered_json::array({c.x, c.y}));
    j["problem"] = sensorplan::toString(problemKind(spec.algorithm));
    j["marking"] = cellClosing || dstarLite ? "none" : sensorplan::toString(spec.marking);
    if (cellClosing) {
        j["preference"] = sensorplan::toString(spec.preference);
        j["seed"] = spec.seed;
    }
    addOutcomeFields(j, r, findGoal);
    j["covered"] = r.covered;
    j["reachable"] = report.reachable;
    addMoveFields(j, r);
    if (dstarLite) j["expansions"] = r.expansions;  // only here, so the other algorithms' documents stay as they were
    j["plan_seconds"] = r.planSeconds;
    if (!findGoal) addCleaningFields(j, r);
    if (!findGoal && !cellClosing) {
        j["prove_unreachable"] = proveUnreachableText(spec.provingBudget);
        j["unproved_cells"] = report.unproved;
    }
    if (cellClosing) {
        j["closed_cells"] = closing.closedCells;
        j["unreachable_cells"] = closing.unreachableCells;
        j["unexplored_doors"] = closing.unexploredDoors;
        j["stop"] = sensorplan::toString(closing.stop);
    }
    nlohmann::ordered_json trajectory = withArrays ? nlohmann::ordered_json::array() : nlohmann::ordered_json();
    if (withArrays)
        for (VertexId v : r.trajectory) trajectory.push_back(cellJson(grid, v));
    j["trajectory"] = std::move(trajectory);
    if (spec.logMoves) {
        nlohmann::ordered_json attempts = withArrays ? nlohmann::ordered_json::array() : nlohmann::ordered_json();
        if (withArrays)
            for (const Attempt& a : r.attempts)
                attempts.push_back({{"from", cellJson(grid, a.from)}, {"to", cellJson(grid, a.to)}, {"ok", a.ok}});
        j["attempts"] = std::move(attempts);
    }
    return j;
}

namespace {

/// [x,y] as dump() writes cellJson(grid, v).
void writeCell(std::ostream& out, const GridGraph& grid, VertexId v) {
    out << '[' << grid.x(v) << ',' << grid.y(v) << ']';
}

}  // namespace

void writeJson(std::ostream& out, const GridRunReport& report, const MovingAiMap& map) {
    const GridGraph& grid = map.grid();
    const SearchResult& r = report.result;
    const nlohmann::ordered_json head = toJson(report, map, false);
    out << '{';
    bool first = true;
    for (auto it = head.begin(); it != head.end(); ++it) {
        out << (first ? "" : ",") << nlohmann::ordered_json(it.key()).dump() << ':';
        first = false;
        if (it.key() == "trajectory") {
            out << '[';
            for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
                if (i) out << ',';
                writeCell(out, grid, r.trajectory[i]);
            }
            out << ']';
        } else if (it.key() == "attempts") {
            out << '[';
            for (std::size_t i = 0; i < r.attempts.size(); ++i) {
                const Attempt& a = r.attempts[i];
                out << (i ? "," : "") << "{\"from\":";
                writeCell(out, grid, a.from);
                out << ",\"to\":";
                writeCell(out, grid, a.to);
                out << ",\"ok\":" << (a.ok ? "true" : "false") << '}';
            }
            out << ']';
        } else {
            out << it.value().dump();
        }
    }
    out << '}';
}

void printSummary(std::ostream& out, const GridRunReport& report, const MovingAiMap& map) {
    const GridGraph& grid = map.grid();
    const GridRunSpec& spec = report.spec;
    const SearchResult& r = report.result;
    const CellClosingResult& closing = report.cellClosing;
    const bool findGoal = isFindGoal(spec.algorithm);
    out << toString(spec.algorithm) << " on " << map.name() << " (" << grid.width() << " x " << grid.height()
        << "), start " << toString(spec.start);
    if (findGoal) {
        out << (spec.goals.size() == 1 ? ", goal " : ", goals ");
        for (std::size_t i = 0; i < spec.goals.size(); ++i) out << (i ? " " : "") << toString(spec.goals[i]);
    }
    out << '\n';
    std::string outcome;
    if (r.stopped)
        outcome = "stopped";
    else if (findGoal)
        outcome = r.reached ? "goal reached" : (r.unreachable ? "goal proved unreachable" : "goal not reached");
    else if (report.unproved > 0)
        outcome = "coverage finished, " + std::to_string(report.unproved) + " cells given up unproved";
    else
        outcome = "coverage finished";
    out << "  result        " << outcome << '\n';
    if (findGoal && r.reached && !r.trajectory.empty())
        out << "  reached at    " << grid.x(r.trajectory.back()) << "," << grid.y(r.trajectory.back()) << '\n';
    out << "  moves         " << r.moves << " (failed moves " << r.failedMoves << ")\n";
    if (spec.algorithm == GridAlgorithm::CellClosing)
        out << "  marks         none (cell closing; " << closing.closedCells << " cells closed, "
            << closing.unreachableCells << " found unreachable, unexplored doors " << closing.unexploredDoors
            << ", stop: " << sensorplan::toString(closing.stop) << ")\n";
    else if (spec.algorithm == GridAlgorithm::DStarLite)
        out << "  marks         " << r.marks << " (D* Lite: g and rhs values written)\n"
            << "  expansions    " << r.expansions << '\n';
    else
        out << "  marks         " << r.marks << " (" << sensorplan::toString(spec.marking) << " marking)\n";
    out << "  covered       " << r.covered << " cells of " << report.reachable
        << " reachable (reachable: BFS on the true map, unknown to the agent)\n";
    char seconds[64];
    std::snprintf(seconds, sizeof seconds, "%.6f", r.planSeconds);
    out << "  plan seconds  " << seconds << '\n';
    if (spec.logMoves) {
        out << "  attempts (" << r.attempts.size() << "):\n";
        for (const Attempt& a : r.attempts)
            out << "    " << grid.x(a.from) << "," << grid.y(a.from) << " -> " << grid.x(a.to) << "," << grid.y(a.to)
                << (a.ok ? "  ok" : "  failed") << '\n';
    }
}

}  // namespace sensorplan::cli
