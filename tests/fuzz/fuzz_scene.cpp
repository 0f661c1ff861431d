/// @file libFuzzer target: the scene YAML loader (Scene::fromYaml, which Scene::load runs on the
/// file's text), the whole load: parsing, kinematics, world, meshes, graph, start and goal. The
/// text stands for a file in environments/, so its relative mesh and URDF paths find the bundled ones.
#include <cstdint>
#include <string>

#include "FuzzSupport.h"
#include "sensorplan/core/Error.h"
#include "sensorplan/scene/Scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace sensorplan;
    static const std::string path = std::string(SENSORPLAN_SOURCE_DIR) + "/environments/fuzz-input.yaml";
    const std::string text(reinterpret_cast<const char*>(data), size);
    // Both start policies: the strict one (plan, cover) and the one `scene check` loads with.
    SceneLoadOptions options;
    options.requireFreeStart = size % 2 == 0;
    options.maxGraphVertices = fuzz::kMaxGraphVertices;
    try {
        const Scene scene = Scene::fromYaml(text, path, options);
    } catch (const InputError&) {
        // the clean refusal
    } catch (const std::exception& e) {
        fuzz::internalError(e);
    }
    return 0;
}
