#include "Viewer.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

#include "Output.h"
#include "TaskSpace.h"
#include "Viewer3d.h"
#include "ViewerPage.h"
#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/collision/CrossSection.h"
#include "sensorplan/core/Error.h"

namespace sensorplan::cli {
namespace {

using nlohmann::ordered_json;

// Cells x frames of a grid run whose marks the page gets (~4 M: a 64 x 64 map over 1000 frames).
constexpr std::uint64_t kMarkCellFrames = std::uint64_t{1} << 22;

/// Metres to 0.01 mm: the page needs no more, and the file stays small.
double rounded(double v) {
    return std::round(v * 1e5) / 1e5;
}

void append(ordered_json& flat, const Eigen::Vector2d& p) {
    flat.push_back(rounded(p.x()));
    flat.push_back(rounded(p.y()));
}

ordered_json flatPoints(const std::vector<Eigen::Vector2d>& points) {
    ordered_json flat = ordered_json::array();
    for (const Eigen::Vector2d& p : points) append(flat, p);
    return flat;
}

Eigen::Vector2d tool(const Scene& scene, const Eigen::VectorXd& q) {
    return scene.toolPoint(q).head<2>();
}

/// The frame (1-based) on which each failed attempt was made: the agent was at trajectory entry k
/// (0-based) after k successful moves, so a failure after k of them was tried on frame k + 1.
template <class Emit>
void forEachFailure(const SearchResult& r, Emit emit) {
    std::size_t ok = 0;
    const std::size_t last = r.trajectory.empty() ? 0 : r.trajectory.size() - 1;
    for (const Attempt& a : r.attempts) {
        if (a.ok) {
            ++ok;
            continue;
        }
        emit(std::min(ok, last) + 1, a);
    }
}

}  // namespace

void checkViewerPath(const std::string& path) {
    std::string ext = path.size() > 5 ? path.substr(path.size() - 5) : "";
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".html") throw InputError("--viewer \"" + path + "\": the file name must end in .html");
}

ordered_json viewerPoints(const std::vector<Eigen::Vector2d>& points) {
    return flatPoints(points);
}

void addSceneFrame(ordered_json& data, const Scene& scene, const std::function<bool(std::size_t)>& mapped) {
    const TaskGrid& grid = scene.taskGrid();
    std::string cells(grid.cellCount(), '0');
    for (std::size_t c = 0; c < grid.cellCount(); ++c)
        if (mapped(c)) cells[c] = '1';
    data["grid"] = {{"origin", {rounded(grid.origin().x()), rounded(grid.origin().y())}},
                    {"cell_size", grid.cellSize()},
                    {"cols", grid.width()},
                    {"rows", grid.height()},
                    {"mapped", cells}};
    data["section_z"] = scene.taskHeight();
    ordered_json obstacles = ordered_json::array();
    for (const SectionEdge& e : crossSection(scene.world(), scene.taskHeight())) {
        append(obstacles, e.ends[0]);
        append(obstacles, e.ends[1]);
    }
    data["obstacles"] = std::move(obstacles);
}

