#pragma once
/// @file The 3-D view of a --viewer page of an arm run: the obstacles and the arm's collision geometry
/// (each shape once), the arm's link poses frame by frame, drawn by three.js (Debian's libjs-three,
/// inlined into the page: ViewerPage.h). Grid runs have none.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <nlohmann/json.hpp>

#include "sensorplan/scene/Scene.h"

namespace sensorplan::cli {

/// The most bytes of geometry (the "view3d" block) a page holds: meshes beyond it are decimated.
inline constexpr std::size_t kView3dGeometryBudget = 2'000'000;

/// Adds the 3-D part of a scene page's @p data:
/// - "view3d": {"unit" (m per integer of a mesh's vertices), "geometries" (box, sphere, cylinder,
///   capsule by their sizes; mesh as "v" integer vertices x, y, z, ... and "t" triangles), "obstacles"
///   [{g, pose, name}], "shapes" [{g, link (an index into "links"), offset, name}] (the arm's collision
///   shapes), "links" (the arm's links the shapes hang on, in the order of each pose's link poses), "tool_z" (the task
///   plane's z)};
/// - "start_pose": the pose at @p start; "poses": one per @p frames entry, parallel to "arms".
/// A pose is [tool x, y, z, then per link of "links" x, y, z, qx, qy, qz, qw] (m; the quaternion of
/// the link frame's rotation), rounded to 0.01 mm and 1e-6.
/// Meshes go in at full resolution (0.1 mm): fitView3dBudget() decimates them.
void addView3d(nlohmann::ordered_json& data, const Scene& scene, const Eigen::VectorXd& start,
               const std::vector<Eigen::VectorXd>& frames);

/// Decimates the meshes of @p data's "view3d" (vertex clustering, the same cell size relative to each
/// mesh's extent) until the block's JSON is at most @p budgetBytes, and says so in "view3d.decimation"
/// {triangles, shown, budget_bytes} and the caption. A budget of 0 drops the 3-D view (the caption
/// says why). @return whether anything was decimated or dropped.
bool fitView3dBudget(nlohmann::ordered_json& data, std::size_t budgetBytes);

}  // namespace sensorplan::cli
