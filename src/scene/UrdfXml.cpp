/// @file See UrdfXml.h.
#include "UrdfXml.h"

#include <Eigen/Core>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"
#include "sensorplan/scene/Scene.h"

namespace sensorplan::scene_detail {

namespace fs = std::filesystem;

namespace {

std::string inQuotes(const std::string& s) {
    return "\"" + s + "\"";
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

/// A place in a URDF or SRDF file: "FILE:LINE: WHAT: ".
Where inFile(const std::string& file, int line, const std::string& what) {
    Where w;
    w.file = file;
    w.line = line;
    w.field = what;
    return w;
}

namespace {

/// The largest URDF or SRDF file read: far above any robot's description (a UR5's is 20 kB), far
/// below what would exhaust memory.
constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;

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

}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace sensorplan::scene_detail
