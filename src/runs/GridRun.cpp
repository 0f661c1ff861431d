#include "sensorplan/runs/GridRun.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "sensorplan/core/Error.h"
#include "sensorplan/search/Agents.h"
#include "sensorplan/search/DStarLite.h"
#include "sensorplan/search/Knowledge.h"
#include "sensorplan/search/Problem.h"
#include "sensorplan/search/Sensor.h"

namespace sensorplan {

namespace {

/// The grid algorithms: each but cell-closing is an agent (the one agent name table, toString(Algorithm))
/// on a find-goal or cover-goal problem, and is named after it ("osp", "cover-pdfs-forget").
struct GridAlgorithmInfo {
    GridAlgorithm algorithm;
    std::optional<Algorithm> agent;  ///< empty: cell-closing (ch. 3.3), which is no marking agent
    ProblemKind kind;
    const char* description;
};

const std::vector<GridAlgorithmInfo>& gridTable() {
    static const std::vector<GridAlgorithmInfo> table = {
        {GridAlgorithm::Osp, Algorithm::Osp, ProblemKind::FindGoal,
         "find-goal, optimistic shortest path (thesis ch. 5.4)"},
        {GridAlgorithm::Pdfs, Algorithm::Pdfs, ProblemKind::FindGoal, "find-goal, pruned depth-first search (ch. 5.5)"},
        {GridAlgorithm::Dfs, Algorithm::Dfs, ProblemKind::FindGoal,
         "find-goal, depth-first search without pruning (ch. 7.3 baseline)"},
        {GridAlgorithm::CoverOsp, Algorithm::Osp, ProblemKind::CoverGoal,
         "cover-goal: every cell a goal, OSP (ch. 7.4.5)"},
        {GridAlgorithm::CoverPdfs, Algorithm::Pdfs, ProblemKind::CoverGoal, "cover-goal, P-DFS"},
        {GridAlgorithm::CoverPdfsForget, Algorithm::PdfsForget, ProblemKind::CoverGoal,
         "cover-goal, P-DFS forgetting its tree at each goal (fig. 7-21)"},
        {GridAlgorithm::CellClosing, std::nullopt, ProblemKind::CoverGoal,
         "cell-closing coverage with unexplored-door counter (ch. 3.3)"},
        {GridAlgorithm::DStarLite, Algorithm::DStarLite, ProblemKind::FindGoal,
         "find-goal, D* Lite (Koenig & Likhachev 2002), the baseline of OSP"},
    };
    return table;
}

const GridAlgorithmInfo& info(GridAlgorithm algorithm) {
    for (const GridAlgorithmInfo& i : gridTable())
        if (i.algorithm == algorithm) return i;
    throw std::logic_error("GridRun: an algorithm missing from its table");
}

/// The index in @p trajectory of its last cell visited for the first time: the moves of the
/// coverage's cleaning (every cell is a goal), as the agents count SearchResult::cleaningMoves.
std::uint64_t lastFirstVisit(const GridGraph& grid, const std::vector<VertexId>& trajectory) {
    std::vector<char> visited(static_cast<std::size_t>(grid.idBound()), 0);
    std::uint64_t last = 0;
    for (std::size_t k = 0; k < trajectory.size(); ++k)
        if (!visited[trajectory[k]]) {
            visited[trajectory[k]] = 1;
            last = k;
        }
    return last;
}

}  // namespace

const std::vector<GridAlgorithm>& gridAlgorithms() {
    static const std::vector<GridAlgorithm> all = [] {
        std::vector<GridAlgorithm> v;
        for (const GridAlgorithmInfo& i : gridTable()) v.push_back(i.algorithm);
        return v;
    }();
    return all;
}

const char* toString(GridAlgorithm algorithm) {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const GridAlgorithmInfo& i : gridTable())
            v.push_back(!i.agent
                            ? std::string("cell-closing")
                            : (i.kind == ProblemKind::CoverGoal ? "cover-" : "") + std::string(toString(*i.agent)));
        return v;
    }();
    const auto& table = gridTable();
    for (std::size_t k = 0; k < table.size(); ++k)
        if (table[k].algorithm == algorithm) return names[k].c_str();
    return "?";
}

const char* describe(GridAlgorithm algorithm) {
    return info(algorithm).description;
}

