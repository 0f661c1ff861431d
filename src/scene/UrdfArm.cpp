/// @file URDF (urdfdom) and SRDF (tinyxml2) -> the LinkSpecs of a serial arm; see UrdfArm.h and the
/// "URDF arms" section of environments/README.md.
#include "UrdfArm.h"

#include "MeshUri.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::scene_detail {

namespace {

namespace fs = std::filesystem;

std::string inQuotes(const std::string& s) {
    return "\"" + s + "\"";
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// A place in a URDF or SRDF file: "FILE:LINE: WHAT: ".
Where inFile(const std::string& file, int line, const std::string& what) {
    Where w;
    w.file = file;
    w.line = line;
    w.field = what;
    return w;
}

fs::path resolved(const fs::path& folder, const std::string& written) {
    const fs::path p(written);
    return (p.is_absolute() ? p : folder / p).lexically_normal();
}

/// The largest URDF or SRDF file read: far above any robot's description (a UR5's is 20 kB), far
/// below what would exhaust memory.
constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;

/// An XML file read with tinyxml2, which knows the line of every element (for messages).
struct XmlFile {
    std::string path;
    std::string text;
    tinyxml2::XMLDocument doc;
    const tinyxml2::XMLElement* root = nullptr;
};

/// The first element under @p root, in document order, of the xacro namespace (<xacro:include>, ...).
/// A walk without recursion: the file's nesting depth is the user's.
const tinyxml2::XMLElement* firstXacroElement(const tinyxml2::XMLElement* root) {
    for (const tinyxml2::XMLElement* e = root; e;) {
        if (std::strncmp(e->Name(), "xacro:", 6) == 0) return e;
        if (const tinyxml2::XMLElement* child = e->FirstChildElement()) {
            e = child;
            continue;
        }
        while (e != root && !e->NextSiblingElement()) e = e->Parent()->ToElement();
        e = e == root ? nullptr : e->NextSiblingElement();
    }
    return nullptr;
}

/// Refuses a xacro file (a macro file ROS expands into a URDF or SRDF; urdfdom reads only the
/// expansion): by its name ending in .xacro (@p doc null), or by an <xacro:...> element. A root
/// declaring xmlns:xacro alone is no sign: expanded files often keep it (Kinova's kinova.urdf).
void refuseXacro(const std::string& path, const std::string& kind, const tinyxml2::XMLDocument* doc) {
    std::string why;
    int line = 0;
    if (doc == nullptr) {
        if (fs::path(path).extension() == ".xacro") why = "its name ends in .xacro";
    } else if (const tinyxml2::XMLElement* root = doc->RootElement()) {
        if (const tinyxml2::XMLElement* x = firstXacroElement(root)) {
            why = "it has a <" + std::string(x->Name()) + "> element";
            line = x->GetLineNum();
        }
    }
    if (why.empty()) return;
    // arm.urdf.xacro -> arm.urdf, arm.xacro -> arm.urdf; never the file itself (arm.urdf -> arm-expanded.urdf).
    const fs::path name = fs::path(path).filename(), stem = name.stem();
    const std::string ext = "." + lower(kind);
    std::string expanded = stem.extension() == ext ? stem.string() : stem.string() + ext;
    if (expanded == name.string()) expanded = stem.string() + "-expanded" + ext;
    inFile(path, line, "")
        .fail("this is a xacro file (" + why + "), not a " + kind + ": expand it first with ROS's xacro tool, `xacro " +
              fs::path(path).filename().string() + " > " + expanded + "`, and name the expanded file in the scene");
}

/// Reads @p path (a @p kind file, named by the scene field @p from) and checks that its root is <robot>.
void readXml(const std::string& path, const std::string& kind, const Field& from, XmlFile& out) {
    out.path = path;
    // What the file is, before reading it: /dev/zero or a pipe would be read forever.
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st))
        from.fail("cannot open the " + kind + " file " + path + ": " +
                  (ec ? ec.message() : std::string("No such file or directory")));
    if (fs::is_directory(st)) from.fail("the " + kind + " file " + path + " is a folder");
    if (!fs::is_regular_file(st))
        from.fail("the " + kind + " file " + path + " is not a regular file (a FIFO, device or socket)");
    const std::uintmax_t bytes = fs::file_size(path, ec);
    if (!ec && bytes > kMaxUrdfBytes)
        from.fail("the " + kind + " file " + path + " has " + std::to_string(bytes) + " bytes, more than any " + kind +
                  " file sensorplan reads (at most " + std::to_string(kMaxUrdfBytes) + ")");
    refuseXacro(path, kind, nullptr);
    std::ifstream in(path, std::ios::binary);
    if (!in) from.fail("cannot open the " + kind + " file " + path + ": " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) from.fail("cannot read the " + kind + " file " + path);
    out.text = text.str();
    if (out.doc.Parse(out.text.c_str(), out.text.size()) != tinyxml2::XML_SUCCESS)
        inFile(path, out.doc.ErrorLineNum(), "").fail("malformed XML: " + std::string(out.doc.ErrorStr()));
    refuseXacro(path, kind, &out.doc);
    out.root = out.doc.RootElement();
    if (out.root == nullptr || std::string(out.root->Name()) != "robot")
        inFile(path, out.root ? out.root->GetLineNum() : 0, "")
            .fail("the root element is <" + std::string(out.root ? out.root->Name() : "") + ">, expected <robot>");
}

