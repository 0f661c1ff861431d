/// @file Scene::Impl's collision world: the arm's collision model (link shapes, meshes) and the
/// obstacles, with the warning for a mesh obstacle the arm cannot touch.
#include <fcl/geometry/shape/cylinder.h>

#include <algorithm>
#include <cmath>

#include "SceneImpl.h"
#include "sensorplan/core/Error.h"

namespace sensorplan {

using scene_detail::listText;

void Scene::Impl::buildWorld(const SceneSpec& spec) {
    world = std::make_shared<CollisionWorld>();
    ArmCollisionModel model = armModel(spec);
    addLinkShapes(spec, model);
    for (const auto& [a, b] : spec.allowedPairs) model.allowCollision(a, b);
    world->setArm(std::move(model));
    world->setSelfCollision(spec.selfCollision);
    addObstacles(spec);
    allowContacts(spec);
    resolution = spec.resolution;
}

void Scene::Impl::allowContacts(const SceneSpec& spec) {
    // The link each shape of the model belongs to, in the order addLinkShapes added them.
    shapeLinks.clear();
    if (spec.fixedBaseLink)
        for (const ShapeSpec& s : spec.baseGeometry) shapeLinks.push_back(s.link.empty() ? spec.baseLinkName : s.link);
    for (const LinkSpec& l : spec.links)
        for (const ShapeSpec& s : l.geometry) shapeLinks.push_back(s.link.empty() ? l.name : s.link);
    if (shapeLinks.size() != world->arm().shapes().size())
        throw std::logic_error("Scene: " + std::to_string(shapeLinks.size()) + " link shapes written, " +
                               std::to_string(world->arm().shapes().size()) + " in the model");
    for (const scene_detail::ContactSpec& c : spec.allowedContacts)
        for (std::size_t shape = 0; shape < shapeLinks.size(); ++shape)
            if (shapeLinks[shape] == c.link)
                for (std::size_t obstacle : c.obstacles) world->allowContact(shape, obstacle);
}

ArmCollisionModel Scene::Impl::armModel(const SceneSpec& spec) const {
    const std::size_t dof = spec.links.size();
    ForwardKinematics fk;
    switch (spec.arm) {
        case ArmType::Planar:
            fk = [arm = *planar](const Eigen::VectorXd& q) { return arm.linkFrames(q); };
            break;
        case ArmType::Scara:
            fk = [arm = *scara](const Eigen::VectorXd& q) { return arm.linkFrames(Eigen::Vector4d(q)); };
            break;
        case ArmType::Serial:
            fk = [arm = *chain](const Eigen::VectorXd& q) { return arm.linkFrames(q); };
            break;
    }
    if (spec.fixedBaseLink)  // link 0 does not move
        fk = [chainFk = std::move(fk), base = spec.base](const Eigen::VectorXd& q) {
            LinkFrames frames = chainFk(q);
            frames.insert(frames.begin(), base);
            return frames;
        };
    ArmCollisionModel model(dof, spec.fixedBaseLink ? dof + 1 : dof, fk);
    std::vector<bool> wrap(dof, false);
    for (std::size_t i = 0; i < dof; ++i)
        wrap[i] = spec.links[i].limits.continuous && spec.links[i].type == JointType::Revolute;
    model.setWrap(wrap);
    return model;
}

namespace {

/// A capsule without from/to runs along the link (planar, scara links 1-2) or to the next joint
/// (serial); the scara quill and tool have no such axis. @return its end points in the link frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> capsuleEnds(const SceneSpec& spec, std::size_t link, const ShapeSpec& s) {
    if (s.hasEnds) return {s.from, s.to};
    const LinkSpec& l = spec.links[link];
    if (spec.arm == ArmType::Planar || (spec.arm == ArmType::Scara && link < 2))
        return {Eigen::Vector3d::Zero(), Eigen::Vector3d(l.length, 0.0, 0.0)};
    if (spec.arm == ArmType::Serial)
        return {Eigen::Vector3d::Zero(),
                link + 1 < spec.links.size() ? spec.links[link + 1].origin.translation() : spec.tool.translation()};
    s.where.fail("a capsule on the " + l.name + " has no default axis: give from: [x, y, z] and to: [x, y, z]");
}

/// Adds the link shape @p s to @p model on link @p link, named @p shapeName; a capsule runs from
/// @p ends.first to @p ends.second.
void addLinkShape(std::size_t link, const ShapeSpec& s, const std::string& shapeName,
                  const std::pair<Eigen::Vector3d, Eigen::Vector3d>& ends, ArmCollisionModel& model,
                  const std::shared_ptr<MeshCache>& cache) {
    switch (s.kind) {
        case ShapeSpec::Kind::Capsule:
            model.addCapsuleBetween(link, s.radius, ends.first, ends.second, shapeName);
            break;
        case ShapeSpec::Kind::Box:
            model.addBox(link, s.size, s.pose, shapeName);
            break;
        case ShapeSpec::Kind::Sphere:
            model.addSphere(link, s.radius, s.pose, shapeName);
            break;
        case ShapeSpec::Kind::Cylinder:
            model.addShape(link, std::make_shared<fcl::Cylinderd>(s.radius, s.length), s.pose, shapeName);
            break;
        case ShapeSpec::Kind::Mesh:
            model.addMesh(link, s.file, s.scale, s.pose, shapeName, cache, s.convention);
            break;
    }
}

}  // namespace

