#include "ViewerBudget.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace sensorplan::cli {

namespace {

using nlohmann::ordered_json;

/// Tool direction changes of more than this make a turn.
constexpr double kTurnCosine = 0.866;  // 30 degrees
/// Points of the dropped frames' tool path a kept frame carries.
constexpr std::size_t kTracePoints = 8;

std::string megabytes(std::size_t bytes) {
    std::ostringstream out;
    out << std::setprecision(3) << static_cast<double>(bytes) / 1e6;
    return out.str();
}

struct Point {
    double x = 0, y = 0;
    bool valid = false;
};

Point lastPoint(const ordered_json& trace) {
    if (!trace.is_array() || trace.size() < 2) return {};
    return {trace[trace.size() - 2].get<double>(), trace[trace.size() - 1].get<double>(), true};
}

/// Frames (0-based) kept before any others: the first, the last, the failed moves' and the turns'.
std::vector<std::size_t> priorityFrames(const ordered_json& data, std::size_t n) {
    std::vector<char> mark(n, 0);
    mark[0] = mark[n - 1] = 1;
    const ordered_json& failed = data["failed"];
    for (std::size_t k = 0; k + 2 < failed.size(); k += 3) {
        const auto frame = failed[k].get<long long>();
        if (frame >= 1 && static_cast<std::size_t>(frame) <= n) mark[static_cast<std::size_t>(frame) - 1] = 1;
    }
    const ordered_json& traces = data["traces"];
    Point before = lastPoint(traces[0]), here = n > 1 ? lastPoint(traces[1]) : Point{};
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Point next = lastPoint(traces[i + 1]);
        if (before.valid && here.valid && next.valid) {
            const double ax = here.x - before.x, ay = here.y - before.y, bx = next.x - here.x, by = next.y - here.y;
            const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
            if (la > 1e-9 && lb > 1e-9 && (ax * bx + ay * by) / (la * lb) < kTurnCosine) mark[i] = 1;
        }
        before = here;
        here = next;
    }
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < n; ++i)
        if (mark[i]) out.push_back(i);
    return out;
}

/// @p count of @p from, evenly spaced, its first and last included.
std::vector<std::size_t> evenly(const std::vector<std::size_t>& from, std::size_t count) {
    if (count >= from.size()) return from;
    std::vector<std::size_t> out;
    if (count == 0) return out;
    if (count == 1) return {from.front()};
    for (std::size_t k = 0; k < count; ++k) out.push_back(from[k * (from.size() - 1) / (count - 1)]);
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

/// The frames kept when @p budget frames may be: the priority ones first.
std::vector<std::size_t> keptFrames(const std::vector<std::size_t>& priority, std::size_t n, std::size_t budget) {
    if (budget <= priority.size()) return evenly(priority, std::max<std::size_t>(budget, 2));
    std::vector<std::size_t> rest;
    std::size_t p = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (p < priority.size() && priority[p] == i) {
            ++p;
            continue;
        }
        rest.push_back(i);
    }
    std::vector<std::size_t> kept = evenly(rest, budget - priority.size());
    kept.insert(kept.end(), priority.begin(), priority.end());
    std::sort(kept.begin(), kept.end());
    return kept;
}

