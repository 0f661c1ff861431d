#include "sensorplan/scene/ArmSensor.h"

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

bool ArmSensor::tryMove(VertexId from, VertexId to) {
    // motionFree checks the same configurations for u -> v and v -> u.
    motionChecks_.fetch_add(1, std::memory_order_relaxed);
    const bool ok =
        scene_.world().motionFree(scene_.configuration(from), scene_.configuration(to), scene_.resolution());
    if (!ok) failedMotions_.fetch_add(1, std::memory_order_relaxed);
    return ok;
}

}  // namespace sensorplan