void Scene::Impl::addLinkShapes(const SceneSpec& spec, ArmCollisionModel& model) const {
    std::size_t shapes = 0;
    // The shapes of spec.links[specLink] (or of the URDF base link) on the model's link modelLink.
    auto add = [&](std::size_t modelLink, std::size_t specLink, const std::vector<ShapeSpec>& geometry,
                   const std::string& linkName) {
        for (std::size_t k = 0; k < geometry.size(); ++k) {
            const ShapeSpec& s = geometry[k];
            const std::string shapeName =
                !s.name.empty() ? s.name : (geometry.size() == 1 ? linkName : linkName + "#" + std::to_string(k + 1));
            std::pair<Eigen::Vector3d, Eigen::Vector3d> ends(s.from, s.to);
            if (s.kind == ShapeSpec::Kind::Capsule) ends = capsuleEnds(spec, specLink, s);
            try {
                addLinkShape(modelLink, s, shapeName, ends, model, world->meshCache());
            } catch (const InputError& e) {
                (s.kind == ShapeSpec::Kind::Mesh ? s.fileWhere : s.where).fail(e.what());
            }
            ++shapes;
        }
    };
    const std::size_t first = spec.fixedBaseLink ? 1 : 0;
    if (spec.fixedBaseLink) add(0, 0, spec.baseGeometry, spec.baseLinkName);  // a URDF has no capsules
    for (std::size_t i = 0; i < spec.links.size(); ++i) add(i + first, i, spec.links[i].geometry, spec.links[i].name);
    if (shapes == 0 && !spec.urdfPath.empty())
        spec.armWhere.fail("no link on the chain in " + spec.urdfPath +
                           " has a <collision>, so nothing of the arm can touch anything");
    if (shapes == 0)
        spec.armWhere.fail(
            "no link has a geometry, so nothing of the arm can touch anything; give at least one "
            "link a geometry (e.g. geometry: [{type: capsule, radius: 0.2}])");
}

void Scene::Impl::addObstacles(const SceneSpec& spec) {
    for (const ShapeSpec& s : spec.obstacles) {
        try {
            switch (s.kind) {
                case ShapeSpec::Kind::Box:
                    world->addBox(s.size, s.pose, s.name);
                    break;
                case ShapeSpec::Kind::Cylinder:
                    world->addCylinder(s.radius, s.length, s.pose, s.name);
                    break;
                case ShapeSpec::Kind::Sphere:
                    world->addSphere(s.radius, s.pose, s.name);
                    break;
                case ShapeSpec::Kind::Mesh:
                    warnAboutMeshOutOfReach(s, world->addMesh(s.file, s.pose, s.scale, s.name, s.convention));
                    break;
                case ShapeSpec::Kind::Capsule:  // refused by the parser
                    throw std::logic_error("Scene: a capsule obstacle got past the parser");
            }
        } catch (const InputError& e) {
            (s.kind == ShapeSpec::Kind::Mesh ? s.fileWhere : s.where).fail(e.what());
        }
    }
}