ordered_json sceneViewerData(const Scene& scene, const ArmRunRecord& report) {
    ordered_json j;
    j["kind"] = "scene";
    j["title"] = runTitle(scene, report);
    j["planner"] = report.spec.planner.name();
    j["problem"] = toString(report.spec.kind);
    j["cleans"] = report.sensorBased();  // OMPL's planners only play their path
    // A lattice whose cells are computed on first ask does not know them all: every cell shown as mapped.
    addSceneFrame(j, scene, [&](std::size_t c) { return !scene.cellsEnumerated() || scene.cellMapped(c); });
    j["goal_cell"] = nullptr;
    j["goal_point"] = nullptr;
    const TaskGoal goal = taskGoal(scene, report);
    if (goal.cell) j["goal_cell"] = *goal.cell;
    if (goal.point) j["goal_point"] = flatPoints({*goal.point});
    j["start_arm"] = flatPoints(armOutline(scene, scene.start()));
    // A sensor-based run starts at the start's vertex: the page draws it and the motion there too.
    j["start_vertex_arm"] = nullptr;
    j["start_motion"] = nullptr;
    if (report.sensorBased()) {
        const StartConnection start = startConnection(scene);
        if (start.moves) {
            j["start_vertex_arm"] = flatPoints(armOutline(scene, start.vertex));
            j["start_motion"] = flatPoints(start.toolPath);
        }
    }

    // One frame per trajectory entry, as the JSON's trajectory has them.
    ordered_json arms = ordered_json::array(), traces = ordered_json::array(), cells = ordered_json::array();
    ordered_json failed = ordered_json::array();
    std::vector<Eigen::VectorXd> configurations;  // per frame, for the 3-D view
    std::string caption;
    if (report.sensorBased()) {
        const SearchResult& r = report.result;
        for (VertexId v : r.trajectory) {
            const Eigen::VectorXd q = scene.configuration(v);
            configurations.push_back(q);
            arms.push_back(flatPoints(armOutline(scene, q)));
            traces.push_back(flatPoints({tool(scene, q)}));
            const std::optional<std::size_t> c = scene.cell(v);
            cells.push_back(c ? static_cast<long long>(*c) : -1LL);
        }
        forEachFailure(r, [&](std::size_t frame, const Attempt& a) {
            failed.push_back(frame);
            append(failed, tool(scene, scene.configuration(a.to)));
        });
        caption = agentRunCaption(report);
    } else {
        std::optional<Eigen::VectorXd> previous;
        for (const Eigen::VectorXd& state : report.path) {
            const Eigen::VectorXd q = fullConfiguration(scene, state);
            configurations.push_back(q);
            arms.push_back(flatPoints(armOutline(scene, q)));
            std::vector<Eigen::VectorXd> between;
            if (previous)
                interpolateMotion(scene, *previous, q, kDrawnMotionStep, between);
            else
                between.push_back(q);
            std::vector<Eigen::Vector2d> points;
            for (const Eigen::VectorXd& b : between) points.push_back(tool(scene, b));
            traces.push_back(flatPoints(points));
            cells.push_back(-1);
            previous = q;
        }
        caption = report.spec.planner.name() + ": " +
                  (report.exact         ? "exact solution"
                   : report.approximate ? "approximate solution"
                                        : "no solution") +
                  ", " + std::to_string(report.path.size()) + " path states (interpolated in joint space between " +
                  "frames), " + std::to_string(report.motionChecks) + " motion checks; nothing is cleaned";
    }
    j["caption"] = caption;
    j["arms"] = std::move(arms);
    j["traces"] = std::move(traces);
    j["cells"] = std::move(cells);
    j["failed"] = std::move(failed);
    addView3d(j, scene, scene.start(), configurations);
    return j;
}

