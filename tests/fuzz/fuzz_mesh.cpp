/// @file libFuzzer target: mesh loading (loadMesh: assimp, the node walk, the checks) and the BVH built
/// on what it returns, as MeshCache does for every scene mesh.
///
/// Input: the first byte chooses the file's extension (byte % 5: .stl, .obj, .ply, .dae, or .mesh, a
/// name assimp knows no reader for, so it goes by the content) and the convention (byte / 5 odd:
/// ompl_app, else ros); the rest is the file. The corpus seeds start with that byte.
#include <cstdint>
#include <string>

#include "FuzzSupport.h"
#include "sensorplan/collision/MeshCache.h"
#include "sensorplan/collision/TriangleMesh.h"
#include "sensorplan/core/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace sensorplan;
    if (size == 0) return 0;
    static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".dae", ".mesh"};
    const std::string path = (fuzz::scratchFolder("mesh") / (std::string("input") + kExtensions[data[0] % 5])).string();
    const MeshConvention convention = (data[0] / 5) % 2 == 1 ? MeshConvention::OmplApp : MeshConvention::Ros;
    fuzz::writeFile(path, data + 1, size - 1);
    try {
        const TriangleMesh mesh = loadMesh(path, Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), convention);
        const std::shared_ptr<MeshBvh> bvh = buildBvh(mesh);
        if (bvh->num_tris != static_cast<int>(mesh.triangles.size())) std::abort();
    } catch (const InputError&) {
        // the clean refusal
    } catch (const std::exception& e) {
        fuzz::internalError(e);
    }
    std::remove(path.c_str());
    return 0;
}
