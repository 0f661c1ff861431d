#pragma once
/// @file The parts of a scene file about the tool and where it goes: arm.tool (geometry fixed to a
/// link, the tip as task point), goal (point with orientation and tolerances, joints, an SRDF state),
/// cover.orientation, and the SRDF's named states. Internal to src/scene (SceneParser.cpp, UrdfArm.cpp).
#include <filesystem>
#include <string>
#include <vector>

#include "SceneSpec.h"
#include "YamlField.h"

namespace sensorplan::scene_detail {

/// Reads arm.tool: {name, link, xyz, rpy, tip, geometry} (all optional). Its link is not resolved here.
ToolSpec parseTool(const Field& f, const std::filesystem::path& folder);

/// Fixes @p spec.toolSpec to a link: its shapes, posed by @p linkPose (the link's frame in its
/// collision-model link's frame) and the tool's pose, are appended to @p target; with @p last (the
/// link moves with the chain's last joint) the tool frame becomes the chain's tool frame
/// (spec.tool = @p linkPose * pose). A tip on a link that is not the last is refused.
void attachTool(SceneSpec& spec, std::vector<ShapeSpec>& target, const Eigen::Isometry3d& linkPose, bool last);

/// Reads goal: {point, joints, state, orientation, tolerance} into @p spec (the links and, for a
/// state, spec.namedStates known).
void parseGoal(const Field& goal, SceneSpec& spec);

/// Reads cover: {orientation, tolerance: {angle}}.
void parseCover(const Field& cover, SceneSpec& spec);

/// start: a joint list, or the name of an SRDF group state.
Eigen::VectorXd parseJointsOrState(const Field& f, const SceneSpec& spec);

/// "a, b, c" for messages.
std::string namesText(const std::vector<std::string>& names);

/// A pose from optional xyz and rpy fields (SceneParser.cpp).
Eigen::Isometry3d parsePose(const Field& xyzField, const Field& rpyField);

/// A link's geometry: one shape map or a list of them (SceneParser.cpp); none when @p f is undefined.
std::vector<ShapeSpec> parseLinkGeometry(const Field& f, const std::filesystem::path& folder);

/// One value per joint of @p links. @throws InputError for a wrong count or a non-number.
Eigen::VectorXd parseJoints(const Field& f, const std::vector<LinkSpec>& links);

}  // namespace sensorplan::scene_detail
