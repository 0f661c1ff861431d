#pragma once
// Private to sensorplan_viz: the colours every picture uses, so legends agree across pictures.
#include <algorithm>

#include "sensorplan/viz/Image.h"

namespace sensorplan::viz::palette {

inline const Color kBackground{1, 1, 1, 1};
inline const Color kText{0.1, 0.1, 0.1, 1};
inline const Color kFree{1, 1, 1, 1};
inline const Color kBlocked{0.55, 0.55, 0.58, 1};
inline const Color kNoVertex{0.86, 0.86, 0.86, 1};
inline const Color kGridLine{0.78, 0.78, 0.80, 1};
inline const Color kCut{0.20, 0.20, 0.22, 1};
inline const Color kClosed{0.85, 0.10, 0.10, 1};
inline const Color kStart{0.10, 0.60, 0.20, 1};
inline const Color kGoal{0.80, 0.35, 0.00, 1};
inline const Color kCount{0.15, 0.15, 0.40, 1};
inline const Color kDisc{0.45, 0.45, 0.50, 0.85};
/// Obstacles drawn as themselves (a cross-section), apart from kBlocked (a vertex in collision).
inline const Color kObstacle{0.45, 0.30, 0.22, 0.70};
inline const Color kObstacleEdge{0.30, 0.18, 0.12, 1};
inline const Color kArmEnd{0.15, 0.15, 0.40, 1};
inline const Color kArmAlong{0.45, 0.45, 0.52, 0.55};

/// Light to dark blue-violet along the path: t = 0 at the start, 1 at the end.
inline Color pathColor(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return Color{0.55 - 0.35 * t, 0.75 - 0.65 * t, 0.95 - 0.45 * t, 0.9};
}

/// Visited-cell tint, @p share = visits / most visits in (0, 1].
inline Color visitTint(double share) {
    share = std::clamp(share, 0.0, 1.0);
    return Color{1.0 - 0.25 * share - 0.05, 0.97 - 0.12 * share, 0.80 - 0.35 * share, 1};
}

}  // namespace sensorplan::viz::palette
