/// @file libFuzzer target: the URDF loader (arm: {type: urdf}: tinyxml2, urdfdom, the chain walk, the
/// collision shapes), through the scene loader that runs it.
///
/// Input: a first line "BASE_LINK TIP_LINK [START...]" (words of letters, digits, '_', '.', '+', '-'),
/// then the URDF text. The harness writes the URDF to its scratch folder and loads a scene naming it
/// with those links and start (a lattice of 2 steps per joint). Without a usable first line the whole
/// input is the URDF, with base_link, tool0 and no start. The scratch folder links meshes/ and
/// packages/ to tests/data/urdf's, so relative and package:// mesh paths of the seeds resolve, and
/// holds two symbolic link loops a mesh path may name (loop.stl, package://loop_pkg/m.stl).
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "FuzzSupport.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/scene/Scene.h"

namespace {

bool plainWord(const std::string& w) {
    if (w.empty() || w.size() > 64) return false;
    for (char c : w)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '+' || c == '-'))
            return false;
    return true;
}

const std::filesystem::path& folder() {
    static const std::filesystem::path f = [] {
        const std::filesystem::path& scratch = sensorplan::fuzz::scratchFolder("urdf");
        const std::filesystem::path data = std::filesystem::path(SENSORPLAN_SOURCE_DIR) / "tests/data/urdf";
        std::error_code ec;
        for (const char* sub : {"meshes", "packages"})
            std::filesystem::create_directory_symlink(data / sub, scratch / sub, ec);
        // Symbolic link loops, for mesh file names: loop.stl -> loop.stl, and a package of one.
        std::filesystem::create_symlink(scratch / "loop.stl", scratch / "loop.stl", ec);
        std::filesystem::create_directories(scratch / "loop_pkg", ec);
        std::filesystem::create_symlink(scratch / "loop_pkg" / "m.stl", scratch / "loop_pkg" / "m.stl", ec);
        return scratch;
    }();
    return f;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace sensorplan;
    const std::string input(reinterpret_cast<const char*>(data), size);
    std::string base = "base_link", tip = "tool0", start, urdf = input;
    const std::size_t eol = input.find('\n');
    if (eol != std::string::npos) {
        std::istringstream header(input.substr(0, eol));
        std::vector<std::string> words;
        for (std::string w; header >> w;) words.push_back(w);
        bool plain = words.size() >= 2 && words.size() <= 34;
        for (const std::string& w : words) plain = plain && plainWord(w);
        if (plain) {
            base = words[0];
            tip = words[1];
            for (std::size_t i = 2; i < words.size(); ++i) start += (i > 2 ? ", " : "") + words[i];
            urdf = input.substr(eol + 1);
        }
    }
    fuzz::writeFile(folder() / "arm.urdf", reinterpret_cast<const std::uint8_t*>(urdf.data()), urdf.size());
    const std::string scene =
        "name: fuzz-urdf\n"
        "arm: {type: urdf, urdf: arm.urdf, base_link: " +
        base + ", tip_link: " + tip +
        "}\n"
        "task_grid: {center: [0, 0], cells: [4, 4], cell_size: 0.25}\n"
        "graph: {type: lattice, steps: 2}\n"
        "start: [" +
        start + "]\n";
    SceneLoadOptions options;
    options.requireFreeStart = false;  // as `scene check` loads: go on past a colliding start
    options.maxGraphVertices = fuzz::kMaxGraphVertices;
    try {
        const Scene loaded = Scene::fromYaml(scene, (folder() / "scene.yaml").string(), options);
    } catch (const InputError&) {
        // the clean refusal
    } catch (const std::exception& e) {
        fuzz::internalError(e);
    }
    return 0;
}
