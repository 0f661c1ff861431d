/// @file Scene file -> SceneSpec: every key, type, count and range check of environments/README.md.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "SceneSpec.h"
#include "SceneTool.h"
#include "UrdfArm.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/cspace/TaskGroups.h"

namespace sensorplan::scene_detail {

Eigen::Isometry3d parsePose(const Field& xyzField, const Field& rpyField) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (rpyField.defined()) pose.linear() = rpyRotation(rpyField.vector3());
    if (xyzField.defined()) pose.translation() = xyzField.vector3();
    return pose;
}

namespace {

constexpr double kMaxSize = Scene::kMaxSize, kMaxScale = Scene::kMaxScale;
constexpr double kMinResolution = Scene::kMinResolution, kMaxResolution = Scene::kMaxResolution;

using Strings = std::vector<std::string>;

/// A {xyz, rpy} map (both optional).
Eigen::Isometry3d parsePoseMap(const Field& f) {
    f.expectMap({"xyz", "rpy"});
    return parsePose(f.child("xyz"), f.child("rpy"));
}

/// What a shape is for: a link's collision geometry (capsules allowed) or an obstacle.
enum class ShapeUse { Link, Obstacle };

std::string shapeTypes(ShapeUse use) {
    return use == ShapeUse::Link ? "capsule, box, sphere, cylinder, mesh" : "box, cylinder, sphere, mesh";
}

ShapeSpec parseShape(const Field& f, ShapeUse use, const std::filesystem::path& folder) {
    const bool link = use == ShapeUse::Link;
    if (!f.isMap()) f.fail("expected a shape map with a type (" + shapeTypes(use) + "), got " + f.valueText());
    const Field typeField = f.require("type");
    const std::string type = typeField.text();
    ShapeSpec s;
    s.where = f.where();
    if (type == "capsule" && link) {
        s.kind = ShapeSpec::Kind::Capsule;
        f.expectMap({"type", "name", "radius", "from", "to"});
        s.radius = f.require("radius").positiveAtMost(kMaxSize, " m");
        const Field from = f.child("from"), to = f.child("to");
        if (from.defined() != to.defined())
            (from.defined() ? to : from).fail("give both from and to, or neither (joint to next joint)");
        s.hasEnds = from.defined();
        if (s.hasEnds) {
            s.from = from.vector3();
            s.to = to.vector3();
        }
    } else if (type == "box") {
        s.kind = ShapeSpec::Kind::Box;
        f.expectMap({"type", "name", "size", "xyz", "rpy"});
        const Field size = f.require("size");
        size.expectSequence(3);
        for (std::size_t i = 0; i < 3; ++i)
            s.size[static_cast<Eigen::Index>(i)] = size.at(i).positiveAtMost(kMaxSize, " m");
        s.pose = parsePose(f.child("xyz"), f.child("rpy"));
    } else if (type == "sphere") {
        s.kind = ShapeSpec::Kind::Sphere;
        f.expectMap({"type", "name", "radius", "xyz"});
        s.radius = f.require("radius").positiveAtMost(kMaxSize, " m");
        s.pose = parsePose(f.child("xyz"), Field(YAML::Node(), f.where()));
    } else if (type == "cylinder") {
        s.kind = ShapeSpec::Kind::Cylinder;
        f.expectMap({"type", "name", "radius", "length", "xyz", "rpy"});
        s.radius = f.require("radius").positiveAtMost(kMaxSize, " m");
        s.length = f.require("length").positiveAtMost(kMaxSize, " m");
        s.pose = parsePose(f.child("xyz"), f.child("rpy"));
    } else if (type == "mesh") {
        s.kind = ShapeSpec::Kind::Mesh;
        f.expectMap({"type", "name", "file", "scale", "xyz", "rpy", "convention"});
        const Field file = f.require("file");
        const std::string written = file.text();
        if (written.empty()) file.fail("the mesh file name is empty");
        const std::filesystem::path p(written);
        s.file = (p.is_absolute() ? p : folder / p).lexically_normal().string();
        s.fileWhere = file.where();
        const Field scale = f.child("scale");
        if (scale.defined()) {
            if (scale.isSequence()) {
                scale.expectSequence(3);
                for (std::size_t i = 0; i < 3; ++i)
                    s.scale[static_cast<Eigen::Index>(i)] = scale.at(i).positiveAtMost(kMaxScale, "");
            } else {
                s.scale = Eigen::Vector3d::Constant(scale.positiveAtMost(kMaxScale, ""));
            }
        }
        s.pose = parsePose(f.child("xyz"), f.child("rpy"));
        const Field convention = f.child("convention");
        if (convention.defined()) {
            const std::string text = convention.text();
            const auto parsed = parseMeshConvention(text);
            if (!parsed)
                convention.fail("unknown mesh convention \"" + text +
                                "\"; expected ros (coordinates as written, z up: the default) or ompl_app (assimp's "
                                "y-up rotation of Z_UP Collada files, as OMPL.app loads them)");
            s.convention = *parsed;
        }
    } else {
        typeField.fail("unknown shape type \"" + type + "\"; expected one of " + shapeTypes(use));
    }
    const Field name = f.child("name");
    s.name = name.defined() ? name.text() : std::string();
    return s;
}

std::vector<ShapeSpec> parseGeometry(const Field& f, const std::filesystem::path& folder) {
    std::vector<ShapeSpec> out;
    if (!f.defined()) return out;
    if (f.isMap()) {
        out.push_back(parseShape(f, ShapeUse::Link, folder));
        return out;
    }
    const std::size_t n = f.expectSequence();
    for (std::size_t i = 0; i < n; ++i) out.push_back(parseShape(f.at(i), ShapeUse::Link, folder));
    return out;
}

/// limits: [lo, hi] or continuous: true (exactly one, unless @p prismatic, which needs limits).
JointLimits parseLimits(const Field& link, bool prismatic) {
    const Field limits = link.child("limits"), continuous = link.child("continuous");
    const bool isContinuous = continuous.defined() && continuous.boolean();
    if (prismatic && isContinuous) continuous.fail("a prismatic joint cannot be continuous");
    if (isContinuous && limits.defined())
        limits.fail("give either limits: [lo, hi] or continuous: true, not both (got " + limits.valueText() + ")");
    if (isContinuous) return JointLimits::unlimited();
    if (!limits.defined()) {
        Where w = link.where();
        w.field = limits.path();
        w.fail(prismatic ? "missing required field (the joint's travel [lo, hi], m)"
                         : "missing required field (give limits: [lo, hi] in rad, or continuous: true)");
    }
    const std::vector<double> v = limits.numbers(2);
    // OMPL measures the joint space by its extent: from about 1e154 on, hi - lo squared overflows.
    for (std::size_t i = 0; i < 2; ++i)
        if (std::abs(v[i]) > kMaxSize)
            limits.at(i).fail("must be a number of magnitude at most " + formatNumber(kMaxSize) + " (rad or m), got " +
                              formatNumber(v[i]));
    if (v[0] >= v[1]) limits.fail("the lower limit must be below the upper limit, got " + listText(v));
    return JointLimits::bounded(v[0], v[1]);
}

std::string fieldName(const std::string& prefix, std::size_t i) {
    return prefix + std::to_string(i + 1);
}

/// arm.tool on a serial arm: on the last joint's link (its pose is the tool frame, as before tools
/// had geometry) or on the joint named by its link.
void attachSerialTool(SceneSpec& spec) {
    const ToolSpec& t = spec.toolSpec;
    std::size_t link = spec.links.size() - 1;
    std::vector<std::string> names;
    for (const LinkSpec& l : spec.links) names.push_back(l.name);
    if (!t.geometry.empty() && std::find(names.begin(), names.end(), t.name) != names.end())
        t.where.fail("the tool's name \"" + t.name +
                     "\" is a joint's: give the tool a name of its own (tool.name), which contacts name it by");
    if (!t.link.empty()) {
        const auto it = std::find(names.begin(), names.end(), t.link);
        if (it == names.end())
            t.linkWhere.fail("no link \"" + t.link +
                             "\" on the arm (its links, named by their joints: " + namesText(names) + ")");
        link = static_cast<std::size_t>(it - names.begin());
    }
    attachTool(spec, spec.links[link].geometry, Eigen::Isometry3d::Identity(), link + 1 == spec.links.size());
}

void parseArm(const Field& arm, SceneSpec& spec, const std::filesystem::path& folder) {
    if (!arm.isMap()) arm.fail("expected a map, got " + arm.valueText());
    const Field typeField = arm.require("type");
    const std::string type = typeField.text();
    spec.armWhere = arm.where();
    if (type == "planar") {
        spec.arm = ArmType::Planar;
        arm.expectMap({"type", "base", "links", "self_collision"});
    } else if (type == "scara") {
        spec.arm = ArmType::Scara;
        arm.expectMap({"type", "base", "links", "self_collision"});
    } else if (type == "serial") {
        spec.arm = ArmType::Serial;
        arm.expectMap({"type", "base", "joints", "tool", "self_collision"});
    } else if (type == "urdf") {
        spec.arm = ArmType::Serial;  // a serial chain from then on, read from the file
        arm.expectMap(
            {"type", "urdf", "base_link", "tip_link", "srdf", "disabled_collisions", "base", "tool", "self_collision"});
    } else {
        typeField.fail("unknown arm type \"" + type + "\"; expected planar, scara, serial or urdf");
    }
    const Field base = arm.child("base");
    spec.baseWhere = base.defined() ? base.where() : arm.where();
    if (base.defined()) spec.base = parsePoseMap(base);
    if (arm.has("self_collision")) spec.selfCollision = arm.child("self_collision").boolean();
    if (type == "urdf") {
        parseUrdfArm(arm, folder, spec);
        return;
    }

    if (spec.arm == ArmType::Serial) {
        if (arm.has("tool")) spec.toolSpec = parseTool(arm.child("tool"), folder);
        const Field joints = arm.require("joints");
        const std::size_t n = joints.expectSequence();
        for (std::size_t i = 0; i < n; ++i) {
            const Field j = joints.at(i);
            j.expectMap({"name", "type", "axis", "origin", "limits", "continuous", "geometry"});
            LinkSpec l;
            l.where = j.where();
            l.jointName = j.has("name") ? j.child("name").text() : fieldName("joint", i);
            l.name = l.jointName;
            if (j.has("type")) {
                const Field t = j.child("type");
                const std::string jt = t.text();
                if (jt == "prismatic")
                    l.type = JointType::Prismatic;
                else if (jt != "revolute")
                    t.fail("unknown joint type \"" + jt + "\"; expected revolute or prismatic");
            }
            if (j.has("axis")) {
                const Field axis = j.child("axis");
                l.axis = axis.vector3();
                if (l.axis.norm() < 1e-9) axis.fail("the axis has zero length, got " + axis.valueText());
            }
            if (j.has("origin")) l.origin = parsePoseMap(j.child("origin"));
            l.limits = parseLimits(j, l.type == JointType::Prismatic);
            l.geometry = parseGeometry(j.child("geometry"), folder);
            spec.links.push_back(std::move(l));
        }
        if (spec.toolSpec.defined && !spec.links.empty()) attachSerialTool(spec);
        return;
    }

    const Field links = arm.require("links");
    const std::size_t n = spec.arm == ArmType::Scara ? links.expectSequence(4) : links.expectSequence();
    static const char* const kScaraNames[] = {"link1", "link2", "quill", "tool"};
    static const char* const kScaraJoints[] = {"theta1", "theta2", "z", "wrist"};
    for (std::size_t i = 0; i < n; ++i) {
        const Field f = links.at(i);
        const bool hasLength = spec.arm == ArmType::Planar || i < 2;
        const bool prismatic = spec.arm == ArmType::Scara && i == 2;
        if (hasLength)
            f.expectMap({"name", "length", "limits", "continuous", "geometry"});
        else if (prismatic)
            f.expectMap({"name", "limits", "geometry"});
        else
            f.expectMap({"name", "limits", "continuous", "geometry"});
        LinkSpec l;
        l.where = f.where();
        l.type = prismatic ? JointType::Prismatic : JointType::Revolute;
        l.jointName = spec.arm == ArmType::Scara ? kScaraJoints[i] : fieldName("joint", i);
        l.name = f.has("name") ? f.child("name").text()
                               : (spec.arm == ArmType::Scara ? kScaraNames[i] : fieldName("link", i));
        if (hasLength) l.length = f.require("length").positiveAtMost(kMaxSize, " m");
        l.limits = parseLimits(f, prismatic);
        l.geometry = parseGeometry(f.child("geometry"), folder);
        spec.links.push_back(std::move(l));
    }
}

void parseTaskGrid(const Field& g, SceneSpec& spec) {
    g.expectMap({"origin", "center", "cells", "cell_size", "z", "height_tolerance"});
    spec.gridWhere = g.where();
    const Field origin = g.child("origin"), center = g.child("center");
    if (origin.defined() == center.defined()) {
        if (origin.defined()) center.fail("give origin (lower-left corner) or center, not both");
        Where w = g.where();
        w.field += ".origin";
        w.fail("missing required field (the lower-left corner [x, y], or center: [x, y])");
    }
    spec.gridCentred = center.defined();
    spec.gridOrigin = (spec.gridCentred ? center : origin).vector2();
    const Field cells = g.require("cells");
    cells.expectSequence(2);
    spec.gridWidth = static_cast<int>(cells.at(0).integer(1, 1 << 20));
    spec.gridHeight = static_cast<int>(cells.at(1).integer(1, 1 << 20));
    const std::uint64_t n = static_cast<std::uint64_t>(spec.gridWidth) * static_cast<std::uint64_t>(spec.gridHeight);
    if (n > kMaxCoverCells)  // refused here, not after the graph is built
        cells.fail(std::to_string(spec.gridWidth) + " x " + std::to_string(spec.gridHeight) + " = " +
                   std::to_string(n) + " task cells, more than the " + std::to_string(kMaxCoverCells) +
                   " a scene's task grid may have (a cover problem's limit)");
    spec.cellSize = g.require("cell_size").positiveAtMost(kMaxSize, " m");
    if (g.has("z")) spec.planeZ = g.child("z").number();
    if (g.has("height_tolerance")) spec.heightTolerance = g.child("height_tolerance").nonNegative();
}

void parseGraph(const Field& g, SceneSpec& spec) {
    if (!g.isMap()) g.fail("expected a map with a type (sheets or lattice), got " + g.valueText());
    spec.graphWhere = g.where();
    const Field typeField = g.require("type");
    const std::string type = typeField.text();
    if (type == "sheets") {
        spec.graph = SceneGraphType::Sheets;
        g.expectMap(
            {"type", "phi_samples", "outer_ring_fraction", "inner_ring_factor", "inner_edges", "max_joint_step"});
        if (g.has("phi_samples")) spec.sheets.phiSamples = static_cast<int>(g.child("phi_samples").integer(1, 360));
        if (g.has("outer_ring_fraction")) {
            const Field f = g.child("outer_ring_fraction");
            spec.sheets.outerRingFraction = f.nonNegative();
            if (spec.sheets.outerRingFraction > 1.0)
                f.fail("must be in [0, 1], got " + formatNumber(spec.sheets.outerRingFraction));
        }
        if (g.has("inner_ring_factor")) {
            const Field f = g.child("inner_ring_factor");
            spec.sheets.innerRingFactor = f.positive();
            if (spec.sheets.innerRingFactor < 1.0)
                f.fail("must be >= 1, got " + formatNumber(spec.sheets.innerRingFactor));
        }
        if (g.has("inner_edges")) {
            const Field f = g.child("inner_edges");
            const std::string v = f.text();
            if (v == "auto")
                spec.sheets.innerEdges = InnerCrossEdges::Auto;
            else if (v == "always")
                spec.sheets.innerEdges = InnerCrossEdges::Always;
            else if (v == "never")
                spec.sheets.innerEdges = InnerCrossEdges::Never;
            else
                f.fail("expected auto, always or never, got \"" + v + "\"");
        }
        if (g.has("max_joint_step")) spec.sheets.maxJointStep = g.child("max_joint_step").positive();
    } else if (type == "lattice") {
        spec.graph = SceneGraphType::Lattice;
        g.expectMap({"type", "steps", "anchor"});
        if (g.has("anchor")) {
            const Field f = g.child("anchor");
            const std::string v = f.text();
            if (v != "start" && v != "limits") f.fail("expected start or limits, got \"" + v + "\"");
            spec.anchorAtStart = v == "start";
        }
        const Field steps = g.require("steps");
        spec.stepsWhere = steps.where();
        const std::size_t dof = spec.links.size();
        if (steps.isSequence()) {
            steps.expectSequence(dof);
            for (std::size_t i = 0; i < dof; ++i)
                spec.steps.push_back(static_cast<int>(steps.at(i).integer(1, 1 << 20)));
        } else {
            spec.steps.assign(dof, static_cast<int>(steps.integer(2, 1 << 20)));
        }
    } else {
        typeField.fail("unknown graph type \"" + type + "\"; expected sheets or lattice");
    }
}

/// The obstacles named @p c.object into @p c.obstacles. @throws InputError at @p w, after
/// @p what ("no obstacle", or for an SRDF pair "no link ... in FILE, nor an obstacle"), when there is none.
void resolveObstacles(ContactSpec& c, const SceneSpec& spec, const Where& w, const std::string& what) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < spec.obstacles.size(); ++i) {
        if (spec.obstacles[i].name == c.object) c.obstacles.push_back(i);
        names.push_back(spec.obstacles[i].name);
    }
    if (c.obstacles.empty())
        w.fail(what + " named \"" + c.object + "\" in the scene (" +
               (names.empty() ? std::string("it has no obstacles") : "its obstacles: " + namesText(names)) + ")");
}

