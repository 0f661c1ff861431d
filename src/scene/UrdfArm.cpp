/// @file URDF (urdfdom) and SRDF (tinyxml2) -> the LinkSpecs of a serial arm; see UrdfArm.h and the
/// "URDF arms" section of environments/README.md.
#include "UrdfArm.h"

#include "MeshUri.h"
#include "SceneTool.h"
#include "UrdfXml.h"

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <vector>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::scene_detail {

namespace {

namespace fs = std::filesystem;

std::string inQuotes(const std::string& s) {
    return "\"" + s + "\"";
}

fs::path resolved(const fs::path& folder, const std::string& written) {
    const fs::path p(written);
    return (p.is_absolute() ? p : folder / p).lexically_normal();
}

/// Collects urdfdom's complaints (console_bridge) instead of printing them.
class MessageCapture : public console_bridge::OutputHandler {
  public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
        if (!messages.empty()) messages += "; ";
        messages += text;
    }
    std::string messages;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const XmlFile& urdf) {
    // console_bridge's handler is global: one URDF at a time.
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    MessageCapture capture;
    console_bridge::useOutputHandler(&capture);
    urdf::ModelInterfaceSharedPtr model;
    try {
        model = urdf::parseURDF(urdf.text);
    } catch (const std::exception& e) {
        capture.messages += (capture.messages.empty() ? "" : "; ") + std::string(e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    if (!model)
        inFile(urdf.path, 0, "")
            .fail("urdfdom cannot read the model: " +
                  (capture.messages.empty() ? std::string("no reason given") : capture.messages) +
                  (urdf.root->Attribute("xmlns:xacro")
                       ? " (the file declares xmlns:xacro: if it is a xacro file, expand it first with `xacro " +
                             fs::path(urdf.path).filename().string() + " > robot.urdf`)"
                       : std::string()));
    return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    return t;
}

Eigen::Vector3d toVector(const urdf::Vector3& v) {
    return Eigen::Vector3d(v.x, v.y, v.z);
}

/// The chain walk of parseUrdfArm: the links, tool and geometry of spec, and the collision-model
/// link every URDF link on the chain belongs to.
class ChainBuilder {
  public:
    ChainBuilder(const XmlFile& urdf, const UrdfLines& lines, const MeshFolders& folders, SceneSpec& spec)
        : urdf_(urdf), lines_(lines), folders_(folders), spec_(spec) {}

    void walk(const urdf::ModelInterface& model, const urdf::Link& base,
              const std::vector<urdf::JointConstSharedPtr>& joints) {
        modelLink_[base.name] = 0;
        linkPose_[base.name] = pending_;
        addCollisions(base, spec_.baseGeometry);
        for (const urdf::JointConstSharedPtr& j : joints) {
            const urdf::Link& child = *model.getLink(j->child_link_name);
            const Eigen::Isometry3d origin = pending_ * toIsometry(j->parent_to_joint_origin_transform);
            if (j->type == urdf::Joint::FIXED) {
                pending_ = origin;
            } else {
                spec_.links.push_back(movingLink(*j, child, origin));
                pending_ = Eigen::Isometry3d::Identity();
            }
            modelLink_[child.name] = spec_.links.size();
            linkPose_[child.name] = pending_;
            addCollisions(child, spec_.links.empty() ? spec_.baseGeometry : spec_.links.back().geometry);
        }
        spec_.tool = pending_;
    }

    /// The collision-model link of URDF link @p name; none for links off the chain.
    std::optional<std::size_t> modelLink(const std::string& name) const {
        const auto it = modelLink_.find(name);
        if (it == modelLink_.end()) return std::nullopt;
        return it->second;
    }

    /// URDF link @p name's frame in its collision-model link's frame (@pre modelLink(name)).
    const Eigen::Isometry3d& linkPose(const std::string& name) const { return linkPose_.at(name); }

  private:
    Where jointWhere(const std::string& name) const {
        const auto it = lines_.joint.find(name);
        return inFile(urdf_.path, it == lines_.joint.end() ? 0 : it->second, "joint " + inQuotes(name));
    }

    /// lower and upper of the joint's <limit>, as written (urdfdom reads a missing one as 0).
    JointLimits boundedLimits(const urdf::Joint& j, const Where& w) const {
        const auto it = lines_.limit.find(j.name);
        const tinyxml2::XMLElement* limit = it == lines_.limit.end() ? nullptr : it->second;
        for (const char* key : {"lower", "upper"})
            if (limit == nullptr || limit->Attribute(key) == nullptr)
                w.fail(std::string("<limit> has no ") + key + " (a revolute or prismatic joint needs both lower and " +
                       "upper; use type=\"continuous\" for a joint without stops)");
        if (!(j.limits->lower < j.limits->upper))
            w.fail("<limit> lower " + formatNumber(j.limits->lower) + " must be below upper " +
                   formatNumber(j.limits->upper));
        return JointLimits::bounded(j.limits->lower, j.limits->upper);
    }

    LinkSpec movingLink(const urdf::Joint& j, const urdf::Link& child, const Eigen::Isometry3d& origin) const {
        const Where w = jointWhere(j.name);
        LinkSpec l;
        l.where = w;
        l.name = child.name;
        l.jointName = j.name;
        l.origin = origin;
        switch (j.type) {
            case urdf::Joint::REVOLUTE:
                l.limits = boundedLimits(j, w);
                break;
            case urdf::Joint::CONTINUOUS:
                l.limits = JointLimits::unlimited();
                break;
            case urdf::Joint::PRISMATIC:
                l.type = JointType::Prismatic;
                l.limits = boundedLimits(j, w);
                break;
            default: {
                static const std::map<int, std::string> kNames = {{urdf::Joint::FLOATING, "floating"},
                                                                  {urdf::Joint::PLANAR, "planar"}};
                const auto it = kNames.find(j.type);
                w.fail("type " + (it == kNames.end() ? std::string("unknown") : it->second) +
                       " is not supported on the chain (only revolute, continuous, prismatic and fixed joints)");
            }
        }
        if (j.mimic)
            w.fail("mimics joint " + inQuotes(j.mimic->joint_name) +
                   "; mimic joints are not supported on the chain (every moving joint is a joint of the arm)");
        l.axis = toVector(j.axis);
        if (!(l.axis.norm() > 1e-9)) w.fail("the axis has zero length");
        return l;
    }

    /// The <collision> shapes of @p link, posed by pending_ (the link's pose in its moving link's frame).
    void addCollisions(const urdf::Link& link, std::vector<ShapeSpec>& out) const {
        const auto lineIt = lines_.collision.find(link.name);
        const std::size_t n = link.collision_array.size();
        for (std::size_t k = 0; k < n; ++k) {
            const urdf::Collision& c = *link.collision_array[k];
            if (!c.geometry) continue;
            const int line = lineIt != lines_.collision.end() && k < lineIt->second.size() ? lineIt->second[k] : 0;
            ShapeSpec s;
            s.where = inFile(urdf_.path, line,
                             "link " + inQuotes(link.name) + (n > 1 ? " <collision> " + std::to_string(k + 1) : ""));
            s.name = !c.name.empty() ? c.name : (n > 1 ? link.name + "#" + std::to_string(k + 1) : link.name);
            s.link = link.name;
            s.pose = pending_ * toIsometry(c.origin);
            switch (c.geometry->type) {
                case urdf::Geometry::SPHERE:
                    s.kind = ShapeSpec::Kind::Sphere;
                    s.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
                    break;
                case urdf::Geometry::BOX:
                    s.kind = ShapeSpec::Kind::Box;
                    s.size = toVector(static_cast<const urdf::Box&>(*c.geometry).dim);
                    break;
                case urdf::Geometry::CYLINDER: {
                    const auto& cyl = static_cast<const urdf::Cylinder&>(*c.geometry);
                    s.kind = ShapeSpec::Kind::Cylinder;
                    s.radius = cyl.radius;
                    s.length = cyl.length;
                    break;
                }
                case urdf::Geometry::MESH: {
                    const auto& mesh = static_cast<const urdf::Mesh&>(*c.geometry);
                    s.kind = ShapeSpec::Kind::Mesh;
                    s.file = meshPath(mesh.filename, folders_, s.where);
                    s.fileWhere = s.where;
                    s.scale = toVector(mesh.scale);
                    break;
                }
            }
            out.push_back(std::move(s));
        }
    }

    const XmlFile& urdf_;
    const UrdfLines& lines_;
    const MeshFolders& folders_;
    SceneSpec& spec_;
    Eigen::Isometry3d pending_ = Eigen::Isometry3d::Identity();  ///< current link in its moving link's frame
    std::map<std::string, std::size_t> modelLink_;
    std::map<std::string, Eigen::Isometry3d> linkPose_;
};

std::vector<std::string> sortedLinkNames(const urdf::ModelInterface& model) {
    std::vector<urdf::LinkSharedPtr> links;
    model.getLinks(links);
    std::vector<std::string> names;
    for (const urdf::LinkSharedPtr& l : links) names.push_back(l->name);
    std::sort(names.begin(), names.end());
    return names;
}

std::string linkNames(const urdf::ModelInterface& model) {
    std::string out;
    for (const std::string& n : sortedLinkNames(model)) out += (out.empty() ? "" : ", ") + n;
    return out;
}

const urdf::Link& requireLink(const urdf::ModelInterface& model, const Field& f, const std::string& file) {
    const std::string name = f.text();
    const urdf::LinkConstSharedPtr link = model.getLink(name);
    if (!link) f.fail("no link " + inQuotes(name) + " in " + file + " (its links: " + linkNames(model) + ")");
    return *link;
}

/// The joints from @p base down to @p tip, base first.
std::vector<urdf::JointConstSharedPtr> chainJoints(const urdf::ModelInterface& model, const urdf::Link& base,
                                                   const urdf::Link& tip, const Field& tipField,
                                                   const std::string& file) {
    std::vector<urdf::JointConstSharedPtr> joints;
    std::string ancestors;
    std::set<std::string> seen{tip.name};
    for (const urdf::Link* l = &tip; l->name != base.name;) {
        const urdf::JointConstSharedPtr j = l->parent_joint;
        if (!j)
            tipField.fail("no chain from base_link " + inQuotes(base.name) + " down to tip_link " + inQuotes(tip.name) +
                          " in " + file + ": " + base.name + " is not among the tip's ancestors (" +
                          (ancestors.empty() ? std::string("none") : ancestors) + ")");
        joints.push_back(j);
        l = model.getLink(j->parent_link_name).get();
        if (l == nullptr)
            tipField.fail("joint " + inQuotes(j->name) + " of " + file + " names a parent link " +
                          inQuotes(j->parent_link_name) + " that does not exist");
        if (!seen.insert(l->name).second)
            tipField.fail("the joints of " + file + " form a cycle through link " + inQuotes(l->name) + " (" +
                          ancestors + "): a URDF is a tree");
        ancestors += (ancestors.empty() ? "" : ", ") + l->name;
    }
    std::reverse(joints.begin(), joints.end());
    return joints;
}

/// Exempts URDF links @p a and @p b from self-collision. @p w places the pair for messages. With
/// @p objects (an SRDF's pairs), one name may be a scene object's instead: the link may touch it
/// (parseScene checks that the scene has such an object).
void disablePair(const std::string& a, const std::string& b, const urdf::ModelInterface& model,
                 const ChainBuilder& chain, const std::string& urdfFile, const Where& w, SceneSpec& spec,
                 bool objects = false) {
    if (objects && (!model.getLink(a) || !model.getLink(b))) {
        const bool aLink = model.getLink(a) != nullptr;
        if (!aLink && !model.getLink(b))
            w.fail("no link " + inQuotes(a) + " nor " + inQuotes(b) + " in " + urdfFile +
                   " (a pair names two links, or a link and a scene object)");
        spec.allowedContacts.push_back({w, aLink ? a : b, aLink ? b : a, {}});
        return;
    }
    for (const std::string& name : {a, b})
        if (!model.getLink(name)) w.fail("no link " + inQuotes(name) + " in " + urdfFile);
    const std::optional<std::size_t> i = chain.modelLink(a), j = chain.modelLink(b);
    if (!i || !j || *i == *j) return;  // off the chain (no geometry here), or one rigid body
    spec.allowedPairs.emplace_back(std::min(*i, *j), std::max(*i, *j));
}

void readSrdf(const Field& f, const fs::path& folder, const urdf::ModelInterface& model, const ChainBuilder& chain,
              const std::string& urdfFile, SceneSpec& spec) {
    XmlFile srdf;
    readXml(resolved(folder, f.text()).string(), "SRDF", f, srdf);
    for (const tinyxml2::XMLElement* e = srdf.root->FirstChildElement("disable_collisions"); e;
         e = e->NextSiblingElement("disable_collisions")) {
        const Where w = inFile(srdf.path, e->GetLineNum(), "<disable_collisions>");
        if (!e->Attribute("link1") || !e->Attribute("link2")) w.fail("needs both link1 and link2");
        disablePair(attribute(e, "link1"), attribute(e, "link2"), model, chain, urdfFile, w, spec, true);
    }
    spec.srdfPath = srdf.path;
    for (const tinyxml2::XMLElement* e = srdf.root->FirstChildElement("group_state"); e;
         e = e->NextSiblingElement("group_state")) {
        NamedState state;
        state.where = inFile(srdf.path, e->GetLineNum(), "<group_state>");
        if (!e->Attribute("name")) state.where.fail("needs a name");
        state.name = attribute(e, "name");
        state.group = attribute(e, "group");
        for (const tinyxml2::XMLElement* j = e->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
            const Where w =
                inFile(srdf.path, j->GetLineNum(), "<group_state name=" + inQuotes(state.name) + "> <joint>");
            double value = 0.0;
            if (!j->Attribute("name") || j->QueryDoubleAttribute("value", &value) != tinyxml2::XML_SUCCESS ||
                !std::isfinite(value))
                w.fail("needs a name and a finite number value, got value=" + inQuotes(attribute(j, "value")));
            state.joints.emplace_back(attribute(j, "name"), value);
        }
        spec.namedStates.push_back(std::move(state));
    }
}

/// arm.tool on a URDF arm: on its link (default tip_link), which must be on the chain.
void attachUrdfTool(const Field& tipField, const ChainBuilder& chain, const urdf::ModelInterface& model,
                    SceneSpec& spec) {
    ToolSpec& t = spec.toolSpec;
    if (t.link.empty()) t.link = tipField.text();
    const std::optional<std::size_t> link = chain.modelLink(t.link);
    if (!link) {
        std::vector<std::string> onChain;
        for (const std::string& n : sortedLinkNames(model))
            if (chain.modelLink(n)) onChain.push_back(n);
        t.linkWhere.fail("no link " + inQuotes(t.link) + " on the chain from " + spec.baseLinkName + " to " +
                         tipField.text() + " (its links: " + namesText(onChain) + ")");
    }
    std::vector<ShapeSpec>& target = *link == 0 ? spec.baseGeometry : spec.links[*link - 1].geometry;
    attachTool(spec, target, chain.linkPose(t.link), *link == spec.links.size());
}

}  // namespace

void parseUrdfArm(const Field& arm, const fs::path& folder, SceneSpec& spec) {
    const Field file = arm.require("urdf");
    XmlFile urdf;
    readXml(resolved(folder, file.text()).string(), "URDF", file, urdf);
    spec.urdfPath = urdf.path;
    const UrdfLines lines = scanUrdf(urdf);
    const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(urdf);

    const Field baseField = arm.require("base_link"), tipField = arm.require("tip_link");
    const urdf::Link& base = requireLink(*model, baseField, urdf.path);
    const urdf::Link& tip = requireLink(*model, tipField, urdf.path);
    const std::vector<urdf::JointConstSharedPtr> joints = chainJoints(*model, base, tip, tipField, urdf.path);

    MeshFolders folders;
    folders.urdf = fs::path(urdf.path).parent_path();
    folders.scene = folder;
    ChainBuilder chain(urdf, lines, folders, spec);
    chain.walk(*model, base, joints);
    if (spec.links.empty())
        tipField.fail("the chain from " + base.name + " to " + tip.name + " in " + urdf.path +
                      " has no revolute, continuous or prismatic joint: nothing moves");
    spec.fixedBaseLink = true;
    spec.baseLinkName = base.name;
    spec.linkNames = sortedLinkNames(*model);

    if (arm.has("tool")) {
        spec.toolSpec = parseTool(arm.child("tool"), folder);
        if (spec.toolSpec.link.empty()) spec.toolSpec.linkWhere = arm.child("tool").where();
        attachUrdfTool(tipField, chain, *model, spec);
        if (!spec.toolSpec.geometry.empty() && model->getLink(spec.toolSpec.name))
            arm.child("tool").fail("the tool's name " + inQuotes(spec.toolSpec.name) + " is a link of " + urdf.path +
                                   ": give the tool a name of its own (tool.name), which contacts name it by");
        if (!spec.toolSpec.geometry.empty()) {
            spec.linkNames.push_back(spec.toolSpec.name);
            std::sort(spec.linkNames.begin(), spec.linkNames.end());
        }
    }
    if (arm.has("srdf")) readSrdf(arm.child("srdf"), folder, *model, chain, urdf.path, spec);
    const Field disabled = arm.child("disabled_collisions");
    if (disabled.defined()) {
        const std::size_t n = disabled.expectSequence();
        for (std::size_t i = 0; i < n; ++i) {
            const Field pair = disabled.at(i);
            pair.expectSequence(2);
            disablePair(pair.at(0).text(), pair.at(1).text(), *model, chain, urdf.path, pair.where(), spec);
        }
    }
}

}  // namespace sensorplan::scene_detail
