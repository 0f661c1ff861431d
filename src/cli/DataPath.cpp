#include "DataPath.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::cli {

std::string dataDirectory() {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (const char* env = std::getenv("SENSORPLAN_DATA"); env != nullptr && *env != '\0') {
        if (!fs::is_directory(env, ec))
            throw InputError(std::string("SENSORPLAN_DATA=") + env + ": not a folder (it should name environments/)");
        return env;
    }
    std::vector<fs::path> candidates;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path bin = exe.parent_path();
        candidates.push_back(bin / ".." / ".." / "environments");
        candidates.push_back(bin / ".." / "share" / "sensorplan" / "environments");
    }
#ifdef SENSORPLAN_SOURCE_DIR
    candidates.push_back(fs::path(SENSORPLAN_SOURCE_DIR) / "environments");
#endif
    std::string tried;
    for (const fs::path& c : candidates) {
        if (fs::is_directory(c, ec)) {
            const fs::path clean = fs::weakly_canonical(c, ec);
            return ec ? c.string() : clean.string();
        }
        tried += (tried.empty() ? "" : ", ") + c.string();
    }
    throw InputError("cannot find the bundled environments/ folder (tried " + (tried.empty() ? "nothing" : tried) +
                     "); set SENSORPLAN_DATA to its path");
}

namespace {
/// The real-arm scenes (URDF arms on lattices of a million vertices and more): a folder of their own,
/// since their runs take seconds to minutes, not the milliseconds of the scenes the suite loops over.
constexpr const char* kArmScenes = "arms";
}  // namespace

std::vector<std::string> bundledSceneNames() {
    namespace fs = std::filesystem;
    std::vector<std::string> names;
    std::error_code ec;
    try {
        const fs::path dir = dataDirectory();
        for (const fs::path& folder : {dir, dir / kArmScenes})
            for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
                if (e.path().extension() == ".yaml" && e.is_regular_file(ec)) names.push_back(e.path().stem().string());
    } catch (const InputError&) {
        return {};
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string resolveScenePath(const std::string& scene, const std::string& option) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const bool exists = fs::exists(scene, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
        throw InputError(option + " " + quotedPrefix(scene) + ": " + ec.message());  // ENAMETOOLONG, EACCES, ...
    if (exists || scene.find('/') != std::string::npos) return scene;
    // A bundled name is a plain name: anything with a folder part was taken as a path above, so a
    // name never reaches outside the data folder.
    const std::string prefix = option + " " + quotedPrefix(scene) + ": no such file";
    fs::path dir;
    try {
        dir = dataDirectory();
    } catch (const InputError& e) {
        throw InputError(prefix + ", and the bundled scenes cannot be looked up: " + e.what());
    }
    for (const fs::path& candidate :
         {dir / scene, dir / (scene + ".yaml"), dir / kArmScenes / scene, dir / kArmScenes / (scene + ".yaml")})
        if (fs::is_regular_file(candidate, ec)) return candidate.string();
    std::string names;
    for (const std::string& n : bundledSceneNames()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(prefix + " and no bundled scene of that name in " + dir.string() +
                     " (bundled: " + (names.empty() ? "none" : names) + ")");
}

}  // namespace sensorplan::cli
