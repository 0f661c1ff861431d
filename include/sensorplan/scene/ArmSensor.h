#pragma once
/// @file The arm's force sensor in simulation: a trial motion is an FCL motion check (thesis ch. 2.3, 4.2).
#include <atomic>
#include <cstdint>

#include "sensorplan/search/Sensor.h"

namespace sensorplan {

class Scene;

/// Senses a Scene's world: tryMove(u, v) succeeds iff the straight joint motion between the vertices'
/// configurations is free at the scene's resolution (CollisionWorld::motionFree, the one definition
/// of a free motion, which OMPL's planners reach through ArmMotionValidator). A failed motion is the
/// force sensor's contact (ch. 3.1, 4.2): the arm stops and the edge is closed. motionFree checks the
/// same configurations for u -> v and v -> u, so the world the agents explore is an undirected graph,
/// as the oracle assumes. Counts its motion checks and failures; state checks are the world's counters.
/// Thread-compatible: one sensor per search; several sensors may share a Scene.
class ArmSensor : public Sensor {
  public:
    /// @p scene must outlive the sensor and stay where it is (not be moved from).
    explicit ArmSensor(const Scene& scene) : scene_(scene) {}

    /// @pre both are vertices of scene.graph()
    bool tryMove(VertexId from, VertexId to) override;

    std::uint64_t motionChecks() const { return motionChecks_.load(); }
    std::uint64_t failedMotions() const { return failedMotions_.load(); }

  private:
    const Scene& scene_;
    std::atomic<std::uint64_t> motionChecks_{0};
    std::atomic<std::uint64_t> failedMotions_{0};
};

}  // namespace sensorplan