namespace {

/// An upper bound on how far any point of the arm's geometry gets from the base frame's origin, m:
/// every joint's offset and a prismatic joint's whole travel, plus the farthest any shape reaches
/// from its link frame (FCL's bounding radius about the shape's AABB centre).
double reachBound(const SerialChain& chain, const ArmCollisionModel& model) {
    double joints = 0.0;
    for (const Joint& j : chain.joints()) {
        joints += j.origin.translation().norm();
        if (j.type == JointType::Prismatic) joints += std::max(std::abs(j.limits.lo), std::abs(j.limits.hi));
    }
    double shapes = 0.0;
    for (const LinkShape& s : model.shapes())
        shapes = std::max(shapes, (s.offset * s.geometry->aabb_center).norm() + s.geometry->aabb_radius);
    return joints + shapes;
}

/// How far the arm's shapes stick out of their link frames' plane (z = 0 in each link frame), m:
/// for a planar arm, whose link frames all lie in z = 0, half the slab its geometry sweeps (the
/// corners of each shape's local AABB, placed in its link frame).
double planeHalfThickness(const ArmCollisionModel& model) {
    double t = 0.0;
    for (const LinkShape& s : model.shapes()) {
        const fcl::AABBd& box = s.geometry->aabb_local;
        for (int corner = 0; corner < 8; ++corner) {
            const Eigen::Vector3d local((corner & 1) ? box.max_.x() : box.min_.x(),
                                        (corner & 2) ? box.max_.y() : box.min_.y(),
                                        (corner & 4) ? box.max_.z() : box.min_.z());
            t = std::max(t, std::abs((s.offset * local).z()));
        }
    }
    return t;
}

std::string pointText(const Eigen::Vector3d& p) {
    return listText({p.x(), p.y(), p.z()});
}

std::string boxText(const Eigen::AlignedBox3d& b) {
    return pointText(b.min()) + " .. " + pointText(b.max());
}

}  // namespace

void Scene::Impl::warnAboutMeshOutOfReach(const ShapeSpec& s, std::size_t obstacle) {
    // A mesh in other units, another up axis (convention) or a wrong pose usually lands where the arm
    // never goes; the scene is still valid (the obstacle just never touches), so this is a warning.
    const Eigen::AlignedBox3d box = world->obstacleBounds(obstacle);
    const Eigen::Vector3d base = chain->base().translation();
    const double reach = reachBound(*chain, world->arm());
    const std::string what = "mesh obstacle \"" + world->obstacleName(obstacle) + "\" (" + s.file + ", convention " +
                             toString(s.convention) + ", bounds " + boxText(box) + ")";
    const std::string hint = "; check its units and scale, its xyz/rpy and its convention (ros or ompl_app)";
    if (box.exteriorDistance(base) > reach) {
        warnings.push_back(s.fileWhere.prefix() + what + " lies wholly outside the arm's reach (" +
                           formatNumber(reach, 4) + " m around the base at " + pointText(base) + ")" + hint);
        return;
    }
    if (armType == ArmType::Planar) {
        const double t = planeHalfThickness(world->arm());
        if (box.min().z() > base.z() + t || box.max().z() < base.z() - t)
            warnings.push_back(s.fileWhere.prefix() + what +
                               " does not cross the planar arm's plane z = " + formatNumber(base.z()) +
                               " (its links reach " + formatNumber(t, 4) + " m off it)" + hint);
    }
}

}  // namespace sensorplan
