#include "MeshUri.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <system_error>
#include <vector>

namespace sensorplan::scene_detail {

namespace {

namespace fs = std::filesystem;

std::string inQuotes(const std::string& s) {
    return "\"" + s + "\"";
}

/// The entries of the colon-separated list in environment variable @p variable.
std::vector<std::string> pathList(const char* variable) {
    std::vector<std::string> out;
    const char* env = std::getenv(variable);
    std::string rest = env ? env : "";
    while (!rest.empty()) {
        const std::size_t colon = rest.find(':');
        const std::string entry = rest.substr(0, colon);
        if (!entry.empty()) out.push_back(entry);
        rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    }
    return out;
}

/// fs::is_directory without the throw: a symbolic link loop or an unreadable folder is no folder.
bool isFolder(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
}

bool isFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

/// The <name> of the package.xml @p file ("" when it has none or is no XML).
std::string packageName(const fs::path& file) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS) return "";
    const tinyxml2::XMLElement* root = doc.RootElement();
    const tinyxml2::XMLElement* name = root ? root->FirstChildElement("name") : nullptr;
    const char* text = name ? name->GetText() : nullptr;
    std::string out = text ? text : "";
    out.erase(0, out.find_first_not_of(" \t\r\n"));
    out.erase(out.find_last_not_of(" \t\r\n") + 1);
    return out;
}

/// How deep below a ROS_PACKAGE_PATH entry packages are looked for, and how many folders at most:
/// a workspace's src/ holds packages a few levels down; a path entry of / must not walk the disk.
constexpr int kMaxRosDepth = 8;
constexpr std::size_t kMaxRosFolders = 20000;

/// Package @p name under the ROS_PACKAGE_PATH entry @p folder as ROS 1's rospack finds it: the
/// folder itself or a folder below it holding a package.xml whose <name> is @p name. A package's
/// folder is not searched further, nor are hidden folders and those holding CATKIN_IGNORE or
/// rospack_nosubdirs; sub-folders are taken in name order. @p budget counts the folders visited.
std::optional<fs::path> rosPackage(const fs::path& folder, const std::string& name, int depth, std::size_t& budget) {
    if (budget == 0 || !isFolder(folder)) return std::nullopt;
    --budget;
    if (isFile(folder / "package.xml")) {
        if (packageName(folder / "package.xml") == name) return folder;
        return std::nullopt;
    }
    if (depth >= kMaxRosDepth || isFile(folder / "CATKIN_IGNORE") || isFile(folder / "rospack_nosubdirs"))
        return std::nullopt;
    std::vector<fs::path> children;
    std::error_code ec;
    for (fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
         it.increment(ec))
        if (it->path().filename().string().rfind('.', 0) != 0 && isFolder(it->path())) children.push_back(it->path());
    std::sort(children.begin(), children.end());
    for (const fs::path& child : children)
        if (std::optional<fs::path> found = rosPackage(child, name, depth + 1, budget)) return found;
    return std::nullopt;
}