/// allowed_contacts: [[LINK, OBJECT], ...], and the SRDF's pairs of a link and a scene object.
void parseAllowedContacts(const Field& contacts, SceneSpec& spec) {
    for (ContactSpec& c : spec.allowedContacts)  // from the SRDF: the object's name was no link of the URDF
        resolveObstacles(c, spec, c.where, "no link \"" + c.object + "\" in " + spec.urdfPath + ", nor an obstacle");
    if (!contacts.defined()) return;
    const std::size_t n = contacts.expectSequence();
    for (std::size_t i = 0; i < n; ++i) {
        const Field pair = contacts.at(i);
        pair.expectSequence(2);
        ContactSpec c;
        c.where = pair.where();
        c.link = pair.at(0).text();
        c.object = pair.at(1).text();
        if (std::find(spec.linkNames.begin(), spec.linkNames.end(), c.link) == spec.linkNames.end())
            pair.at(0).fail(
                "no link \"" + c.link + "\" on the arm (" +
                (spec.urdfPath.empty() ? std::string("its links: ") : "the links of " + spec.urdfPath + ": ") +
                namesText(spec.linkNames) + ")");
        resolveObstacles(c, spec, pair.at(1).where(), "no obstacle");
        spec.allowedContacts.push_back(std::move(c));
    }
}

}  // namespace

