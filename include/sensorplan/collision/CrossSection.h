#pragma once
/// @file Where the obstacles of a collision world cut a horizontal plane: what a task-space picture
/// draws as the obstacles' true outline at the task height (rotated boxes rotated, meshes sliced).
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace sensorplan {

class CollisionWorld;

/// One straight piece of an obstacle's outline in the plane z = const, in world x, y (m).
struct SectionEdge {
    std::array<Eigen::Vector2d, 2> ends;
    std::size_t obstacle = 0;  ///< index in the world
};

/// The outline of every obstacle of @p world cut by the plane z = @p z: a mesh's triangles sliced
/// exactly; a box as its 12 triangles (exact); a cylinder as a 64-sided prism and a sphere as a
/// 64-sided circle (within 0.13% of the radius); any other FCL geometry as its world AABB's
/// rectangle when the AABB crosses the plane. Closed surfaces give closed outlines, so an even-odd
/// fill of the edges shades the obstacles' inside. An obstacle that does not reach the plane adds
/// nothing.
std::vector<SectionEdge> crossSection(const CollisionWorld& world, double z);

}  // namespace sensorplan
