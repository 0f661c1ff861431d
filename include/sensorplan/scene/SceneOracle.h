#pragma once
/// @file The oracle that judges arm searches: what is really reachable from the start.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sensorplan {

class Scene;

/// What a breadth-first search on the TRUE graph finds: every edge of the scene's graph met from a
/// reachable vertex is checked with CollisionWorld::motionFree through an ArmSensor (as the agents sense it). This is
/// an oracle for tests and reports -- the robot knows none of it; a sensor-based agent must learn it by trying motions.
/// Its checks add to the world's counters.
struct Reachability {
    std::uint64_t vertices = 0;      ///< vertices reachable from the start vertex, start included
    std::uint64_t cells = 0;         ///< distinct task cells those vertices map onto
    std::vector<bool> cellReached;   ///< per task cell
    std::uint64_t motionChecks = 0;  ///< edges the oracle checked
};

/// BFS from scene.startVertex() over edges whose motion is free.
Reachability reachability(const Scene& scene);

/// reachability(scene).cells: the task cells reachable from the start.
std::uint64_t reachableCells(const Scene& scene);

}  // namespace sensorplan
