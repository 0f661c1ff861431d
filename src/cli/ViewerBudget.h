#pragma once
/// @file --viewer pages within a size budget for any run length: a scene run's frames thinned, the
/// cleaned cells and the tool's path kept whole.
#include <cstddef>

#include <nlohmann/json.hpp>

namespace sensorplan::cli {

/// The page size --viewer keeps to unless told otherwise (--viewer-mb), bytes.
inline constexpr std::size_t kViewerPageBudget = 5'000'000;

/// Thins the frames of a scene page's @p data (sceneViewerData, the reactive controller's) until the
/// whole page, @p templateBytes of viewer.html around the data, fits @p budgetBytes: the first and the
/// last frame, every frame with a failed move and every turn of the tool's path are kept first
/// (evenly among themselves when they alone are too many), then frames evenly spaced. The frames
/// dropped before a kept frame hand it their cells ("visits_between": [cell, visits, ...]) and up to
/// eight points of their tool path, so that the cleaned cells and the path stay those of every frame;
/// the failed moves of dropped frames are not drawn; the 3-D view's per-frame link poses ("poses",
/// Viewer3d.h) are thinned with the frames. Adds "frame_moves" (each kept frame's number in
/// the run) and "sampling" (frames, shown, failed_moves, failed_shown, budget_bytes), and says so in
/// the caption. A page that fits, and a grid page, are left as they are.
/// @return whether the frames were thinned.
bool fitViewerBudget(nlohmann::ordered_json& data, std::size_t budgetBytes, std::size_t templateBytes);

}  // namespace sensorplan::cli
