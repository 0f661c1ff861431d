#include "sensorplan/collision/ArmCollisionModel.h"

#include "Values.h"

#include "sensorplan/core/Error.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>

#include <cmath>
#include <stdexcept>

namespace sensorplan {

namespace {

using collision_detail::number;
using collision_detail::positive;
using collision_detail::vectorText;

}  // namespace

ArmCollisionModel::ArmCollisionModel(std::size_t dof, std::size_t links, ForwardKinematics fk)
    : dof_(dof), links_(links), fk_(std::move(fk)), wrap_(dof, false) {
    if (dof == 0) throw std::invalid_argument("ArmCollisionModel: an arm needs at least one joint");
    if (links == 0) throw std::invalid_argument("ArmCollisionModel: an arm needs at least one link");
    if (!fk_) throw std::invalid_argument("ArmCollisionModel: no forward-kinematics function given");
}

void ArmCollisionModel::setWrap(std::vector<bool> wrap) {
    if (wrap.size() != dof_)
        throw std::invalid_argument("ArmCollisionModel::setWrap: " + std::to_string(wrap.size()) + " flags for " +
                                    std::to_string(dof_) + " joints");
    wrap_ = std::move(wrap);
}

std::string ArmCollisionModel::defaultName(std::size_t link, std::string name) const {
    return name.empty() ? "link" + std::to_string(link) + "_shape" + std::to_string(shapes_.size()) : name;
}

void ArmCollisionModel::checkLink(std::size_t link, const std::string& what) const {
    if (link >= links_)
        throw std::out_of_range(what + ": link index " + std::to_string(link) + " out of range (the arm has " +
                                std::to_string(links_) + " links)");
}

std::size_t ArmCollisionModel::addShape(std::size_t link, std::shared_ptr<fcl::CollisionGeometryd> geometry,
                                        const Eigen::Isometry3d& offset, std::string name) {
    name = defaultName(link, std::move(name));
    const std::string what = "link shape \"" + name + "\"";
    checkLink(link, what);
    if (!geometry) throw std::invalid_argument(what + ": no geometry");
    if (!offset.matrix().allFinite()) throw InputError(what + ": offset is not finite");
    geometry->computeLocalAABB();
    shapes_.push_back(LinkShape{link, std::move(geometry), offset, std::move(name)});
    return shapes_.size() - 1;
}

std::size_t ArmCollisionModel::addCapsule(std::size_t link, double radius, double length,
                                          const Eigen::Isometry3d& offset, std::string name) {
    name = defaultName(link, std::move(name));
    if (!positive(radius))
        throw InputError("link shape \"" + name + "\": capsule radius must be positive, got " + number(radius));
    if (!std::isfinite(length) || length < 0.0)
        throw InputError("link shape \"" + name + "\": capsule length must be >= 0, got " + number(length));
    return addShape(link, std::make_shared<fcl::Capsuled>(radius, length), offset, std::move(name));
}

std::size_t ArmCollisionModel::addCapsuleBetween(std::size_t link, double radius, const Eigen::Vector3d& a,
                                                 const Eigen::Vector3d& b, std::string name) {
    name = defaultName(link, std::move(name));
    if (!a.allFinite() || !b.allFinite())
        throw InputError("link shape \"" + name + "\": capsule end points are not finite");
    const Eigen::Vector3d axis = b - a;
    const double length = axis.norm();
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.translation() = 0.5 * (a + b);
    if (length > 0.0)
        offset.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    return addCapsule(link, radius, length, offset, std::move(name));
}

std::size_t ArmCollisionModel::addBox(std::size_t link, const Eigen::Vector3d& size, const Eigen::Isometry3d& offset,
                                      std::string name) {
    name = defaultName(link, std::move(name));
    if (!positive(size.x()) || !positive(size.y()) || !positive(size.z()))
        throw InputError("link shape \"" + name + "\": box size must be positive, got " + vectorText(size));
    return addShape(link, std::make_shared<fcl::Boxd>(size), offset, std::move(name));
}

std::size_t ArmCollisionModel::addSphere(std::size_t link, double radius, const Eigen::Isometry3d& offset,
                                         std::string name) {
    name = defaultName(link, std::move(name));
    if (!positive(radius))
        throw InputError("link shape \"" + name + "\": sphere radius must be positive, got " + number(radius));
    return addShape(link, std::make_shared<fcl::Sphered>(radius), offset, std::move(name));
}

std::size_t ArmCollisionModel::addMesh(std::size_t link, const std::string& path, const Eigen::Vector3d& scale,
                                       const Eigen::Isometry3d& offset, std::string name,
                                       const std::shared_ptr<MeshCache>& cache, MeshConvention convention) {
    if (name.empty()) name = path;
    checkLink(link, "link shape \"" + name + "\"");
    if (!cache) throw std::invalid_argument("ArmCollisionModel::addMesh: no mesh cache");
    return addShape(link, cache->bvh(path, scale, convention), offset, std::move(name));
}

void ArmCollisionModel::allowCollision(std::size_t a, std::size_t b) {
    checkLink(a, "allowed collision pair");
    checkLink(b, "allowed collision pair");
    allowed_.emplace(std::min(a, b), std::max(a, b));
}

bool ArmCollisionModel::collisionAllowed(std::size_t a, std::size_t b) const {
    if (a > b) std::swap(a, b);
    return b - a <= 1 || allowed_.count({a, b}) > 0;
}

LinkFrames ArmCollisionModel::linkFrames(const Eigen::VectorXd& q) const {
    if (static_cast<std::size_t>(q.size()) != dof_)
        throw std::invalid_argument("ArmCollisionModel: joint vector has " + std::to_string(q.size()) +
                                    " entries, the arm has " + std::to_string(dof_) + " joints");
    LinkFrames frames = fk_(q);
    if (frames.size() != links_)
        throw std::invalid_argument("ArmCollisionModel: forward kinematics returned " + std::to_string(frames.size()) +
                                    " frames for " + std::to_string(links_) + " links");
    return frames;
}

}  // namespace sensorplan