bool isFindGoal(GridAlgorithm algorithm) {
    return info(algorithm).kind == ProblemKind::FindGoal;
}

ProblemKind problemKind(GridAlgorithm algorithm) {
    return info(algorithm).kind;
}

std::optional<GridAlgorithm> gridAlgorithmNamed(const std::string& name) {
    for (GridAlgorithm a : gridAlgorithms())
        if (name == toString(a)) return a;
    return std::nullopt;
}

std::string gridAlgorithmNames() {
    std::string names;
    for (GridAlgorithm a : gridAlgorithms()) names += (names.empty() ? "" : ", ") + std::string(toString(a));
    return names;
}

std::string toString(const GridCell& cell) {
    return std::to_string(cell.x) + "," + std::to_string(cell.y);
}

void validate(const GridRunSpec& spec, const MovingAiMap& map) {
    const GridGraph& grid = map.grid();
    auto check = [&](const GridCell& c, const char* option) {
        if (!grid.inside(c.x, c.y))
            throw InputError(std::string(option) + " " + toString(c) + " is outside the map " + map.name() + " (" +
                             std::to_string(grid.width()) + " x " + std::to_string(grid.height()) + ": x 0.." +
                             std::to_string(grid.width() - 1) + ", y 0.." + std::to_string(grid.height() - 1) + ")");
        if (grid.blocked(grid.id(c.x, c.y)))
            throw InputError(std::string(option) + " " + toString(c) + " is on a blocked cell '" +
                             std::string(1, map.cell(c.x, c.y)) + "' of the map " + map.name());
    };
    check(spec.start, "--start");
    if (isFindGoal(spec.algorithm) && spec.goals.empty())
        throw InputError(std::string("--algorithm ") + toString(spec.algorithm) +
                         " is a find-goal algorithm and needs at least one --goal X,Y");
    if (spec.provingBudget && (isFindGoal(spec.algorithm) || !info(spec.algorithm).agent))
        throw InputError(std::string("--prove-unreachable: only cover-osp, cover-pdfs and cover-pdfs-forget take a "
                                     "bound on proving, not ") +
                         toString(spec.algorithm));
    if (!isFindGoal(spec.algorithm) && !spec.goals.empty())
        throw InputError("--goal " + toString(spec.goals.front()) + ": --algorithm " + toString(spec.algorithm) +
                         " covers the map and takes no --goal");
    for (std::size_t i = 0; i < spec.goals.size(); ++i) {
        check(spec.goals[i], "--goal");
        for (std::size_t j = 0; j < i; ++j)
            if (spec.goals[j] == spec.goals[i])
                throw InputError("--goal " + toString(spec.goals[i]) + " is given more than once");
    }
}

GridRunReport runGrid(const MovingAiMap& map, const GridRunSpec& spec) {
    validate(spec, map);
    const GridGraph& grid = map.grid();
    const VertexId start = grid.id(spec.start.x, spec.start.y);
    GridSensor sensor(grid);
    SearchOptions options;
    options.marking = spec.marking;
    options.logAttempts = spec.logMoves;
    options.provingBudget = spec.provingBudget;
    options.progress = spec.progress;
    std::function<bool()> stop;
    if (spec.timeLimit > 0) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(spec.timeLimit);
        stop = [deadline] { return std::chrono::steady_clock::now() >= deadline; };
    }
    options.shouldStop = stop;

    GridRunReport report;
    report.spec = spec;
    SearchResult& base = report.result;
    auto findGoal = [&]() {
        GoalSet goals;
        for (const GridCell& c : spec.goals) goals.addGoal(grid.id(c.x, c.y));
        return Problem::findGoal(start, std::move(goals));
    };
    const GridAlgorithmInfo& algorithm = info(spec.algorithm);
    if (algorithm.agent) {
        base =
            runSearch(*algorithm.agent, grid, sensor,
                      algorithm.kind == ProblemKind::FindGoal ? findGoal() : Problem::coverGoal(grid, start), options);
    } else {
        CellClosingOptions cc;
        cc.preference = spec.preference;
        cc.seed = spec.seed;
        cc.logAttempts = spec.logMoves;
        cc.shouldStop = stop;
        cc.progress = spec.progress;
        report.cellClosing = runCellClosing(grid, sensor, start, cc);
        static_cast<RunRecord&>(report.result) = std::move(report.cellClosing);
        base.cleaningMoves = lastFirstVisit(grid, base.trajectory);
    }
    const std::vector<char> reachable = grid.reachableFrom(start);
    report.reachable = static_cast<std::uint64_t>(std::count(reachable.begin(), reachable.end(), 1));
    if (!base.givenUp.empty()) {
        std::vector<char> visited(static_cast<std::size_t>(grid.idBound()), 0);
        for (VertexId v : base.trajectory) visited[v] = 1;
        for (VertexId v : base.givenUp) report.unproved += visited[v] ? 0 : 1;
    }
    return report;
}

