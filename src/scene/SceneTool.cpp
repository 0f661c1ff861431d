/// @file arm.tool, goal, cover and SRDF named states of a scene file; see SceneTool.h and
/// environments/README.md ("Tools", "Goals", "Cover").
#include "SceneTool.h"

#include <cmath>
#include <cstdlib>

#include "sensorplan/core/Text.h"

namespace sensorplan::scene_detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// orientation: {rpy: [r, p, y]} or {axis: [x, y, z]}, with @p tolerance's angle (required).
ToolOrientation parseOrientation(const Field& orientation, const Field& tolerance, const Where& toleranceAt) {
    if (!orientation.isMap())
        orientation.fail("expected {rpy: [roll, pitch, yaw]} or {axis: [x, y, z]}, got " + orientation.valueText());
    orientation.expectMap({"rpy", "axis"});
    const Field rpy = orientation.child("rpy"), axis = orientation.child("axis");
    if (rpy.defined() == axis.defined()) {
        if (rpy.defined()) axis.fail("give rpy (the whole tool frame) or axis (its z axis only), not both");
        orientation.fail(
            "expected rpy: [roll, pitch, yaw] (the tool frame's rotation) or axis: [x, y, z] (where "
            "the tool's z axis points)");
    }
    ToolOrientation o;
    if (rpy.defined()) {
        o.kind = ToolOrientation::Kind::Rotation;
        o.rotation = rpyRotation(rpy.vector3());
    } else {
        o.kind = ToolOrientation::Kind::Axis;
        const Eigen::Vector3d a = axis.vector3();
        if (!(a.norm() > 1e-9)) axis.fail("the axis has zero length, got " + listText({a.x(), a.y(), a.z()}));
        o.axis = a.normalized();
    }
    const Field angle = tolerance.defined() ? tolerance.child("angle") : tolerance;
    if (!angle.defined()) {
        Where w = toleranceAt;
        w.field += ".angle";
        w.fail("missing required field (the angle, rad, by which the tool may turn away from the orientation)");
    }
    o.angle = angle.between(0.0, kPi, " rad");
    return o;
}

bool looksNumeric(const std::string& text) {
    if (text.empty()) return false;
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    if (end != nullptr && *end == '\0') return true;
    std::string lower;
    for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* s : {".nan", ".inf", "-.inf", "+.inf"})
        if (lower == s) return true;
    return false;
}

/// The joint values of SRDF state @p f.text(): the first <group_state> of that name that gives a
/// value to every joint of the chain (values for other joints, a hand's, are ignored).
Eigen::VectorXd namedState(const Field& f, const SceneSpec& spec) {
    const std::string name = f.text();
    if (spec.srdfPath.empty())
        f.fail("\"" + name + "\" is no joint list; a named state (an SRDF <group_state>) needs arm.srdf, and " +
               (spec.urdfPath.empty() ? std::string("only a urdf arm has one") : "this arm has none"));
    std::vector<std::string> names;
    std::string missing;
    for (const NamedState& s : spec.namedStates) {
        names.push_back(s.name);
        if (s.name != name) continue;
        Eigen::VectorXd q(static_cast<Eigen::Index>(spec.links.size()));
        bool complete = true;
        for (std::size_t i = 0; i < spec.links.size() && complete; ++i) {
            complete = false;
            for (const auto& [joint, value] : s.joints)
                if (joint == spec.links[i].jointName) {
                    q[static_cast<Eigen::Index>(i)] = value;
                    complete = true;
                }
            if (!complete && missing.empty())
                missing =
                    s.where.prefix() + "group \"" + s.group + "\" gives no value for joint " + spec.links[i].jointName;
        }
        if (complete) return q;
    }
    if (!missing.empty())
        f.fail("SRDF state \"" + name + "\" does not give every joint of the chain (" + missing + ")");
    f.fail("no SRDF state \"" + name + "\" in " + spec.srdfPath +
           " (its group states: " + (names.empty() ? std::string("none") : namesText(names)) + ")");
}

}  // namespace

