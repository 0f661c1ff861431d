#pragma once
/// @file The bundled scenes the suites loop over: every environments/*.yaml (not environments/arms/,
/// whose published arms take minutes a run), sorted by name.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sensorplan::test {

inline std::vector<std::filesystem::path> bundledScenes() {
    std::vector<std::filesystem::path> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(SENSORPLAN_DATA_DIR))
        if (entry.path().extension() == ".yaml") scenes.push_back(entry.path());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

/// The bundled file @p name (e.g. "arms/panda-shelf.yaml") as a path string.
inline std::string bundled(const std::string& name) {
    return (std::filesystem::path(SENSORPLAN_DATA_DIR) / name).string();
}

/// The text of the file at @p path (empty when it cannot be read).
inline std::string textOf(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace sensorplan::test
