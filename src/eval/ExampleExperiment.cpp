// Figs. 7-6 .. 7-9: single explorations where one algorithm clearly beats the other (ch. 7.4.1).
#include <algorithm>

#include "ExperimentList.h"
#include "ProblemText.h"
#include "Trials.h"
#include "sensorplan/viz/GridPicture.h"

namespace sensorplan::eval::detail {

namespace {

/// A problem of the "examples" stream: its index, if one met the criterion.
struct Found {
    std::size_t index = 0;
    bool found = false;
};

/// The first problems (in trial order, among at most @p limit) where P-DFS needs >= 30% (and >= 6)
/// more moves than OSP, and where OSP needs that many more than P-DFS.
struct Examples {
    Found ospWins, pdfsWins;
    std::size_t examined = 0;
};

Examples findExamples(const GridWorldSpec& spec, std::size_t limit, std::uint64_t seed) {
    Examples e;
    for (std::size_t i = 0; i < limit && !(e.ospWins.found && e.pdfsWins.found); ++i) {
        ++e.examined;
        Rng rng = Rng::forTrial(seed, "examples", i);
        const GridFindProblem p = randomFindProblem(spec, rng);
        const Problem problem = findGoalProblem(p.start, p.goal);
        const double osp = static_cast<double>(searchGrid(Algorithm::Osp, p.world.grid, problem).moves);
        const double pdfs = static_cast<double>(searchGrid(Algorithm::Pdfs, p.world.grid, problem).moves);
        if (!e.ospWins.found && pdfs >= std::max(osp * 1.3, osp + 6)) e.ospWins = {i, true};
        if (!e.pdfsWins.found && osp >= std::max(pdfs * 1.3, pdfs + 6)) e.pdfsWins = {i, true};
    }
    return e;
}

/// One of the four figures: what it shows.
struct ExampleRole {
    bool ospWins;         ///< the problem where OSP wins (7-6, 7-7), else where P-DFS wins
    Algorithm algorithm;  ///< whose run is drawn
    const char* role;
};

const ExampleRole kRoles[4] = {
    {true, Algorithm::Osp, "OSP, the efficient run"},
    {true, Algorithm::Pdfs, "P-DFS, the inefficient run on the same problem"},
    {false, Algorithm::Pdfs, "P-DFS, the efficient run"},
    {false, Algorithm::Osp, "OSP, the inefficient run on the same problem"},
};

/// The rows and the picture of one figure, the run of problem @p found.index.
void drawExample(FigureResult& r, const ExampleRole& k, const Found& found, const Examples& e,
                 const GridWorldSpec& spec, std::uint64_t seed) {
    const std::string& id = r.info.id;
    const std::string name = k.algorithm == Algorithm::Osp ? "OSP" : "P-DFS";
    Rng rng = Rng::forTrial(seed, "examples", found.index);
    const GridFindProblem p = randomFindProblem(spec, rng);
    SearchOptions logged;
    logged.logAttempts = true;  // the picture draws the failed attempts
    const SearchResult res = searchGrid(k.algorithm, p.world.grid, findGoalProblem(p.start, p.goal), logged);
    r.rows.push_back({id, name + " moves in the example (" + k.role + ")", "", double(res.moves), "moves", 1,
                      "example = problem " + std::to_string(found.index) + " of the stream, the first where " +
                          (k.ospWins ? "P-DFS needs >= 30% and >= 6 more moves than OSP"
                                     : "OSP needs >= 30% and >= 6 more moves than P-DFS") +
                          "; " + std::to_string(e.examined) + " problems examined; " + findText(spec) + "; " +
                          kMoveDefinition});
    r.rows.push_back({id, name + " failed attempts in the example", "", double(res.failedMoves), "attempts", 1,
                      "trial motions into an obstacle (each closed an edge)"});
    viz::GridPictureOptions options;
    options.goals = {p.goal};
    options.title = "Fig. " + id + ": " + k.role + " (problem " + std::to_string(found.index) + ", seed " +
                    std::to_string(seed) + ")";
    options.caption = name + ": " + std::to_string(res.moves) + " moves, " + std::to_string(res.failedMoves) +
                      " failed attempts" + (res.reached ? ", goal reached" : "");
    const GridGraph grid = p.world.grid;
    r.pictures.push_back({"fig" + id, [grid, res, options](const std::string& path) {
                              viz::drawGridExploration(grid, res, options, path);
                          }});
}

}  // namespace

std::vector<FigureResult> examplesExperiment(const RunConfig& config) {
    const auto t0 = Clock::now();
    const FigureInfo* infos[4] = {findFigure("7-6"), findFigure("7-7"), findFigure("7-8"), findFigure("7-9")};
    const GridWorldSpec spec = square(10);
    const Examples e = findExamples(spec, trialsOf(*infos[0], config), config.seed);
    std::vector<FigureResult> out;
    for (int k = 0; k < 4; ++k) {
        FigureResult r{*infos[k], {}, {}, 0};
        const Found& found = kRoles[k].ospWins ? e.ospWins : e.pdfsWins;
        if (found.found)
            drawExample(r, kRoles[k], found, e, spec, config.seed);
        else
            r.rows.push_back({infos[k]->id, "no example found", "", static_cast<double>(e.examined), "problems",
                              e.examined,
                              "no problem among those examined met the criterion (difference >= 30% and >= 6 moves)"});
        out.push_back(std::move(r));
    }
    for (FigureResult& r : out) r.seconds = since(t0) / 4;
    return out;
}

}  // namespace sensorplan::eval::detail