std::string namesText(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

Eigen::VectorXd parseJoints(const Field& f, const std::vector<LinkSpec>& links) {
    const std::size_t dof = links.size();
    if (f.isSequence() && f.expectSequence() != dof) {
        std::string names;
        for (const LinkSpec& l : links) names += (names.empty() ? "" : ", ") + l.jointName;
        f.fail("expected " + std::to_string(dof) + " values, one per joint (" + names + "), got " + f.valueText());
    }
    const std::vector<double> v = f.numbers(dof);
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::VectorXd parseJointsOrState(const Field& f, const SceneSpec& spec) {
    if (f.isScalar() && !looksNumeric(f.text())) return namedState(f, spec);
    return parseJoints(f, spec.links);
}

ToolSpec parseTool(const Field& f, const std::filesystem::path& folder) {
    f.expectMap({"name", "link", "xyz", "rpy", "tip", "geometry"});
    ToolSpec t;
    t.defined = true;
    t.where = f.where();
    if (f.has("name")) {
        t.name = f.child("name").text();
        if (t.name.empty()) f.child("name").fail("the tool's name is empty");
    }
    if (f.has("link")) {
        t.link = f.child("link").text();
        t.linkWhere = f.child("link").where();
    }
    t.pose = parsePose(f.child("xyz"), f.child("rpy"));
    const Field tip = f.child("tip");
    if (tip.defined()) {
        t.hasTip = true;
        t.tip = tip.vector3();
        t.tipWhere = tip.where();
    }
    t.geometry = parseLinkGeometry(f.child("geometry"), folder);
    for (const ShapeSpec& s : t.geometry)
        if (s.kind == ShapeSpec::Kind::Capsule && !s.hasEnds)
            s.where.fail("a tool's capsule has no default axis: give from: [x, y, z] and to: [x, y, z] (tool frame)");
    return t;
}

void attachTool(SceneSpec& spec, std::vector<ShapeSpec>& target, const Eigen::Isometry3d& linkPose, bool last) {
    ToolSpec& t = spec.toolSpec;
    const Eigen::Isometry3d frame = linkPose * t.pose;
    for (std::size_t k = 0; k < t.geometry.size(); ++k) {
        ShapeSpec s = t.geometry[k];
        s.pose = frame * s.pose;
        s.from = frame * s.from;
        s.to = frame * s.to;
        s.link = t.name;
        if (s.name.empty()) s.name = t.geometry.size() == 1 ? t.name : t.name + "#" + std::to_string(k + 1);
        target.push_back(std::move(s));
    }
    if (last) {
        spec.tool = frame;
    } else if (t.hasTip) {
        t.tipWhere.fail("the tip is the task point, which moves with the chain's last joint; link \"" + t.link +
                        "\" does not (fix the tool to the last link, or leave tip out)");
    }
}

void parseGoal(const Field& goal, SceneSpec& spec) {
    goal.expectMap({"point", "joints", "state", "orientation", "tolerance"});
    spec.goalWhere = goal.where();
    const Field point = goal.child("point"), joints = goal.child("joints"), state = goal.child("state");
    const int given = int(point.defined()) + int(joints.defined()) + int(state.defined());
    if (given != 1) {
        if (given > 1) goal.fail("give one of point (a task point), joints (a configuration) or state (an SRDF state)");
        goal.fail(
            "expected point: [x, y] (a task point), joints: [...] (a configuration) or state: NAME (an SRDF "
            "group state)");
    }
    const Field orientation = goal.child("orientation"), tolerance = goal.child("tolerance");
    if (!point.defined()) {
        if (orientation.defined() || tolerance.defined())
            (orientation.defined() ? orientation : tolerance)
                .fail("orientation and tolerance belong to a point goal (a configuration fixes the tool's pose)");
        spec.goal = SceneGoal::Kind::Joints;
        spec.goalJoints = joints.defined() ? parseJoints(joints, spec.links) : namedState(state, spec);
        spec.goalWhere = (joints.defined() ? joints : state).where();
        return;
    }
    spec.goal = SceneGoal::Kind::TaskPoint;
    spec.goalWhere = point.where();
    if (point.isSequence() && point.expectSequence() == 3) {
        const Eigen::Vector3d p = point.vector3();
        spec.goalPoint = p.head<2>();
        spec.goalHasZ = true;
        spec.goalZ = p.z();
    } else {
        spec.goalPoint = point.vector2();
    }
    if (tolerance.defined()) {
        if (!tolerance.isMap()) tolerance.fail("expected {position: m, angle: rad}, got " + tolerance.valueText());
        tolerance.expectMap({"position", "angle"});
        if (tolerance.has("position"))
            spec.goalPositionTolerance = tolerance.child("position").positiveAtMost(Scene::kMaxSize, " m");
        if (tolerance.has("angle") && !orientation.defined())
            tolerance.child("angle").fail("an angle tolerance needs an orientation (goal.orientation)");
    }
    if (orientation.defined()) {
        Where at = goal.where();
        at.field += ".tolerance";
        spec.goalOrientation = parseOrientation(orientation, tolerance, tolerance.defined() ? tolerance.where() : at);
        spec.goalOrientationWhere = orientation.where();
    }
}

void parseCover(const Field& cover, SceneSpec& spec) {
    if (!cover.isMap()) cover.fail("expected {orientation: {axis: [x, y, z]}, tolerance: {angle: rad}}");
    cover.expectMap({"orientation", "tolerance"});
    spec.coverWhere = cover.where();
    const Field tolerance = cover.child("tolerance");
    if (tolerance.defined()) {
        if (!tolerance.isMap()) tolerance.fail("expected {angle: rad}, got " + tolerance.valueText());
        tolerance.expectMap({"angle"});
    }
    Where at = cover.where();
    at.field += ".tolerance";
    spec.coverOrientation =
        parseOrientation(cover.require("orientation"), tolerance, tolerance.defined() ? tolerance.where() : at);
}

}  // namespace sensorplan::scene_detail