std::string attribute(const tinyxml2::XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    return v ? v : "";
}

// ---- the numbers of a URDF, checked as written (urdfdom reads "1e400" as inf and "nan" as NaN)

/// The largest magnitude of a coordinate, angle or joint limit in a URDF: the scene files' bound.
constexpr double kMaxUrdfCoordinate = Field::kMaxCoordinate;

/// The @p count numbers of attribute @p key of @p e, or none when the attribute is absent (urdfdom's
/// default applies). @p what names the element for messages ("joint \"j1\" <origin>").
std::vector<double> urdfNumbers(const XmlFile& urdf, const tinyxml2::XMLElement* e, const std::string& what,
                                const char* key, std::size_t count) {
    const char* text = e->Attribute(key);
    if (text == nullptr) return {};
    const Where w = inFile(urdf.path, e->GetLineNum(), what + " " + key);
    std::vector<double> out;
    std::istringstream words(text);
    for (std::string word; words >> word;) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end != word.c_str() + word.size())
            w.fail("expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
                   inQuotes(quotedPrefix(text, 80)));
        out.push_back(v);
    }
    if (out.size() != count)
        w.fail("expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
               inQuotes(quotedPrefix(text, 80)));
    return out;
}

/// The i-th of @p n values, for messages: "" for one value, "[i]" for several.
std::string component(std::size_t i, std::size_t n) {
    return n == 1 ? "" : "[" + std::to_string(i) + "]";
}

/// Attribute @p key of @p e: @p count finite numbers of magnitude at most @p most.
std::vector<double> boundedNumbers(const XmlFile& urdf, const tinyxml2::XMLElement* e, const std::string& what,
                                   const char* key, std::size_t count, double most, const std::string& unit) {
    const std::vector<double> v = urdfNumbers(urdf, e, what, key, count);
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!(std::abs(v[i]) <= most))
            inFile(urdf.path, e->GetLineNum(), what + " " + key + component(i, count))
                .fail("must be a finite number of magnitude at most " + formatNumber(most) + unit + ", got " +
                      formatNumber(v[i]));
    return v;
}

/// Attribute @p key of @p e: @p count positive numbers of at most @p most.
void positiveNumbers(const XmlFile& urdf, const tinyxml2::XMLElement* e, const std::string& what, const char* key,
                     std::size_t count, double most, const std::string& unit) {
    const std::vector<double> v = urdfNumbers(urdf, e, what, key, count);
    for (std::size_t i = 0; i < v.size(); ++i)
        if (!(v[i] > 0.0 && v[i] <= most))
            inFile(urdf.path, e->GetLineNum(), what + " " + key + component(i, count))
                .fail("must be a positive number of at most " + formatNumber(most) + unit + ", got " +
                      formatNumber(v[i]));
}

/// An <origin xyz rpy> child of @p parent, if any.
void checkOrigin(const XmlFile& urdf, const tinyxml2::XMLElement* parent, const std::string& owner) {
    const tinyxml2::XMLElement* origin = parent->FirstChildElement("origin");
    if (origin == nullptr) return;
    boundedNumbers(urdf, origin, owner + " <origin>", "xyz", 3, kMaxUrdfCoordinate, " m");
    boundedNumbers(urdf, origin, owner + " <origin>", "rpy", 3, kMaxUrdfCoordinate, " rad");
}

/// The numbers of a <joint> that sensorplan uses (origin, axis, limits), each finite and in range.
/// The axis only where urdfdom reads it: a fixed or floating joint's <axis> (Kinova's descriptions
/// write "0 0 0" there) is ignored, as ROS ignores it.
void checkJointNumbers(const XmlFile& urdf, const tinyxml2::XMLElement* joint, const std::string& name) {
    const std::string owner = "joint " + inQuotes(name);
    checkOrigin(urdf, joint, owner);
    const std::string type = attribute(joint, "type");
    const bool moves = type != "fixed" && type != "floating";
    if (const tinyxml2::XMLElement* axis = moves ? joint->FirstChildElement("axis") : nullptr) {
        const std::vector<double> v = boundedNumbers(urdf, axis, owner + " <axis>", "xyz", 3, kMaxUrdfCoordinate, "");
        if (!v.empty() && !(Eigen::Vector3d(v[0], v[1], v[2]).norm() > 1e-9))
            inFile(urdf.path, axis->GetLineNum(), owner + " <axis> xyz")
                .fail("the axis has zero length, got " + inQuotes(quotedPrefix(axis->Attribute("xyz"), 80)));
    }
    if (const tinyxml2::XMLElement* limit = joint->FirstChildElement("limit")) {
        for (const char* key : {"lower", "upper"})
            boundedNumbers(urdf, limit, owner + " <limit>", key, 1, kMaxUrdfCoordinate, " (rad or m)");
        for (const char* key : {"velocity", "effort"}) {
            const std::vector<double> v = urdfNumbers(urdf, limit, owner + " <limit>", key, 1);
            if (!v.empty() && !(v[0] >= 0.0 && v[0] <= std::numeric_limits<double>::max()))
                inFile(urdf.path, limit->GetLineNum(), owner + " <limit> " + key)
                    .fail("must be a finite number >= 0, got " + formatNumber(v[0]));
        }
    }
}

