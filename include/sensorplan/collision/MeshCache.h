#pragma once
/// @file Loads each mesh file once per scale and shares the triangles and the FCL BVH built on them.
#include "sensorplan/collision/TriangleMesh.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

namespace sensorplan {

/// The BVH type every mesh obstacle and mesh link uses (OBBRSS: tight boxes, fast mesh-mesh tests).
using MeshBvh = fcl::BVHModel<fcl::OBBRSSd>;

/// Builds an FCL BVH over a mesh's triangles; its local AABB is computed, so it is ready to share.
/// @pre mesh has at least one triangle.
std::shared_ptr<MeshBvh> buildBvh(const TriangleMesh& mesh);

/// A cache of loaded meshes keyed by (canonical file path, scale, convention), so that one file used by many
/// obstacles or links is read and turned into a BVH once, and all of them share the same geometry
/// (FCL keeps shape apart from placement, so sharing is safe: poses live in the objects).
/// Thread-safe. A file changed on disk after it was loaded is not re-read until clear().
/// The BVHs handed out must not be modified: everybody shares them. (FCL's CollisionObject constructor
/// recomputes a geometry's local AABB, writing the same values again, so finish setting up all worlds
/// that share a cache before checking from several threads.)
class MeshCache {
  public:
    struct Entry {
        std::shared_ptr<const TriangleMesh> mesh;  ///< in the file's frame, scaled
        std::shared_ptr<MeshBvh> bvh;              ///< built on mesh
    };

    /// @return the cached entry for path at scale read in @p convention, loading the file on first use.
    /// @throw InputError as loadMesh does (failures are not cached).
    Entry get(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
              MeshConvention convention = MeshConvention::Ros);
    std::shared_ptr<const TriangleMesh> mesh(const std::string& path,
                                             const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                                             MeshConvention convention = MeshConvention::Ros) {
        return get(path, scale, convention).mesh;
    }
    std::shared_ptr<MeshBvh> bvh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                                 MeshConvention convention = MeshConvention::Ros) {
        return get(path, scale, convention).bvh;
    }

    std::size_t size() const;       ///< number of (file, scale, convention) entries held
    std::size_t fileLoads() const;  ///< how many times a file was actually read since construction
    void clear();                   ///< drops all entries (geometry still in use stays alive)

    /// The process-wide cache CollisionWorld and ArmCollisionModel use unless given another.
    static std::shared_ptr<MeshCache> global();

  private:
    using Key = std::tuple<std::string, double, double, double, MeshConvention>;
    mutable std::mutex mutex_;
    std::map<Key, Entry> entries_;
    std::size_t fileLoads_ = 0;
};

}  // namespace sensorplan
