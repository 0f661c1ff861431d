#include "MeshUri.h"

#include <cstdlib>
#include <system_error>
#include <vector>

namespace sensorplan::scene_detail {

namespace {

namespace fs = std::filesystem;

std::string inQuotes(const std::string& s) {
    return "\"" + s + "\"";
}

std::vector<std::string> packagePath() {
    std::vector<std::string> out;
    const char* env = std::getenv("SENSORPLAN_PACKAGE_PATH");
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

/// The folder of package @p name: NAME/ inside a SENSORPLAN_PACKAGE_PATH entry, the scene's folder or
/// the URDF's folder (in that order), or such an entry or an ancestor of the URDF's folder that is
/// itself named NAME.
fs::path findPackage(const std::string& name, const std::string& uri, const MeshFolders& folders, const Where& w) {
    if (name == "." || name == "..")
        w.fail("malformed mesh URI " + inQuotes(uri) + ": " + inQuotes(name) +
               " is no package name (expected package://NAME/PATH)");
    std::vector<fs::path> search;
    for (const std::string& entry : packagePath()) search.emplace_back(entry);
    search.push_back(folders.scene);
    search.push_back(folders.urdf);
    for (const fs::path& f : search) {
        if (isFolder(f / name)) return f / name;
        if (f.lexically_normal().filename() == name && isFolder(f)) return f;
    }
    std::error_code ec;
    const fs::path urdfFolder = fs::absolute(folders.urdf, ec).lexically_normal();
    if (!ec)
        for (fs::path f = urdfFolder; f.has_relative_path(); f = f.parent_path())
            if (f.filename() == name) return f;
    std::string searched;
    for (const fs::path& f : search) searched += (searched.empty() ? "" : ", ") + f.string();
    w.fail("unknown package " + inQuotes(name) + " in " + inQuotes(uri) + ": no folder " + name +
           "/ in SENSORPLAN_PACKAGE_PATH, the scene's or the URDF's folder (searched " + searched +
           "), and no folder above the URDF is named " + name);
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
