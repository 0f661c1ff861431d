#include "GridRun.h"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <limits>
#include <ostream>

#include "sensorplan/core/Error.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan::cli {

const std::vector<GridAlgorithm>& gridAlgorithms() {
    static const std::vector<GridAlgorithm> all = {
        GridAlgorithm::Osp,         GridAlgorithm::Pdfs,      GridAlgorithm::Dfs,
        GridAlgorithm::CoverOsp,    GridAlgorithm::CoverPdfs, GridAlgorithm::CoverPdfsForget,
        GridAlgorithm::CellClosing,
    };
    return all;
}

const char* toString(GridAlgorithm algorithm) {
    switch (algorithm) {
        case GridAlgorithm::Osp:
            return "osp";
        case GridAlgorithm::Pdfs:
            return "pdfs";
        case GridAlgorithm::Dfs:
            return "dfs";
        case GridAlgorithm::CoverOsp:
            return "cover-osp";
        case GridAlgorithm::CoverPdfs:
            return "cover-pdfs";
        case GridAlgorithm::CoverPdfsForget:
            return "cover-pdfs-forget";
        case GridAlgorithm::CellClosing:
            return "cell-closing";
    }
    return "?";
}

const char* describe(GridAlgorithm algorithm) {
    switch (algorithm) {
        case GridAlgorithm::Osp:
            return "find-goal, optimistic shortest path (thesis ch. 5.4)";
        case GridAlgorithm::Pdfs:
            return "find-goal, pruned depth-first search (ch. 5.5)";
        case GridAlgorithm::Dfs:
            return "find-goal, depth-first search without pruning (ch. 7.3 baseline)";
        case GridAlgorithm::CoverOsp:
            return "cover-goal: every cell a goal, OSP (ch. 7.4.5)";
        case GridAlgorithm::CoverPdfs:
            return "cover-goal, P-DFS";
        case GridAlgorithm::CoverPdfsForget:
            return "cover-goal, P-DFS forgetting its tree at each goal (fig. 7-21)";
        case GridAlgorithm::CellClosing:
            return "cell-closing coverage with unexplored-door counter (ch. 3.3)";
    }
    return "?";
}

bool isFindGoal(GridAlgorithm algorithm) {
    return algorithm == GridAlgorithm::Osp || algorithm == GridAlgorithm::Pdfs || algorithm == GridAlgorithm::Dfs;
}

GridAlgorithm parseGridAlgorithm(const std::string& name) {
    std::string names;
    for (GridAlgorithm a : gridAlgorithms()) {
        if (name == toString(a)) return a;
        names += names.empty() ? "" : ", ";
        names += toString(a);
    }
    throw InputError("--algorithm \"" + name + "\": unknown algorithm; expected one of " + names);
}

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

std::string cellText(const Cell& c) {
    return std::to_string(c.x) + "," + std::to_string(c.y);
}

nlohmann::ordered_json cellJson(const GridGraph& grid, VertexId v) {
    return nlohmann::ordered_json::array({grid.x(v), grid.y(v)});
}

}  // namespace

Cell parseCell(const std::string& text, const std::string& option) {
    const std::string prefix = option + " \"" + text + "\": ";
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) throw InputError(prefix + "expected X,Y (column,row), e.g. 3,4");
    if (text.find(',', comma + 1) != std::string::npos)
        throw InputError(prefix + "expected exactly two numbers X,Y, got more");
    const std::string xs = text.substr(0, comma), ys = text.substr(comma + 1);
    Cell c;
    if (!parseInt(xs, c.x)) throw InputError(prefix + "X \"" + xs + "\" is not an integer in range");
    if (!parseInt(ys, c.y)) throw InputError(prefix + "Y \"" + ys + "\" is not an integer in range");
    return c;
}

