#include "SceneRun.h"

#include "sensorplan/viz/SheetPicture.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "DataPath.h"
#include "sensorplan/Error.h"
#include "sensorplan/scene/ArmSensor.h"
#include "sensorplan/scene/SceneOracle.h"

namespace sensorplan::cli {

const char* toString(ScenePlanner planner) {
    switch (planner) {
        case ScenePlanner::Osp:
            return "OSP";
        case ScenePlanner::Pdfs:
            return "PDFS";
        case ScenePlanner::Dfs:
            return "DFS";
        case ScenePlanner::PdfsForget:
            return "PDFS-FORGET";
    }
    return "?";
}

const std::vector<ScenePlanner>& scenePlanners(ProblemKind kind) {
    static const std::vector<ScenePlanner> find = {ScenePlanner::Osp, ScenePlanner::Pdfs, ScenePlanner::Dfs};
    static const std::vector<ScenePlanner> cover = {ScenePlanner::Osp, ScenePlanner::Pdfs, ScenePlanner::PdfsForget};
    return kind == ProblemKind::FindGoal ? find : cover;
}

ScenePlanner parseScenePlanner(const std::string& name, ProblemKind kind) {
    std::string upper = name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::string names;
    for (ScenePlanner p : scenePlanners(kind)) {
        if (upper == toString(p)) return p;
        names += (names.empty() ? "" : ", ") + std::string(toString(p));
    }
    throw InputError("--planner \"" + name + "\": unknown planner for " +
                     (kind == ProblemKind::FindGoal ? "plan" : "cover") + "; accepted: " + names +
                     " (case does not matter)");
}

Algorithm toAlgorithm(ScenePlanner planner) {
    switch (planner) {
        case ScenePlanner::Osp:
            return Algorithm::Osp;
        case ScenePlanner::Pdfs:
            return Algorithm::Pdfs;
        case ScenePlanner::Dfs:
            return Algorithm::Dfs;
        case ScenePlanner::PdfsForget:
            return Algorithm::PdfsForget;
    }
    return Algorithm::Osp;
}

std::string resolveScenePath(const std::string& scene) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(scene, ec) || scene.find('/') != std::string::npos) return scene;
    // A bare name: try the bundled scenes, else report the path as given (Scene::load names it).
    try {
        const fs::path dir = dataDirectory();
        for (const fs::path& candidate : {dir / scene, dir / (scene + ".yaml")})
            if (fs::is_regular_file(candidate, ec)) return candidate.string();
    } catch (const InputError&) {
    }
    return scene;
}

SceneRunReport runScene(const Scene& scene, const SceneRunSpec& spec) {
    SceneRunReport report;
    report.spec = spec;
    Problem problem = spec.kind == ProblemKind::FindGoal ? scene.findGoalProblem() : scene.coverGoalProblem();
    SearchOptions options;
    options.marking = spec.marking;
    options.logAttempts = spec.logAttempts;
    ArmSensor sensor(scene);
    const CheckCounters before = scene.world().counters();
    const auto t0 = std::chrono::steady_clock::now();
    report.result = runSearch(toAlgorithm(spec.planner), scene.graph(), sensor, std::move(problem), options);
    report.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const CheckCounters after = scene.world().counters();
    report.stateChecks = after.stateChecks - before.stateChecks;
    report.motionChecks = sensor.motionChecks();

    std::vector<bool> seen(scene.taskGrid().cellCount(), false);
    for (VertexId v : report.result.trajectory)
        if (const std::optional<std::size_t> c = scene.cell(v); c && !seen[*c]) {
            seen[*c] = true;
            ++report.coveredCells;
        }
    if (spec.oracle) report.reachableCells = reachableCells(scene);
    return report;
}

