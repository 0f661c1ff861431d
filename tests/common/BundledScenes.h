#pragma once
/// @file The bundled scenes the suites loop over: every environments/*.yaml (not environments/arms/,
/// whose published arms take minutes a run), sorted by name.
#include <algorithm>
#include <filesystem>
#include <vector>

namespace sensorplan::test {

inline std::vector<std::filesystem::path> bundledScenes() {
    std::vector<std::filesystem::path> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(SENSORPLAN_DATA_DIR))
        if (entry.path().extension() == ".yaml") scenes.push_back(entry.path());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

}  // namespace sensorplan::test