/// The numbers of a link's <collision> elements (origin, shape sizes, mesh scale), each finite and
/// in the scene files' ranges (<visual> and <inertial> are not read).
void checkCollisionNumbers(const XmlFile& urdf, const tinyxml2::XMLElement* link, const std::string& name) {
    int n = 0, k = 0;
    for (const tinyxml2::XMLElement* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision"))
        ++n;
    for (const tinyxml2::XMLElement* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
        ++k;
        const std::string owner = "link " + inQuotes(name) + " <collision>" + (n > 1 ? " " + std::to_string(k) : "");
        checkOrigin(urdf, c, owner);
        const tinyxml2::XMLElement* geometry = c->FirstChildElement("geometry");
        if (geometry == nullptr) continue;
        if (const tinyxml2::XMLElement* box = geometry->FirstChildElement("box"))
            positiveNumbers(urdf, box, owner + " <box>", "size", 3, Scene::kMaxSize, " m");
        if (const tinyxml2::XMLElement* sphere = geometry->FirstChildElement("sphere"))
            positiveNumbers(urdf, sphere, owner + " <sphere>", "radius", 1, Scene::kMaxSize, " m");
        if (const tinyxml2::XMLElement* cylinder = geometry->FirstChildElement("cylinder"))
            for (const char* key : {"radius", "length"})
                positiveNumbers(urdf, cylinder, owner + " <cylinder>", key, 1, Scene::kMaxSize, " m");
        if (const tinyxml2::XMLElement* mesh = geometry->FirstChildElement("mesh"))
            positiveNumbers(urdf, mesh, owner + " <mesh>", "scale", 3, Scene::kMaxScale, "");
    }
}

/// Where each <link> and <joint> of a URDF sits, and the joints' <limit> elements.
struct UrdfLines {
    std::map<std::string, int> link, joint;
    std::map<std::string, std::vector<int>> collision;  ///< per link, one per <collision>
    std::map<std::string, const tinyxml2::XMLElement*> limit;
};

UrdfLines scanUrdf(const XmlFile& urdf) {
    UrdfLines lines;
    for (const tinyxml2::XMLElement* e = urdf.root->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
        const std::string name = attribute(e, "name");
        lines.link[name] = e->GetLineNum();
        checkCollisionNumbers(urdf, e, name);
        for (const tinyxml2::XMLElement* c = e->FirstChildElement("collision"); c;
             c = c->NextSiblingElement("collision"))
            lines.collision[name].push_back(c->GetLineNum());
    }
    std::map<std::string, std::string> parentJoint;  // child link -> the first joint naming it
    for (const tinyxml2::XMLElement* e = urdf.root->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
        const std::string name = attribute(e, "name"), type = attribute(e, "type");
        lines.joint[name] = e->GetLineNum();
        // urdfdom keeps whichever of two parent joints sorts last: refuse it, whatever the names.
        const tinyxml2::XMLElement* child = e->FirstChildElement("child");
        const std::string link = child ? attribute(child, "link") : "";
        if (child && !parentJoint.emplace(link, name).second)
            inFile(urdf.path, e->GetLineNum(), "joint " + inQuotes(name))
                .fail("link " + inQuotes(link) + " already has the parent joint " + inQuotes(parentJoint[link]) +
                      ": a link has one parent (a URDF is a tree)");
        checkJointNumbers(urdf, e, name);
        const tinyxml2::XMLElement* limit = e->FirstChildElement("limit");
        lines.limit[name] = limit;
        // urdfdom refuses these without saying which file; say it here, with the line.
        if ((type == "revolute" || type == "prismatic") && limit == nullptr)
            inFile(urdf.path, e->GetLineNum(), "joint " + inQuotes(name))
                .fail("a " + type + " joint needs <limit lower=\"...\" upper=\"...\"/> (no <limit> given)");
    }
    return lines;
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
};

std::string linkNames(const urdf::ModelInterface& model) {
    std::vector<urdf::LinkSharedPtr> links;
    model.getLinks(links);
    std::vector<std::string> names;
    for (const urdf::LinkSharedPtr& l : links) names.push_back(l->name);
    std::sort(names.begin(), names.end());
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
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

/// Exempts URDF links @p a and @p b from self-collision. @p w places the pair for messages.
void disablePair(const std::string& a, const std::string& b, const urdf::ModelInterface& model,
                 const ChainBuilder& chain, const std::string& urdfFile, const Where& w, SceneSpec& spec) {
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
        disablePair(attribute(e, "link1"), attribute(e, "link2"), model, chain, urdfFile, w, spec);
    }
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
