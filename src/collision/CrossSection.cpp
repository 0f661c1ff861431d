#include "sensorplan/collision/CrossSection.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <cmath>

#include "sensorplan/collision/CollisionWorld.h"
#include "sensorplan/core/Angles.h"

namespace sensorplan {
namespace {

constexpr int kRoundSides = 64;  // cylinder and sphere outlines; cos(pi / 64) = 0.9988

using Triangle = std::array<Eigen::Vector3d, 3>;

/// Cuts one triangle (world coordinates) with z = @p z. A corner exactly on the plane counts as
/// above it, so an edge through a shared corner is reported once, by one of its two triangles.
void slice(const Triangle& t, double z, std::size_t obstacle, std::vector<SectionEdge>& out) {
    Eigen::Vector2d hits[3];
    int n = 0;
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d& a = t[static_cast<std::size_t>(i)];
        const Eigen::Vector3d& b = t[static_cast<std::size_t>((i + 1) % 3)];
        const bool aAbove = a.z() >= z, bAbove = b.z() >= z;
        if (aAbove == bAbove) continue;
        const double s = (z - a.z()) / (b.z() - a.z());
        const Eigen::Vector3d p = a + s * (b - a);
        hits[n++] = p.head<2>();
    }
    if (n == 2 && (hits[0] - hits[1]).squaredNorm() > 0.0) out.push_back({{hits[0], hits[1]}, obstacle});
}

void sliceBox(const fcl::Boxd& box, const Eigen::Isometry3d& pose, double z, std::size_t obstacle,
              std::vector<SectionEdge>& out) {
    const Eigen::Vector3d h = box.side / 2.0;
    Eigen::Vector3d c[8];
    for (int k = 0; k < 8; ++k)
        c[k] = pose * Eigen::Vector3d((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
    // Two triangles per face: -x, +x, -y, +y, -z, +z (corner bit 1 = x, 2 = y, 4 = z).
    static const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    for (const auto& f : faces) {
        slice({c[f[0]], c[f[1]], c[f[2]]}, z, obstacle, out);
        slice({c[f[0]], c[f[2]], c[f[3]]}, z, obstacle, out);
    }
}

void sliceCylinder(const fcl::Cylinderd& cyl, const Eigen::Isometry3d& pose, double z, std::size_t obstacle,
                   std::vector<SectionEdge>& out) {
    const double r = cyl.radius, h = cyl.lz / 2.0;
    auto rim = [&](int k, double at) {
        const double a = 2.0 * kPi * k / kRoundSides;
        return pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), at);
    };
    const Eigen::Vector3d bottom = pose * Eigen::Vector3d(0, 0, -h), top = pose * Eigen::Vector3d(0, 0, h);
    for (int k = 0; k < kRoundSides; ++k) {
        const Eigen::Vector3d b0 = rim(k, -h), b1 = rim(k + 1, -h), t0 = rim(k, h), t1 = rim(k + 1, h);
        slice({b0, b1, t1}, z, obstacle, out);
        slice({b0, t1, t0}, z, obstacle, out);
        slice({bottom, b1, b0}, z, obstacle, out);
        slice({top, t0, t1}, z, obstacle, out);
    }
}

void sliceSphere(const fcl::Sphered& sphere, const Eigen::Isometry3d& pose, double z, std::size_t obstacle,
                 std::vector<SectionEdge>& out) {
    const Eigen::Vector3d c = pose.translation();
    const double dz = z - c.z(), r2 = sphere.radius * sphere.radius - dz * dz;
    if (r2 <= 0.0) return;
    const double r = std::sqrt(r2);
    auto at = [&](int k) {
        const double a = 2.0 * kPi * k / kRoundSides;
        return Eigen::Vector2d(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    };
    for (int k = 0; k < kRoundSides; ++k) out.push_back({{at(k), at(k + 1)}, obstacle});
}

void sliceMesh(const fcl::BVHModel<fcl::OBBRSSd>& mesh, const Eigen::Isometry3d& pose, double z, std::size_t obstacle,
               std::vector<SectionEdge>& out) {
    for (int i = 0; i < mesh.num_tris; ++i) {
        const fcl::Triangle& t = mesh.tri_indices[i];
        slice({pose * mesh.vertices[t[0]], pose * mesh.vertices[t[1]], pose * mesh.vertices[t[2]]}, z, obstacle, out);
    }
}

void sliceBounds(const fcl::AABBd& box, double z, std::size_t obstacle, std::vector<SectionEdge>& out) {
    if (z < box.min_.z() || z > box.max_.z()) return;
    const Eigen::Vector2d a(box.min_.x(), box.min_.y()), b(box.max_.x(), box.min_.y()), c(box.max_.x(), box.max_.y()),
        d(box.min_.x(), box.max_.y());
    out.push_back({{a, b}, obstacle});
    out.push_back({{b, c}, obstacle});
    out.push_back({{c, d}, obstacle});
    out.push_back({{d, a}, obstacle});
}

}  // namespace

std::vector<SectionEdge> crossSection(const CollisionWorld& world, double z) {
    std::vector<SectionEdge> out;
    for (std::size_t i = 0; i < world.obstacleCount(); ++i) {
        const fcl::CollisionObjectd& object = world.obstacle(i);
        const Eigen::Isometry3d pose(object.getTransform());
        const fcl::CollisionGeometryd* g = object.collisionGeometry().get();
        if (const auto* box = dynamic_cast<const fcl::Boxd*>(g))
            sliceBox(*box, pose, z, i, out);
        else if (const auto* cyl = dynamic_cast<const fcl::Cylinderd*>(g))
            sliceCylinder(*cyl, pose, z, i, out);
        else if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(g))
            sliceSphere(*sphere, pose, z, i, out);
        else if (const auto* mesh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(g))
            sliceMesh(*mesh, pose, z, i, out);
        else
            sliceBounds(object.getAABB(), z, i, out);
    }
    return out;
}

}  // namespace sensorplan
