// Marks and seconds, from-scratch marking against ch. 6 incremental repair, for OSP and P-DFS on
// random grids of 100 ... 3600 vertices (thesis fig. 7-1). Each benchmark solves the same fixed set
// of problems per iteration; counters give marks and moves per problem. After the runs a table
// sets scratch and incremental side by side as ratios.
//
//   build/bin/marking_bench [--problems=N] [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "sensorplan/graph/GridGraph.h"
#include "sensorplan/search/Agents.h"

namespace {

using namespace sensorplan;

int gProblems = 100;

struct GridProblem {
    GridGraph grid;
    VertexId start, goal;
};

/// Random problems like ch. 7: blocked cells (10%) and cut edges at a density drawn from [0, 0.3],
/// random start and goal on free cells (the goal may be unreachable).
const std::vector<GridProblem>& problems(int side) {
    static std::map<int, std::vector<GridProblem>> cache;
    auto& list = cache[side];
    if (!list.empty()) return list;
    std::mt19937_64 rng(1000 + side);
    std::uniform_real_distribution<double> density(0.0, 0.3);
    std::bernoulli_distribution blocked(0.1);
    while (static_cast<int>(list.size()) < gProblems) {
        GridGraph g(side, side);
        for (VertexId v = 0; v < g.idBound(); ++v)
            if (blocked(rng)) g.setBlocked(v);
        std::bernoulli_distribution cut(density(rng));
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x) {
                if (x + 1 < side && cut(rng)) g.cutEdge(g.id(x, y), g.id(x + 1, y));
                if (y + 1 < side && cut(rng)) g.cutEdge(g.id(x, y), g.id(x, y + 1));
            }
        std::uniform_int_distribution<VertexId> pick(0, g.idBound() - 1);
        VertexId s = pick(rng), t = pick(rng);
        if (g.blocked(s) || g.blocked(t) || s == t) continue;
        list.push_back({std::move(g), s, t});
    }
    return list;
}

struct Totals {
    double marks = 0, moves = 0, seconds = 0;
};
std::map<std::tuple<int, int, int>, Totals> gTotals;  // (algorithm, side, marking)

void BM_Marking(benchmark::State& state) {
    const auto alg = static_cast<Algorithm>(state.range(0));
    const int side = static_cast<int>(state.range(1));
    const auto marking = static_cast<MarkingKind>(state.range(2));
    const auto& list = problems(side);
    Totals t;
    std::int64_t iterations = 0;
    for (auto _ : state) {
        for (const auto& p : list) {
            GridSensor sensor(p.grid);
            GoalSet goals;
            goals.addGoal(p.goal);
            SearchOptions o;
            o.marking = marking;
            const auto r = runSearch(alg, p.grid, sensor, Problem::findGoal(p.start, goals), o);
            t.marks += static_cast<double>(r.marks);
            t.moves += static_cast<double>(r.moves);
            t.seconds += r.planSeconds;
            benchmark::DoNotOptimize(r.trajectory.back());
        }
        ++iterations;
    }
    const double n = static_cast<double>(iterations) * static_cast<double>(list.size());
    state.counters["marks"] = t.marks / n;
    state.counters["moves"] = t.moves / n;
    state.counters["us_per_problem"] = 1e6 * t.seconds / n;
    gTotals[{static_cast<int>(alg), side, static_cast<int>(marking)}] = {t.marks / n, t.moves / n, t.seconds / n};
}

void registerAll() {
    for (auto alg : {Algorithm::Osp, Algorithm::Pdfs})
        for (int side : {10, 20, 30, 40, 60})
            for (auto marking : {MarkingKind::Scratch, MarkingKind::Incremental})
                benchmark::RegisterBenchmark((std::string("marking/") + toString(alg) + "/" +
                                              std::to_string(side * side) + "/" + toString(marking))
                                                 .c_str(),
                                             BM_Marking)
                    ->Args({static_cast<int>(alg), side, static_cast<int>(marking)})
                    ->Unit(benchmark::kMillisecond)
                    ->MinTime(0.2);
}

void printTable() {
    std::printf("\n%-6s %8s %14s %14s %8s %12s %12s %8s\n", "algo", "vertices", "scratch marks", "incr. marks", "ratio",
                "scratch us", "incr. us", "ratio");
    for (auto alg : {Algorithm::Osp, Algorithm::Pdfs})
        for (int side : {10, 20, 30, 40, 60}) {
            auto s = gTotals.find({static_cast<int>(alg), side, static_cast<int>(MarkingKind::Scratch)});
            auto i = gTotals.find({static_cast<int>(alg), side, static_cast<int>(MarkingKind::Incremental)});
            if (s == gTotals.end() || i == gTotals.end()) continue;
            std::printf("%-6s %8d %14.0f %14.0f %8.1f %12.1f %12.1f %8.1f\n", toString(alg), side * side,
                        s->second.marks, i->second.marks, s->second.marks / i->second.marks, 1e6 * s->second.seconds,
                        1e6 * i->second.seconds, s->second.seconds / i->second.seconds);
        }
    std::printf("(%d problems per size; marks and microseconds are per problem; ratio = scratch / incremental)\n",
                gProblems);
}

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--problems=", 11) == 0) gProblems = std::max(1, std::atoi(argv[i] + 11));
    benchmark::Initialize(&argc, argv);
    registerAll();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    printTable();
    return 0;
}