void validate(const GridRunSpec& spec, const MovingAiMap& map) {
    const GridGraph& grid = map.grid();
    auto check = [&](const Cell& c, const char* option) {
        if (!grid.inside(c.x, c.y))
            throw InputError(std::string(option) + " " + cellText(c) + " is outside the map " + map.name() + " (" +
                             std::to_string(grid.width()) + " x " + std::to_string(grid.height()) + ": x 0.." +
                             std::to_string(grid.width() - 1) + ", y 0.." + std::to_string(grid.height() - 1) + ")");
        if (grid.blocked(grid.id(c.x, c.y)))
            throw InputError(std::string(option) + " " + cellText(c) + " is on a blocked cell '" +
                             std::string(1, map.cell(c.x, c.y)) + "' of the map " + map.name());
    };
    check(spec.start, "--start");
    if (isFindGoal(spec.algorithm) && spec.goals.empty())
        throw InputError(std::string("--algorithm ") + toString(spec.algorithm) +
                         " is a find-goal algorithm and needs at least one --goal X,Y");
    if (!isFindGoal(spec.algorithm) && !spec.goals.empty())
        throw InputError("--goal " + cellText(spec.goals.front()) + ": --algorithm " + toString(spec.algorithm) +
                         " covers the map and takes no --goal");
    for (std::size_t i = 0; i < spec.goals.size(); ++i) {
        check(spec.goals[i], "--goal");
        for (std::size_t j = 0; j < i; ++j)
            if (spec.goals[j] == spec.goals[i])
                throw InputError("--goal " + cellText(spec.goals[i]) + " is given more than once");
    }
}

std::uint64_t reachableCells(const GridGraph& grid, VertexId start) {
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(grid.idBound()), 0);
    std::vector<VertexId> queue{start}, nbrs;
    seen[static_cast<std::size_t>(start)] = 1;
    for (std::size_t head = 0; head < queue.size(); ++head) {
        grid.trueNeighbors(queue[head], nbrs);
        for (VertexId w : nbrs)
            if (!seen[static_cast<std::size_t>(w)]) {
                seen[static_cast<std::size_t>(w)] = 1;
                queue.push_back(w);
            }
    }
    return queue.size();
}

GridRunReport runGrid(const MovingAiMap& map, const GridRunSpec& spec) {
    validate(spec, map);
    const GridGraph& grid = map.grid();
    const VertexId start = grid.id(spec.start.x, spec.start.y);
    GridSensor sensor(grid);
    SearchOptions options;
    options.marking = spec.marking;
    options.logAttempts = spec.logMoves;

    GridRunReport report;
    report.spec = spec;
    SearchResult& base = report.result;
    auto findGoal = [&]() {
        GoalSet goals;
        for (const Cell& c : spec.goals) goals.addGoal(grid.id(c.x, c.y));
        return Problem::findGoal(start, std::move(goals));
    };
    switch (spec.algorithm) {
        case GridAlgorithm::Osp:
            base = runOsp(grid, sensor, findGoal(), options);
            break;
        case GridAlgorithm::Pdfs:
            base = runPdfs(grid, sensor, findGoal(), options);
            break;
        case GridAlgorithm::Dfs:
            base = runDfs(grid, sensor, findGoal(), options);
            break;
        case GridAlgorithm::CoverOsp:
            base = runOsp(grid, sensor, Problem::coverGoal(grid, start), options);
            break;
        case GridAlgorithm::CoverPdfs:
            base = runPdfs(grid, sensor, Problem::coverGoal(grid, start), options);
            break;
        case GridAlgorithm::CoverPdfsForget:
            base = runSearch(Algorithm::PdfsForget, grid, sensor, Problem::coverGoal(grid, start), options);
            break;
        case GridAlgorithm::CellClosing: {
            CellClosingOptions cc;
            cc.preference = spec.preference;
            cc.seed = spec.seed;
            cc.logAttempts = spec.logMoves;
            report.cellClosing = runCellClosing(grid, sensor, start, cc);
            static_cast<RunRecord&>(report.result) = std::move(report.cellClosing);
            break;
        }
    }
    report.reachable = reachableCells(grid, start);
    return report;
}

