#pragma once
/// @file arm: {type: urdf, ...}: a serial chain read from a URDF file (urdfdom), its collision geometry,
/// and the link pairs an SRDF or the scene exempts from self-collision (tinyxml2). Internal to
/// src/scene: urdfdom and tinyxml2 are private dependencies of sensorplan_arm.
#include <filesystem>

#include "SceneSpec.h"
#include "YamlField.h"

namespace sensorplan::scene_detail {

/// Fills @p spec's links, tool, base link geometry and allowed pairs from the URDF arm map @p arm
/// (keys type, urdf, base_link, tip_link, srdf, disabled_collisions; base and self_collision are the
/// caller's). The chain base_link -> tip_link becomes one LinkSpec per revolute, continuous or
/// prismatic joint; a fixed joint is folded into the next moving joint's origin, its child link's
/// collision shapes into the previous moving link (or the base link), and after the last moving
/// joint into the tool. Mesh files are resolved (file paths, file://, package://) and must exist;
/// they are loaded later, with the scene.
/// @p folder is the scene file's folder, against which urdf and srdf are resolved.
/// @throws InputError naming the scene field, or the URDF / SRDF file, line, element and value.
void parseUrdfArm(const Field& arm, const std::filesystem::path& folder, SceneSpec& spec);

}  // namespace sensorplan::scene_detail