nlohmann::ordered_json toJson(const SceneRunReport& report, const Scene& scene) {
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    const SearchResult& r = report.result;
    nlohmann::ordered_json j;
    j["scene"] = scene.path();
    j["name"] = scene.name();
    j["planner"] = toString(report.spec.planner);
    j["problem"] = find ? "find-goal" : "cover-goal";
    j["marking"] = toString(report.spec.marking);
    j["arm"] = toString(scene.armType());
    j["graph"] = toString(scene.graphType());
    j["vertices"] = scene.vertexCount();
    j["start_vertex"] = scene.startVertex();
    if (find)
        j["reached"] = r.reached;
    else
        j["reached"] = nullptr;
    j["unreachable"] = r.unreachable;
    j["stopped"] = r.stopped;
    j["goals_reached"] = r.goalsReached;
    j["moves"] = r.moves;
    j["failed_moves"] = r.failedMoves;
    j["marks"] = r.marks;
    j["state_checks"] = report.stateChecks;
    j["motion_checks"] = report.motionChecks;
    j["plan_seconds"] = r.planSeconds;
    j["wall_seconds"] = report.wallSeconds;
    j["visited_vertices"] = r.covered;
    if (!find) {
        j["covered_cells"] = report.coveredCells;
        if (report.reachableCells)
            j["reachable_cells"] = *report.reachableCells;
        else
            j["reachable_cells"] = nullptr;
        j["mapped_cells"] = scene.mappedCellCount();
    }
    nlohmann::ordered_json trajectory = nlohmann::ordered_json::array();
    for (VertexId v : r.trajectory) {
        const Eigen::VectorXd q = scene.configuration(v);
        trajectory.push_back(std::vector<double>(q.data(), q.data() + q.size()));
    }
    j["trajectory"] = std::move(trajectory);
    return j;
}

void printSummary(std::ostream& out, const SceneRunReport& report, const Scene& scene) {
    const bool find = report.spec.kind == ProblemKind::FindGoal;
    const SearchResult& r = report.result;
    out << "scene " << scene.name() << " (" << scene.path() << "): " << toString(scene.armType()) << " arm, "
        << scene.dof() << " joints, " << toString(scene.graphType()) << " graph of " << scene.vertexCount()
        << " vertices\n";
    out << toString(report.spec.planner) << ' ' << (find ? "find-goal" : "cover-goal") << ": ";
    if (find)
        out << (r.reached ? "goal reached" : r.unreachable ? "goal proved unreachable" : "stopped");
    else
        out << "covered " << report.coveredCells << " task cells"
            << (report.reachableCells ? " of " + std::to_string(*report.reachableCells) + " reachable (oracle)" : "")
            << (r.stopped ? ", stopped" : "");
    out << '\n';
    char line[256];
    std::snprintf(line, sizeof line,
                  "moves %llu, failed moves %llu, marks %llu, motion checks %llu, state checks %llu\n"
                  "plan %.6f s (computation), %.6f s with sensing\n",
                  static_cast<unsigned long long>(r.moves), static_cast<unsigned long long>(r.failedMoves),
                  static_cast<unsigned long long>(r.marks), static_cast<unsigned long long>(report.motionChecks),
                  static_cast<unsigned long long>(report.stateChecks), r.planSeconds, report.wallSeconds);
    out << line;
}

void drawScenePicture(const Scene& scene, const SceneRunReport& report, const std::string& path) {
    const SheetGraph* sheets = scene.sheetGraph();
    if (sheets == nullptr || sheets->arm().dof() != 2)
        throw InputError("--picture " + path + ": pictures are drawn for 2-link arms on sheet graphs only; " +
                         scene.path() + " is not one");
    viz::SheetPictureOptions o;
    o.title = scene.name() + ": " + toString(report.spec.planner) +
              (report.spec.kind == ProblemKind::CoverGoal ? " cover-goal" : " find-goal");
    if (report.spec.kind == ProblemKind::FindGoal && scene.hasGoal()) o.goalCell = scene.goal().cell;
    for (std::size_t i = 0; i < scene.world().obstacleCount(); ++i) {
        const fcl::AABBd& box = scene.world().obstacle(i).getAABB();
        o.footprints.emplace_back(Eigen::Vector2d(box.min_[0], box.min_[1]), Eigen::Vector2d(box.max_[0], box.max_[1]));
    }
    o.collides = [&scene](const Eigen::VectorXd& q) { return !scene.world().stateValid(q); };
    viz::drawSheetExploration(*sheets, report.result, o, path);
}

}  // namespace sensorplan::cli