nlohmann::ordered_json toJson(const GridRunReport& report, const MovingAiMap& map) {
    const GridGraph& grid = map.grid();
    const GridRunSpec& spec = report.spec;
    const SearchResult& r = report.result;
    const CellClosingResult& closing = report.cellClosing;
    const bool findGoal = isFindGoal(spec.algorithm);
    const bool cellClosing = spec.algorithm == GridAlgorithm::CellClosing;

    nlohmann::ordered_json j;
    j["algorithm"] = toString(spec.algorithm);
    j["map"] = map.name();
    j["width"] = grid.width();
    j["height"] = grid.height();
    j["start"] = nlohmann::ordered_json::array({spec.start.x, spec.start.y});
    j["goals"] = nlohmann::ordered_json::array();
    for (const Cell& c : spec.goals) j["goals"].push_back(nlohmann::ordered_json::array({c.x, c.y}));
    j["problem"] = findGoal ? "find-goal" : "cover-goal";
    j["marking"] = cellClosing ? "none" : sensorplan::toString(spec.marking);
    if (cellClosing) {
        j["preference"] = sensorplan::toString(spec.preference);
        j["seed"] = spec.seed;
    }
    j["reached"] = findGoal ? nlohmann::ordered_json(r.reached) : nlohmann::ordered_json(nullptr);
    j["unreachable"] = r.unreachable;
    j["stopped"] = r.stopped;
    j["goals_reached"] = r.goalsReached;
    j["covered"] = r.covered;
    j["reachable"] = report.reachable;
    j["moves"] = r.moves;
    j["failed_moves"] = r.failedMoves;
    j["marks"] = r.marks;
    j["plan_seconds"] = r.planSeconds;
    if (cellClosing) {
        j["closed_cells"] = closing.closedCells;
        j["unreachable_cells"] = closing.unreachableCells;
        j["unexplored_doors"] = closing.unexploredDoors;
        j["stop"] = sensorplan::toString(closing.stop);
    }
    nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
    for (VertexId v : r.trajectory) trajectory.push_back(cellJson(grid, v));
    j["trajectory"] = std::move(trajectory);
    if (spec.logMoves) {
        nlohmann::ordered_json attempts = nlohmann::ordered_json::array();
        for (const Attempt& a : r.attempts)
            attempts.push_back({{"from", cellJson(grid, a.from)}, {"to", cellJson(grid, a.to)}, {"ok", a.ok}});
        j["attempts"] = std::move(attempts);
    }
    return j;
}

void printSummary(std::ostream& out, const GridRunReport& report, const MovingAiMap& map) {
    const GridGraph& grid = map.grid();
    const GridRunSpec& spec = report.spec;
    const SearchResult& r = report.result;
    const CellClosingResult& closing = report.cellClosing;
    const bool findGoal = isFindGoal(spec.algorithm);
    out << toString(spec.algorithm) << " on " << map.name() << " (" << grid.width() << " x " << grid.height()
        << "), start " << cellText(spec.start);
    if (findGoal) {
        out << (spec.goals.size() == 1 ? ", goal " : ", goals ");
        for (std::size_t i = 0; i < spec.goals.size(); ++i) out << (i ? " " : "") << cellText(spec.goals[i]);
    }
    out << '\n';
    std::string outcome;
    if (r.stopped)
        outcome = "stopped";
    else if (findGoal)
        outcome = r.reached ? "goal reached" : (r.unreachable ? "goal proved unreachable" : "goal not reached");
    else
        outcome = "coverage finished";
    out << "  result        " << outcome << '\n';
    if (findGoal && r.reached && !r.trajectory.empty())
        out << "  reached at    " << grid.x(r.trajectory.back()) << "," << grid.y(r.trajectory.back()) << '\n';
    out << "  moves         " << r.moves << " (failed moves " << r.failedMoves << ")\n";
    if (spec.algorithm == GridAlgorithm::CellClosing)
        out << "  marks         none (cell closing; " << closing.closedCells << " cells closed, " << closing.unreachableCells
            << " found unreachable, unexplored doors " << closing.unexploredDoors
            << ", stop: " << sensorplan::toString(closing.stop) << ")\n";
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
