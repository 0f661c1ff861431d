#include "DataPath.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "sensorplan/core/Error.h"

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

}  // namespace sensorplan::cli
