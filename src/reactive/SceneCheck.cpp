#include "SceneCheck.h"

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan {

Eigen::Vector4d checkReactiveScene(const Scene& scene) {
    if (scene.armType() != ArmType::Scara || scene.scaraArm() == nullptr)
        throw InputError(scene.path() + ": arm.type: " + toString(scene.armType()) +
                         "; the reactive controller drives a scara arm (thesis ch. 3.4)");
    const ArmCollisionModel& arm = scene.world().arm();
    const std::size_t tool = arm.linkCount() - 1;
    bool toolShape = false;
    for (const LinkShape& s : arm.shapes()) {
        if (s.link == tool) {
            toolShape = true;
            continue;
        }
        throw InputError(scene.path() + ": arm.links[" + std::to_string(s.link) + "].geometry: shape '" + s.name +
                         "'; the reactive controller senses the end-effector only (thesis ch. 3.1, assumption 3): "
                         "give geometry to the tool (arm.links[" +
                         std::to_string(tool) + "]) alone");
    }
    if (!toolShape)
        throw InputError(scene.path() + ": arm.links[" + std::to_string(tool) +
                         "].geometry: none; the reactive controller feels contacts through the tool's shape");
    const Eigen::Vector4d start = scene.start();
    const Eigen::Vector3d p = scene.toolPoint(start);
    if (!scene.taskGrid().cellOf(p.head<2>()))
        throw InputError(scene.path() + ": start: the tool at (" + formatNumber(p.x()) + ", " + formatNumber(p.y()) +
                         ") is outside the task grid");
    return start;
}

}  // namespace sensorplan