/// @p original's frames thinned to @p kept.
ordered_json thinned(const ordered_json& original, const std::vector<std::size_t>& kept, std::size_t budgetBytes) {
    // Everything but the frames, in the original's key order (the frames are rebuilt below).
    ordered_json data = ordered_json::object();
    for (const auto& [key, value] : original.items())
        data[key] = key == "arms" || key == "traces" || key == "cells" || key == "failed" || key == "poses"
                        ? ordered_json()
                        : value;
    const ordered_json& arms = original["arms"];
    const ordered_json& traces = original["traces"];
    const ordered_json& cells = original["cells"];
    // The 3-D view's link poses (Viewer3d.h), one per frame like arms, when the page has them.
    const bool posed = original.contains("poses");
    ordered_json newPoses = ordered_json::array();
    const std::size_t n = arms.size();
    ordered_json newArms = ordered_json::array(), newTraces = ordered_json::array(), newCells = ordered_json::array();
    ordered_json between = ordered_json::array(), frameMoves = ordered_json::array();
    std::vector<long long> renumber(n + 1, 0);  // old frame (1-based) -> new frame, 0: dropped
    std::size_t previous = 0;                   // the first frame not yet handed to a kept frame
    for (std::size_t j = 0; j < kept.size(); ++j) {
        const std::size_t i = kept[j];
        renumber[i + 1] = static_cast<long long>(j + 1);
        frameMoves.push_back(i + 1);
        newArms.push_back(arms[i]);
        if (posed) newPoses.push_back(original["poses"][i]);
        newCells.push_back(cells[i]);
        // The dropped frames previous..i-1: their cells with visit counts, their tool path thinned.
        ordered_json visits = ordered_json::array();
        std::vector<std::pair<long long, long long>> counted;
        std::vector<double> path;
        for (std::size_t d = previous; d < i; ++d) {
            const long long c = cells[d].get<long long>();
            if (c >= 0) {
                if (!counted.empty() && counted.back().first == c)
                    ++counted.back().second;
                else
                    counted.emplace_back(c, 1);
            }
            for (const auto& v : traces[d]) path.push_back(v.get<double>());
        }
        for (const auto& [c, k] : counted) {
            visits.push_back(c);
            visits.push_back(k);
        }
        between.push_back(std::move(visits));
        ordered_json trace = ordered_json::array();
        const std::size_t points = path.size() / 2;
        const std::size_t take = std::min(points, kTracePoints);
        for (std::size_t k = 0; k < take; ++k) {
            const std::size_t at = take == 1 ? points - 1 : k * (points - 1) / (take - 1);
            trace.push_back(path[2 * at]);
            trace.push_back(path[2 * at + 1]);
        }
        for (const auto& v : traces[i]) trace.push_back(v);
        newTraces.push_back(std::move(trace));
        previous = i + 1;
    }
    ordered_json failed = ordered_json::array();
    const ordered_json& oldFailed = original["failed"];
    std::size_t failures = 0;
    for (std::size_t k = 0; k + 2 < oldFailed.size(); k += 3) {
        ++failures;
        const auto frame = oldFailed[k].get<long long>();
        if (frame < 1 || static_cast<std::size_t>(frame) > n || renumber[static_cast<std::size_t>(frame)] == 0)
            continue;
        failed.push_back(renumber[static_cast<std::size_t>(frame)]);
        failed.push_back(oldFailed[k + 1]);
        failed.push_back(oldFailed[k + 2]);
    }
    const std::size_t failedShown = failed.size() / 3;
    data["arms"] = std::move(newArms);
    if (posed) data["poses"] = std::move(newPoses);
    data["traces"] = std::move(newTraces);
    data["cells"] = std::move(newCells);
    data["failed"] = std::move(failed);
    data["visits_between"] = std::move(between);
    data["frame_moves"] = std::move(frameMoves);
    data["sampling"] = {{"frames", n},
                        {"shown", kept.size()},
                        {"failed_moves", failures},
                        {"failed_shown", failedShown},
                        {"budget_bytes", budgetBytes}};
    data["caption"] = original["caption"].get<std::string>() + ". This page shows " + std::to_string(kept.size()) +
                      " of the run's " + std::to_string(n) + " frames and " + std::to_string(failedShown) + " of its " +
                      std::to_string(failures) + " failed moves, to stay within " + megabytes(budgetBytes) +
                      " MB (every failed move and every turn first, then evenly spaced); the cleaned cells and the "
                      "tool's path are every frame's, and the run's JSON (--json) has every move";
    return data;
}

}  // namespace

bool fitViewerBudget(ordered_json& data, std::size_t budgetBytes, std::size_t templateBytes) {
    if (data.value("kind", "") != "scene" || !data.contains("arms")) return false;
    const std::size_t n = data["arms"].size();
    const auto pageBytes = [templateBytes](const ordered_json& d) { return templateBytes + d.dump().size(); };
    const std::size_t whole = pageBytes(data);
    if (n < 3 || whole <= budgetBytes) return false;
    const std::vector<std::size_t> priority = priorityFrames(data, n);
    // A first guess from the bytes per frame, then shrunk until the page fits.
    double perFrame = static_cast<double>(whole - templateBytes) / static_cast<double>(n);
    std::size_t frames = static_cast<std::size_t>(
        0.9 * static_cast<double>(budgetBytes > templateBytes ? budgetBytes - templateBytes : 0) /
        std::max(perFrame, 1.0));
    for (int attempt = 0; attempt < 12; ++attempt) {
        frames = std::max<std::size_t>(frames, 2);
        ordered_json candidate = thinned(data, keptFrames(priority, n, frames), budgetBytes);
        const std::size_t size = pageBytes(candidate);
        if (size <= budgetBytes || frames == 2) {
            data = std::move(candidate);
            return true;
        }
        frames = static_cast<std::size_t>(static_cast<double>(frames) * 0.95 * static_cast<double>(budgetBytes) /
                                          static_cast<double>(size));
    }
    data = thinned(data, keptFrames(priority, n, 2), budgetBytes);
    return true;
}

}  // namespace sensorplan::cli
