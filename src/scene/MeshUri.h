#pragma once
/// @file A URDF's mesh file names (a path, file://PATH, package://NAME/PATH) as paths, with the
/// SENSORPLAN_PACKAGE_PATH and ROS_PACKAGE_PATH search. Internal to src/scene (UrdfArm.cpp).
#include <filesystem>
#include <string>

#include "YamlField.h"

namespace sensorplan::scene_detail {

/// Everything a mesh file name needs to become a path.
struct MeshFolders {
    std::filesystem::path urdf;   ///< the URDF file's folder
    std::filesystem::path scene;  ///< the scene file's folder
};

/// The path of the mesh @p uri: a file name (relative to the URDF's folder), file://PATH or
/// package://NAME/REST, which must be a regular file. A package NAME of "." or "..", a symbolic
/// link loop, a folder or a device are refused.
/// @throws InputError at @p w naming the URI and the path looked for.
std::string meshPath(const std::string& uri, const MeshFolders& folders, const Where& w);

}  // namespace sensorplan::scene_detail
