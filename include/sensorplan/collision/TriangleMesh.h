#pragma once
/// @file Triangle meshes read from files (STL, OBJ, PLY, Collada and whatever else assimp reads).
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace sensorplan {

/// All triangles of one mesh file as a single indexed list: what FCL needs to build a BVH for a
/// surface an arm link may touch (thesis ch. 4.2: obstacles touch links and end-effector alike).
/// Vertices are in metres in the caller's frame (after node transforms, scale and pose).
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;  ///< indices into vertices, one per corner
    std::string source;                         ///< the file it was read from

    /// @return the axis-aligned bounds of all vertices (empty box when there are none).
    Eigen::AlignedBox3d bounds() const;
};

/// Reads every triangle of a mesh file with assimp (triangulating polygons, joining identical
/// vertices), walks the node tree applying each node's transform, and returns one vertex/triangle
/// list. A vertex v of the file (in its node's frame, node transform N) ends up at
/// pose * (scale ⊙ (N v)): scale acts along the file's axes, then pose places the result.
/// Collada: the file's <up_axis> is ignored (coordinates are taken as written, z up as in the rest
/// of sensorplan); its <unit meter="..."> is honoured, so results are in metres. Formats without
/// units (STL, OBJ, PLY) are taken to be in metres. Points and lines in a file are skipped.
/// @throw InputError naming the file and the problem: the file does not exist or is not a regular
///        file, is empty, cannot be parsed (assimp's message included), contains no triangles, has
///        a non-finite vertex; or scale is not positive and finite, or pose is not finite.
TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                      const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

}  // namespace sensorplan