std::vector<ShapeSpec> parseLinkGeometry(const Field& f, const std::filesystem::path& folder) {
    return parseGeometry(f, folder);
}

Eigen::Matrix3d rpyRotation(const Eigen::Vector3d& rpy) {
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

SceneSpec parseScene(const std::string& text, const std::string& path) {
    const Field root = parseDocument(text, path);
    root.expectMap({"name", "description", "arm", "obstacles", "allowed_contacts", "task_grid", "graph", "motion",
                    "start", "goal", "cover"});
    SceneSpec spec;
    spec.path = path;
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (folder.empty()) folder = ".";

    spec.name = root.has("name") ? root.child("name").text() : std::filesystem::path(path).stem().string();
    if (root.has("description")) spec.description = root.child("description").text();

    parseArm(root.require("arm"), spec, folder);

    const Field obstacles = root.child("obstacles");
    if (obstacles.defined()) {
        const std::size_t n = obstacles.expectSequence();
        for (std::size_t i = 0; i < n; ++i) {
            ShapeSpec s = parseShape(obstacles.at(i), ShapeUse::Obstacle, folder);
            if (s.name.empty()) s.name = obstacles.at(i).path();
            spec.obstacles.push_back(std::move(s));
        }
    }
    if (spec.linkNames.empty())
        for (const LinkSpec& l : spec.links) spec.linkNames.push_back(l.name);
    if (spec.urdfPath.empty() && !spec.toolSpec.geometry.empty()) spec.linkNames.push_back(spec.toolSpec.name);
    parseAllowedContacts(root.child("allowed_contacts"), spec);

    parseTaskGrid(root.require("task_grid"), spec);
    parseGraph(root.require("graph"), spec);

    const Field motion = root.child("motion");
    if (motion.defined()) {
        motion.expectMap({"resolution"});
        if (motion.has("resolution"))
            spec.resolution = motion.child("resolution").between(kMinResolution, kMaxResolution, " (rad or m)");
    }

    const Field start = root.require("start");
    spec.startWhere = start.where();
    spec.start = parseJointsOrState(start, spec);

    const Field goal = root.child("goal");
    if (goal.defined()) parseGoal(goal, spec);
    const Field cover = root.child("cover");
    if (cover.defined()) parseCover(cover, spec);
    return spec;
}

}  // namespace sensorplan::scene_detail
