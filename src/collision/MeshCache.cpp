#include "sensorplan/collision/MeshCache.h"

#include <filesystem>
#include <system_error>

namespace sensorplan {

std::shared_ptr<MeshBvh> buildBvh(const TriangleMesh& mesh) {
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
    auto bvh = std::make_shared<MeshBvh>();
    bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh.vertices.size()));
    bvh->addSubModel(mesh.vertices, triangles);
    bvh->endModel();
    bvh->computeLocalAABB();
    return bvh;
}

MeshCache::Entry MeshCache::get(const std::string& path, const Eigen::Vector3d& scale, MeshConvention convention) {
    std::error_code ec;
    std::string canonical = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec).string();
    if (ec || canonical.empty()) canonical = path;
    const Key key{canonical, scale.x(), scale.y(), scale.z(), convention};

    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = entries_.find(key);
    if (found != entries_.end()) return found->second;
    // Loading under the lock: two threads asking for the same new file must not both read it.
    auto mesh = std::make_shared<const TriangleMesh>(loadMesh(path, scale, Eigen::Isometry3d::Identity(), convention));
    ++fileLoads_;
    Entry entry{mesh, buildBvh(*mesh)};
    entries_.emplace(key, entry);
    return entry;
}

std::size_t MeshCache::size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return entries_.size();
}

std::size_t MeshCache::fileLoads() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return fileLoads_;
}

void MeshCache::clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.clear();
}

std::shared_ptr<MeshCache> MeshCache::global() {
    static const std::shared_ptr<MeshCache> cache = std::make_shared<MeshCache>();
    return cache;
}

}  // namespace sensorplan