ordered_json gridViewerData(const GridRunReport& report, const MovingAiMap& map, const std::string& title) {
    const GridGraph& grid = map.grid();
    const SearchResult& r = report.result;
    const bool find = isFindGoal(report.spec.algorithm);
    ordered_json j;
    j["kind"] = "grid";
    j["title"] = title;
    j["algorithm"] = toString(report.spec.algorithm);
    j["problem"] = toString(problemKind(report.spec.algorithm));
    j["caption"] = std::to_string(r.moves) + " moves, " + std::to_string(r.failedMoves) + " failed, covered " +
                   std::to_string(r.covered) + " cells of " + std::to_string(report.reachable) + " reachable" +
                   (r.stopped               ? "; stopped"
                    : find && r.reached     ? "; goal reached"
                    : find && r.unreachable ? "; goal proved unreachable"
                    : find                  ? "; goal not reached"
                                            : "; coverage finished");
    j["width"] = grid.width();
    j["height"] = grid.height();
    std::string blocked(static_cast<std::size_t>(grid.width()) * grid.height(), '0');
    for (VertexId v = 0; v < grid.idBound(); ++v)
        if (grid.blocked(v)) blocked[v] = '1';
    j["blocked"] = std::move(blocked);
    j["start"] = grid.id(report.spec.start.x, report.spec.start.y);
    j["goals"] = ordered_json::array();
    for (const GridCell& g : report.spec.goals) j["goals"].push_back(grid.id(g.x, g.y));
    // The marks per cell on hover, frame by frame: each frame's changes as [cell, mark, ...] (mark
    // -1: unmarked), replayed from the attempts (runs/GridRun.h); for runs of more than
    // kMarkCellFrames cells x frames only the total, with the reason.
    j["marks"] = r.marks;
    const GridMarkFrames marks = marksByFrame(map, report, kMarkCellFrames);
    if (marks.unavailable.empty()) {
        ordered_json frames = ordered_json::array();
        for (const auto& changes : marks.frames) {
            ordered_json flat = ordered_json::array();
            for (const auto& [cell, mark] : changes) {
                flat.push_back(cell);
                flat.push_back(mark);
            }
            frames.push_back(std::move(flat));
        }
        j["marks_by_frame"] = std::move(frames);
    } else {
        j["marks_by_frame"] = nullptr;
        j["marks_note"] = marks.unavailable;
    }
    j["trajectory"] = r.trajectory;
    ordered_json failed = ordered_json::array();
    forEachFailure(r, [&](std::size_t frame, const Attempt& a) {
        failed.push_back(frame);
        failed.push_back(a.from);
        failed.push_back(a.to);
    });
    j["failed"] = std::move(failed);
    return j;
}

std::string viewerPage(const ordered_json& data) {
    // '<' only occurs inside JSON strings, where \u003c means the same: no "</script>" or "<!--" can
    // end the data block early.
    std::string json;
    for (char c : data.dump(-1, ' ', false, ordered_json::error_handler_t::replace)) {
        if (c == '<')
            json += "\\u003c";
        else
            json += c;
    }
    std::string page = viewerPageTemplate();
    const std::size_t at = page.find(kViewerDataPlaceholder);
    if (at == std::string::npos) throw std::logic_error("viewer.html has no " + std::string(kViewerDataPlaceholder));
    page.replace(at, std::strlen(kViewerDataPlaceholder), json);
    // The library after the data: nothing in the data can be taken for its placeholder.
    const std::size_t lib = page.find(kViewerLibraryPlaceholder, at + json.size());
    if (lib == std::string::npos)
        throw std::logic_error("viewer.html has no " + std::string(kViewerLibraryPlaceholder));
    page.replace(lib, std::strlen(kViewerLibraryPlaceholder), data.contains("view3d") ? viewerLibrary() : "");
    return page;
}

void writeViewer(const std::string& path, ordered_json data, std::size_t budgetBytes) {
    const std::size_t templateBytes = std::strlen(viewerPageTemplate()) - std::strlen(kViewerDataPlaceholder) -
                                      std::strlen(kViewerLibraryPlaceholder);
    std::size_t libraryBytes = 0;
    if (data.contains("view3d")) {
        // The geometry gets at most kView3dGeometryBudget and at most half of what three.js leaves of
        // the budget, the frames the rest; below 0.2 MB left the page goes without its 3-D view.
        const std::size_t fixed = templateBytes + std::strlen(viewerLibrary());
        const std::size_t left = budgetBytes > fixed ? budgetBytes - fixed : 0;
        fitView3dBudget(data, left < 200'000 ? 0 : std::min(kView3dGeometryBudget, left / 2));
        if (data.contains("view3d")) libraryBytes = std::strlen(viewerLibrary());
    }
    fitViewerBudget(data, budgetBytes, templateBytes + libraryBytes);
    const std::string page = viewerPage(data);
    writeOutputFile("--viewer", path,
                    [&](std::ostream& out) { out.write(page.data(), static_cast<std::streamsize>(page.size())); });
}

}  // namespace sensorplan::cli
