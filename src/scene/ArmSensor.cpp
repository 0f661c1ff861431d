#include "sensorplan/scene/ArmSensor.h"

#include <algorithm>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

bool ArmSensor::tryMove(VertexId from, VertexId to) {
    // Canonical direction: the same configurations are checked for u -> v and v -> u.
    const VertexId a = std::min(from, to), b = std::max(from, to);
    motionChecks_.fetch_add(1, std::memory_order_relaxed);
    const bool ok = scene_.world().motionValid(scene_.configuration(a), scene_.configuration(b), scene_.resolution());
    if (!ok) failedMotions_.fetch_add(1, std::memory_order_relaxed);
    return ok;
}

}  // namespace sensorplan
