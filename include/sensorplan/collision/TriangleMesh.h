#pragma once
/// @file Triangle meshes read from files (STL, OBJ, PLY, Collada and whatever else assimp reads).
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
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

/// How a mesh file's axes become sensorplan's (z up). The two conventions differ only for files that
/// declare an up axis other than their own z (Collada's <up_axis>): STL, OBJ and PLY have none and
/// load the same either way.
enum class MeshConvention {
    /// Coordinates as written, the file's up axis ignored: what RViz, MoveIt's geometric_shapes and
    /// Tesseract do, so URDF meshes come in right. The default.
    Ros,
    /// assimp's default, as OMPL.app loads its environments: a Z_UP Collada file is turned y-up,
    /// (x, y, z) -> (x, z, -y), so OMPL.app's 2D floor plans (drawn in x-z) lie in the x-y plane and
    /// its .cfg bounds apply.
    OmplApp,
};

/// "ros" or "ompl_app", as scene files write them.
const char* toString(MeshConvention convention);
/// The convention named @p text ("ros", "ompl_app"), or nothing.
std::optional<MeshConvention> parseMeshConvention(std::string_view text);

/// The largest mesh file loadMesh() reads (bytes), refused unread by its size: assimp, the triangle
/// list and the FCL BVH built on it take about 40 times the size of a binary STL in memory (a 20 MB
/// file of 400,000 triangles: 830 MB at its peak), so 64 MiB stays under 3 GB.
inline constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t{64} << 20;

/// The largest coordinate (m, each axis) a mesh vertex may have once scaled and placed: the bound of
/// every coordinate of a scene file. A vertex beyond it is a file in other units (or a stray vertex),
/// and its triangles reach past what FCL resolves in doubles next to a metre-sized arm.
inline constexpr double kMaxMeshCoordinate = 1e6;

/// Reads every triangle of a mesh file with assimp (triangulating polygons, joining identical
/// vertices), walks the node tree applying each node's transform, and returns one vertex/triangle
/// list. A vertex v of the file (in its node's frame, node transform N) ends up at
/// pose * (scale ⊙ (N v)): scale acts along the file's axes, then pose places the result.
/// Collada: with MeshConvention::Ros the file's <up_axis> is ignored (coordinates are taken as
/// written, z up as in the rest of sensorplan), with OmplApp assimp applies it; its
/// <unit meter="..."> is honoured either way, so results are in metres. Formats without
/// units (STL, OBJ, PLY) are taken to be in metres. Points and lines in a file are skipped.
/// @throw InputError naming the file and the problem: the file does not exist or is not a regular
///        file, is empty or larger than kMaxMeshBytes, declares in its header more vertices, faces
///        or triangles than its size can hold (PLY, binary STL), cannot be parsed (assimp's message included), contains
///        no triangles, has a non-finite vertex or one beyond kMaxMeshCoordinate once placed, or only
///        triangles of zero area once placed (a Collada <unit meter="0">); or scale is not positive and
///        finite, or pose is not finite.
TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                      const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(),
                      MeshConvention convention = MeshConvention::Ros);

}  // namespace sensorplan
