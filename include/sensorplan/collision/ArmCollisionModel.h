#pragma once
/// @file What of an arm can touch the world: per-link collision shapes and a joints -> link frames map.
#include "sensorplan/collision/MeshCache.h"

#include <fcl/geometry/collision_geometry.h>
#include <Eigen/Geometry>

#include <cstddef>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sensorplan {

/// World poses of an arm's links, one per link, in link order (base first).
using LinkFrames = std::vector<Eigen::Isometry3d>;

/// Forward kinematics as the collision code sees it: joint vector -> link frames. Whoever owns the
/// kinematics (planar arm, SCARA, serial chain) supplies it; this code depends on nothing else.
using ForwardKinematics = std::function<LinkFrames(const Eigen::VectorXd&)>;

/// One collision shape rigidly attached to a link.
struct LinkShape {
    std::size_t link = 0;                                      ///< index into the link frames
    std::shared_ptr<fcl::CollisionGeometryd> geometry;         ///< shared, never modified; local AABB computed
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< pose of the shape in the link frame
    std::string name;                                          ///< for contact reports
};

/// An arm for collision checking (thesis ch. 4.2: links, not only the end-effector, touch
/// obstacles): its joint count, its link count, a forward-kinematics function and the shapes fixed
/// to each link (capsules, boxes, spheres, meshes, each with an offset from its link frame).
/// Links are a serial chain: links i and i+1 are adjacent and never tested against each other for
/// self-collision (they meet at their joint); allowCollision() exempts further pairs.
/// Joints may be marked as wrapping (continuous revolute joints): motions then take the shorter arc.
/// Shape sizes are user input and are validated (InputError naming the shape and the value); a link
/// index the arm does not have is the caller's mistake (std::out_of_range).
class ArmCollisionModel {
  public:
    /// @throw std::invalid_argument when dof or links is 0 or fk is empty.
    ArmCollisionModel(std::size_t dof, std::size_t links, ForwardKinematics fk);

    std::size_t dof() const { return dof_; }
    std::size_t linkCount() const { return links_; }

    /// Marks joints whose motions interpolate along the shorter arc (angles in radians). Default: none.
    /// @throw std::invalid_argument when wrap.size() != dof().
    void setWrap(std::vector<bool> wrap);
    const std::vector<bool>& wrap() const { return wrap_; }

    /// A capsule (fcl convention: axis z of its own frame, centred there; length of the cylinder
    /// part, excluding the two caps) at offset in the link frame. @return the shape's index.
    std::size_t addCapsule(std::size_t link, double radius, double length, const Eigen::Isometry3d& offset,
                           std::string name = "");
    /// A capsule whose axis runs from a to b (link-frame points): the usual shape of a link from its
    /// joint to the next. a == b gives a sphere of that radius.
    std::size_t addCapsuleBetween(std::size_t link, double radius, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  std::string name = "");
    /// A box of the given edge lengths (metres), centred at offset.
    std::size_t addBox(std::size_t link, const Eigen::Vector3d& size, const Eigen::Isometry3d& offset,
                       std::string name = "");
    std::size_t addSphere(std::size_t link, double radius, const Eigen::Isometry3d& offset, std::string name = "");
    /// A mesh file read in @p convention, scaled along its own axes, placed at offset; geometry is
    /// shared through cache.
    std::size_t addMesh(std::size_t link, const std::string& path, const Eigen::Vector3d& scale,
                        const Eigen::Isometry3d& offset, std::string name = "",
                        const std::shared_ptr<MeshCache>& cache = MeshCache::global(),
                        MeshConvention convention = MeshConvention::Ros);
    /// Adds any FCL geometry (its local AABB is computed here).
    std::size_t addShape(std::size_t link, std::shared_ptr<fcl::CollisionGeometryd> geometry,
                         const Eigen::Isometry3d& offset, std::string name = "");

    /// Exempts the link pair (a, b) from self-collision tests. @throw std::out_of_range for a bad index.
    void allowCollision(std::size_t a, std::size_t b);
    /// @return true when links a and b are never tested against each other: same link, adjacent, or allowed.
    bool collisionAllowed(std::size_t a, std::size_t b) const;

    const std::vector<LinkShape>& shapes() const { return shapes_; }

    /// @return fk(q). @throw std::invalid_argument when q.size() != dof() or fk returns the wrong
    ///         number of frames.
    LinkFrames linkFrames(const Eigen::VectorXd& q) const;

  private:
    void checkLink(std::size_t link, const std::string& what) const;
    std::string defaultName(std::size_t link, std::string name) const;

    std::size_t dof_;
    std::size_t links_;
    ForwardKinematics fk_;
    std::vector<bool> wrap_;
    std::vector<LinkShape> shapes_;
    std::set<std::pair<std::size_t, std::size_t>> allowed_;
};

}  // namespace sensorplan
