#pragma once
// What the reactive controller and its oracle ask of a scene (internal to src/reactive).
#include <Eigen/Core>

namespace sensorplan {

class Scene;

/// @return the scene's start as a SCARA configuration.
/// @throws InputError naming the scene file and field: not a SCARA, geometry on a link other than
///         the tool, no geometry on the tool, the tool at the start outside the task grid.
Eigen::Vector4d checkReactiveScene(const Scene& scene);

}  // namespace sensorplan