/// The folder of package @p name: NAME/ inside a SENSORPLAN_PACKAGE_PATH entry (or such an entry
/// itself named NAME), then a package of that name on ROS_PACKAGE_PATH (rosPackage), then NAME/ in
/// the scene's folder or the URDF's folder (or these folders named NAME), then an ancestor of the
/// URDF's folder named NAME.
fs::path findPackage(const std::string& name, const std::string& uri, const MeshFolders& folders, const Where& w) {
    if (name == "." || name == "..")
        w.fail("malformed mesh URI " + inQuotes(uri) + ": " + inQuotes(name) +
               " is no package name (expected package://NAME/PATH)");
    std::vector<fs::path> search;
    for (const std::string& entry : pathList("SENSORPLAN_PACKAGE_PATH")) search.emplace_back(entry);
    auto inFolder = [&name](const fs::path& f) -> std::optional<fs::path> {
        if (isFolder(f / name)) return f / name;
        if (f.lexically_normal().filename() == name && isFolder(f)) return f;
        return std::nullopt;
    };
    for (const fs::path& f : search)
        if (const std::optional<fs::path> found = inFolder(f)) return *found;
    const std::vector<std::string> ros = pathList("ROS_PACKAGE_PATH");
    for (const std::string& entry : ros) {
        std::size_t budget = kMaxRosFolders;
        if (const std::optional<fs::path> found = rosPackage(entry, name, 0, budget)) return *found;
    }
    for (const fs::path& f : {folders.scene, folders.urdf}) {
        search.push_back(f);
        if (const std::optional<fs::path> found = inFolder(f)) return *found;
    }
    std::error_code ec;
    const fs::path urdfFolder = fs::absolute(folders.urdf, ec).lexically_normal();
    if (!ec)
        for (fs::path f = urdfFolder; f.has_relative_path(); f = f.parent_path())
            if (f.filename() == name) return f;
    std::string searched, rosSearched;
    std::vector<std::string> named;  // each folder once; a file named without a folder is in "."
    for (const fs::path& f : search) {
        const std::string n = f.empty() ? std::string(".") : f.string();
        if (std::find(named.begin(), named.end(), n) != named.end()) continue;
        named.push_back(n);
        searched += (searched.empty() ? "" : ", ") + n;
    }
    for (const std::string& f : ros) rosSearched += (rosSearched.empty() ? "" : ", ") + f;
    w.fail("unknown package " + inQuotes(name) + " in " + inQuotes(uri) + ": no folder " + name +
           "/ in SENSORPLAN_PACKAGE_PATH, the scene's or the URDF's folder (searched " + searched + "), " +
           (ros.empty() ? std::string("ROS_PACKAGE_PATH is not set")
                        : "no package.xml naming " + name + " on ROS_PACKAGE_PATH (" + rosSearched + ")") +
           ", and no folder above the URDF is named " + name);
}

fs::path resolved(const fs::path& folder, const std::string& written) {
    const fs::path p(written);
    return (p.is_absolute() ? p : folder / p).lexically_normal();
}

}  // namespace

std::string meshPath(const std::string& uri, const MeshFolders& folders, const Where& w) {
    static const std::string kPackage = "package://", kFile = "file://";
    fs::path path;
    if (uri.rfind(kPackage, 0) == 0) {
        const std::string rest = uri.substr(kPackage.size());
        const std::size_t slash = rest.find('/');
        if (slash == 0 || slash == std::string::npos || slash + 1 == rest.size())
            w.fail("malformed mesh URI " + inQuotes(uri) + " (expected package://NAME/PATH)");
        path = findPackage(rest.substr(0, slash), uri, folders, w) / rest.substr(slash + 1);
    } else if (uri.rfind(kFile, 0) == 0) {
        path = resolved(folders.urdf, uri.substr(kFile.size()));
    } else if (uri.find("://") != std::string::npos) {
        w.fail("unsupported mesh URI " + inQuotes(uri) + " (use a file name, file:// or package://)");
    } else {
        path = resolved(folders.urdf, uri);
    }
    path = path.lexically_normal();
    // The non-throwing status: a symbolic link loop (ELOOP) is the user's file, not our bug.
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
        w.fail("mesh file " + inQuotes(uri) + ": cannot open " + path.string() + ": " + ec.message());
    if (!fs::exists(st)) w.fail("mesh file " + inQuotes(uri) + " not found (looked for " + path.string() + ")");
    if (fs::is_directory(st)) w.fail("mesh file " + inQuotes(uri) + ": " + path.string() + " is a folder");
    if (!fs::is_regular_file(st))
        w.fail("mesh file " + inQuotes(uri) + ": " + path.string() +
               " is not a regular file (a FIFO, device or socket)");
    return path.string();
}

}  // namespace sensorplan::scene_detail