GridMarkFrames marksByFrame(const MovingAiMap& map, const GridRunReport& report, std::uint64_t maxCellFrames) {
    GridMarkFrames out;
    const GridAlgorithm algorithm = report.spec.algorithm;
    if (algorithm == GridAlgorithm::Dfs || algorithm == GridAlgorithm::CellClosing) {
        out.unavailable = std::string(toString(algorithm)) + " keeps no marks";
        return out;
    }
    const SearchResult& r = report.result;
    if (r.trajectory.empty() || r.attempts.size() + 1 < r.trajectory.size()) {
        out.unavailable = "the run's attempts were not logged";
        return out;
    }
    const GridGraph& grid = map.grid();
    const std::uint64_t cells = grid.idBound();
    if (cells * r.trajectory.size() > maxCellFrames) {
        out.unavailable = "too large a run to record marks per frame (" + std::to_string(r.trajectory.size()) +
                          " frames of " + std::to_string(cells) + " cells)";
        return out;
    }
    const bool pdfs = algorithm == GridAlgorithm::Pdfs || algorithm == GridAlgorithm::CoverPdfs ||
                      algorithm == GridAlgorithm::CoverPdfsForget;
    const bool cover = !isFindGoal(algorithm);
    const MarkPolicy policy = pdfs ? MarkPolicy::UnvisitedOnly : MarkPolicy::AllVertices;
    const VertexId start = r.trajectory.front();
    GoalSet goals;
    if (cover) {
        goals = Problem::coverGoal(grid, start).goals;
    } else {
        for (const GridCell& c : report.spec.goals) goals.addGoal(grid.id(c.x, c.y));
    }
    Knowledge knowledge(grid);
    knowledge.visit(start);
    if (pdfs) knowledge.resetTree(start);

    std::vector<Mark> previous(static_cast<std::size_t>(cells), kUnmarked);
    std::uint64_t kept = 0;
    std::size_t next = 0;  // the next attempt to replay
    for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
        // The attempts that failed on this frame, then the marks the agent chose by.
        for (; next < r.attempts.size() && !r.attempts[next].ok; ++next)
            knowledge.setEdge(r.attempts[next].from, r.attempts[next].to, EdgeStatus::Closed);
        const VertexMap<Mark> marks = referenceMarks(knowledge, goals, policy);
        std::vector<std::pair<VertexId, Mark>> changed;
        for (VertexId v = 0; v < cells; ++v) {
            const Mark m = marks.get(v);
            if (m != previous[v]) changed.emplace_back(v, m);
            previous[v] = m;
        }
        kept += changed.size();
        if (kept > maxCellFrames) {
            out.frames.clear();
            out.unavailable = "too many mark changes to record (more than " + std::to_string(maxCellFrames) + ")";
            return out;
        }
        out.frames.push_back(std::move(changed));
        if (k + 1 == r.trajectory.size()) break;
        // The move to the next trajectory entry.
        if (next >= r.attempts.size() || r.attempts[next].from != r.trajectory[k] ||
            r.attempts[next].to != r.trajectory[k + 1])
            throw std::logic_error("marksByFrame: the logged attempts do not make the trajectory at entry " +
                                   std::to_string(k + 1));
        const VertexId from = r.trajectory[k], to = r.trajectory[k + 1];
        ++next;
        knowledge.setEdge(from, to, EdgeStatus::Open);
        knowledge.visit(to);
        const bool goal = goals.isGoal(to);
        if (pdfs && !knowledge.inTree(to)) knowledge.treeEnter(to, from);
        if (cover) goals.retire(to);
        if (goal && algorithm == GridAlgorithm::CoverPdfsForget) knowledge.resetTree(to);
    }
    return out;
}

}  // namespace sensorplan
