// Figs. 7-22, 7-23: the 2-link arm on its sheet graph among random discs (ch. 7.4.6), OSP vs P-DFS,
// find-goal and cover-goal, with one example exploration of each algorithm drawn on the sheets.
#include <optional>

#include "Comparison.h"
#include "ExperimentList.h"
#include "ProblemText.h"
#include "Trials.h"
#include "sensorplan/eval/ArmPicture.h"
#include "sensorplan/eval/DiscWorld.h"

namespace sensorplan::eval::detail {

namespace {

/// One random arm problem of trial @p trial: its discs, the problem and, for find-goal, the goal's
/// task cell and the draws rejected.
struct ArmProblem {
    std::vector<Disc> discs;
    Problem problem;
    std::optional<std::size_t> goalCell;
    std::size_t rejectedDraws = 0;
};

ArmProblem drawArmProblem(ProblemKind kind, const ArmWorldSpec& spec, const SheetGraph& graph, Rng& rng) {
    ArmProblem a;
    if (kind == ProblemKind::CoverGoal) {
        ArmCoverProblem p = randomArmCoverProblem(spec, graph, rng);
        a.discs = p.discs;
        a.problem = Problem::coverGoal(p.start, GoalSet::fromGroups(graph.taskGroups().groups()));
    } else {
        ArmFindProblem p = randomArmFindProblem(spec, graph, rng);
        a.discs = p.discs;
        a.goalCell = p.goalCell;
        a.problem = Problem::findGoal(p.start, GoalSet::fromGroups({graph.group(p.goalCell)}));
        a.rejectedDraws = p.rejectedDraws;
    }
    return a;
}

/// Complete coverage: every task cell with a reachable vertex has a vertex visited by both runs.
bool coverageIncomplete(const SheetGraph& graph, const SheetDiscSensor& sensor, VertexId start, const SearchResult& osp,
                        const SearchResult& pdfs) {
    const std::vector<char> reach = sensor.reachable(start);
    std::vector<char> need(graph.grid().cellCount(), 0), gotA(need), gotB(need);
    for (VertexId v = 0; v < graph.idBound(); ++v)
        if (reach[v]) need[graph.cell(v)] = 1;
    for (VertexId v : osp.trajectory) gotA[graph.cell(v)] = 1;
    for (VertexId v : pdfs.trajectory) gotB[graph.cell(v)] = 1;
    return need != gotA || need != gotB;
}

std::string armProblemsText(ProblemKind kind, const ArmWorldSpec& spec, const SheetGraph& graph) {
    return armText(spec, graph) +
           (kind == ProblemKind::CoverGoal
                ? ". Cover-goal: one goal group per task cell (all joint vertices of the cell); reaching any "
                  "vertex of a group retires it; the start's cell is covered from the outset; start uniform "
                  "among collision-free vertices; every problem kept"
                : ". Find-goal: start uniform among collision-free vertices, goal = a task cell (its group: all "
                  "joint vertices of the cell) uniform among cells with an IK solution; discs, start and goal "
                  "redrawn until some vertex of the group is reachable (unreachable problems excluded)");
}

/// Trial 0 of figure @p info solved by @p algorithm, drawn on the sheets (built when drawn).
FigurePicture examplePicture(const FigureInfo& info, ProblemKind kind, Algorithm algorithm, std::uint64_t seed) {
    return {"fig" + info.id + "-example-" + toString(algorithm), [=, &info](const std::string& path) {
                const ArmWorldSpec s;
                const PlanarArm arm = thesisArm(s);
                const SheetGraph g(thesisTaskGrid(s), arm);
                Rng rng = Rng::forTrial(seed, "arm-" + info.id, 0);
                const ArmProblem p = drawArmProblem(kind, s, g, rng);
                const DiscWorld world(arm, p.discs);
                viz::SheetPictureOptions options = discPictureOptions(world);
                options.goalCell = p.goalCell;
                SheetDiscSensor sensor(g, world, s.motionStep);
                SearchOptions so;
                so.logAttempts = true;
                const SearchResult res = runSearch(algorithm, g, sensor, p.problem, so);
                options.title = "Fig. " + info.id + " example (trial 0, seed " + std::to_string(seed) +
                                "): " + (algorithm == Algorithm::Osp ? "OSP" : "P-DFS");
                viz::drawSheetExploration(g, res, options, path);
            }};
}

}  // namespace

std::vector<FigureResult> armExperiment(const RunConfig& config, ProblemKind kind) {
    const auto t0 = Clock::now();
    const bool coverage = kind == ProblemKind::CoverGoal;
    const std::string id = coverage ? "7-23" : "7-22";
    const FigureInfo& info = *findFigure(id);
    const std::size_t n = trialsOf(info, config);
    const ArmWorldSpec spec;
    const PlanarArm arm = thesisArm(spec);
    const SheetGraph graph(thesisTaskGrid(spec), arm);
    const auto outcomes = runTrials<PairOutcome>(id, n, config, [&](std::size_t i) {
        Rng rng = Rng::forTrial(config.seed, "arm-" + id, i);
        const ArmProblem p = drawArmProblem(kind, spec, graph, rng);
        const DiscWorld world(arm, p.discs);
        SheetDiscSensor sensor(graph, world, spec.motionStep);
        const SearchResult osp = runSearch(Algorithm::Osp, graph, sensor, p.problem);
        const SearchResult pdfs = runSearch(Algorithm::Pdfs, graph, sensor, p.problem);
        PairOutcome o = pairOutcome(osp, pdfs);
        o.rejected = static_cast<double>(p.rejectedDraws);
        if (coverage) o.incomplete = coverageIncomplete(graph, sensor, p.problem.start, osp, pdfs);
        return o;
    });
    const Comparison c{id,
                       info.thesisValue(),
                       "OSP",
                       "P-DFS",
                       armProblemsText(kind, spec, graph),
                       Normalise::ByA,
                       coverage ? ExtraRow::IncompleteRuns : ExtraRow::DrawsRejected};
    FigureResult r{info, comparisonRows(c, outcomes), {}, 0};
    r.pictures.push_back(scatterPicture(info, c, outcomes, r.rows, config.seed));
    for (Algorithm a : {Algorithm::Osp, Algorithm::Pdfs})
        r.pictures.push_back(examplePicture(info, kind, a, config.seed));
    r.seconds = since(t0);
    return {r};
}

}  // namespace sensorplan::eval::detail
