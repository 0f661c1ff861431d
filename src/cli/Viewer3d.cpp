#include "Viewer3d.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>

#include <Eigen/Geometry>

#include "sensorplan/collision/CollisionWorld.h"

namespace sensorplan::cli {
namespace {

using nlohmann::ordered_json;

constexpr double kMeshUnit = 1e-4;  // m per integer of a mesh vertex: 0.1 mm

double roundTo(double v, double unit) {
    return std::round(v / unit) * unit;
}

ordered_json poseJson(const Eigen::Isometry3d& pose) {
    const Eigen::Vector3d t = pose.translation();
    Eigen::Quaterniond q(pose.rotation());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one of the two: the rounded file does not flicker in sign
    return {roundTo(t.x(), 1e-5), roundTo(t.y(), 1e-5), roundTo(t.z(), 1e-5), roundTo(q.x(), 1e-6),
            roundTo(q.y(), 1e-6), roundTo(q.z(), 1e-6), roundTo(q.w(), 1e-6)};
}

/// The page's description of one FCL geometry (its local frame), or a box around @p localBounds for
/// a kind the page does not draw.
ordered_json geometryJson(const fcl::CollisionGeometryd* g, Eigen::Isometry3d& extraOffset) {
    extraOffset = Eigen::Isometry3d::Identity();
    if (const auto* box = dynamic_cast<const fcl::Boxd*>(g))
        return {{"type", "box"}, {"size", {box->side.x(), box->side.y(), box->side.z()}}};
    if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(g))
        return {{"type", "sphere"}, {"radius", sphere->radius}};
    if (const auto* cyl = dynamic_cast<const fcl::Cylinderd*>(g))
        return {{"type", "cylinder"}, {"radius", cyl->radius}, {"length", cyl->lz}};
    if (const auto* cap = dynamic_cast<const fcl::Capsuled*>(g))
        return {{"type", "capsule"}, {"radius", cap->radius}, {"length", cap->lz}};
    if (const auto* mesh = dynamic_cast<const fcl::BVHModel<fcl::OBBRSSd>*>(g)) {
        ordered_json v = ordered_json::array(), t = ordered_json::array();
        for (int i = 0; i < mesh->num_vertices; ++i)
            for (int k = 0; k < 3; ++k) v.push_back(std::llround(mesh->vertices[i][k] / kMeshUnit));
        for (int i = 0; i < mesh->num_tris; ++i)
            for (int k = 0; k < 3; ++k) t.push_back(mesh->tri_indices[i][k]);
        return {{"type", "mesh"}, {"v", std::move(v)}, {"t", std::move(t)}};
    }
    const fcl::AABBd& b = g->aabb_local;
    extraOffset.translation() = b.center();
    return {{"type", "box"}, {"size", {b.width(), b.height(), b.depth()}}};
}

/// Geometries by their FCL object: a mesh file shared by several obstacles or links goes in once.
class Geometries {
  public:
    std::size_t index(const fcl::CollisionGeometryd* g, Eigen::Isometry3d& extraOffset) {
        if (const auto it = seen_.find(g); it != seen_.end()) {
            extraOffset = offsets_[it->second];
            return it->second;
        }
        list_.push_back(geometryJson(g, extraOffset));
        offsets_.push_back(extraOffset);
        seen_[g] = list_.size() - 1;
        return list_.size() - 1;
    }
    ordered_json take() { return std::move(list_); }

  private:
    std::unordered_map<const fcl::CollisionGeometryd*, std::size_t> seen_;
    std::vector<Eigen::Isometry3d> offsets_;
    ordered_json list_ = ordered_json::array();
};

ordered_json frameJson(const Scene& scene, const std::vector<std::size_t>& links, const Eigen::VectorXd& q) {
    ordered_json pose = ordered_json::array();
    const Eigen::Vector3d tool = scene.toolPoint(q);
    for (int k = 0; k < 3; ++k) pose.push_back(roundTo(tool[k], 1e-5));
    const LinkFrames frames = scene.world().arm().linkFrames(q);
    for (std::size_t link : links)
        for (const auto& v : poseJson(frames.at(link))) pose.push_back(v);
    return pose;
}

// ---- decimation: vertex clustering on the integer vertices

struct Mesh {
    std::vector<std::int64_t> v;  // x, y, z, ...
    std::vector<std::int64_t> t;  // a, b, c, ...
};

Mesh readMesh(const ordered_json& g) {
    return {g["v"].get<std::vector<std::int64_t>>(), g["t"].get<std::vector<std::int64_t>>()};
}

/// @p m with its vertices merged per cube of edge @p cell (integers), each merged vertex the mean of
/// its cube's; triangles that lost a corner, and repeated ones, left out.
Mesh clustered(const Mesh& m, std::int64_t cell) {
    if (cell <= 1) return m;
    std::map<std::array<std::int64_t, 3>, std::size_t> cubes;
    std::vector<std::array<std::int64_t, 4>> sums;  // x, y, z, count
    std::vector<std::size_t> remap(m.v.size() / 3);
    const auto floorDiv = [cell](std::int64_t a) { return a >= 0 ? a / cell : -((-a + cell - 1) / cell); };
    for (std::size_t i = 0; i < remap.size(); ++i) {
        const std::array<std::int64_t, 3> key{floorDiv(m.v[3 * i]), floorDiv(m.v[3 * i + 1]), floorDiv(m.v[3 * i + 2])};
        const auto [it, fresh] = cubes.emplace(key, sums.size());
        if (fresh) sums.push_back({0, 0, 0, 0});
        auto& s = sums[it->second];
        for (int k = 0; k < 3; ++k) s[static_cast<std::size_t>(k)] += m.v[3 * i + static_cast<std::size_t>(k)];
        ++s[3];
        remap[i] = it->second;
    }
    Mesh out;
    for (const auto& s : sums)
        for (int k = 0; k < 3; ++k) out.v.push_back(s[static_cast<std::size_t>(k)] / s[3]);
    std::set<std::array<std::size_t, 3>> triangles;
    for (std::size_t k = 0; k + 2 < m.t.size(); k += 3) {
        const std::size_t a = remap.at(static_cast<std::size_t>(m.t[k])),
                          b = remap.at(static_cast<std::size_t>(m.t[k + 1])),
                          c = remap.at(static_cast<std::size_t>(m.t[k + 2]));
        if (a == b || b == c || a == c) continue;
        std::array<std::size_t, 3> key{a, b, c};
        std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());  // keeps the winding
        if (!triangles.insert(key).second) continue;
        out.t.push_back(static_cast<std::int64_t>(a));
        out.t.push_back(static_cast<std::int64_t>(b));
        out.t.push_back(static_cast<std::int64_t>(c));
    }
    return out;
}

std::int64_t extent(const Mesh& m) {
    std::int64_t lo[3] = {INT64_MAX, INT64_MAX, INT64_MAX}, hi[3] = {INT64_MIN, INT64_MIN, INT64_MIN};
    for (std::size_t i = 0; i + 2 < m.v.size(); i += 3)
        for (std::size_t k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], m.v[i + k]);
            hi[k] = std::max(hi[k], m.v[i + k]);
        }
    std::int64_t e = 1;
    for (std::size_t k = 0; k < 3; ++k)
        if (hi[k] >= lo[k]) e = std::max(e, hi[k] - lo[k]);
    return e;
}

std::string megabytes(std::size_t bytes) {
    std::ostringstream out;
    out << std::setprecision(3) << static_cast<double>(bytes) / 1e6;
    return out.str();
}

}  // namespace

void addView3d(ordered_json& data, const Scene& scene, const Eigen::VectorXd& start,
               const std::vector<Eigen::VectorXd>& frames) {
    const CollisionWorld& world = scene.world();
    Geometries geometries;
    ordered_json obstacles = ordered_json::array();
    for (std::size_t i = 0; i < world.obstacleCount(); ++i) {
        const fcl::CollisionObjectd& object = world.obstacle(i);
        Eigen::Isometry3d extra;
        const std::size_t g = geometries.index(object.collisionGeometry().get(), extra);
        obstacles.push_back({{"g", g},
                             {"pose", poseJson(Eigen::Isometry3d(object.getTransform()) * extra)},
                             {"name", world.obstacleName(i)}});
    }
    ordered_json shapes = ordered_json::array();
    std::set<std::size_t> used;
    for (const LinkShape& s : world.arm().shapes()) used.insert(s.link);
    const std::vector<std::size_t> links(used.begin(), used.end());
    for (const LinkShape& s : world.arm().shapes()) {
        Eigen::Isometry3d extra;
        const std::size_t g = geometries.index(s.geometry.get(), extra);
        const auto slot =
            static_cast<std::size_t>(std::lower_bound(links.begin(), links.end(), s.link) - links.begin());
        shapes.push_back({{"g", g}, {"link", slot}, {"offset", poseJson(s.offset * extra)}, {"name", s.name}});
    }
    ordered_json view;
    view["unit"] = kMeshUnit;
    view["geometries"] = geometries.take();
    view["obstacles"] = std::move(obstacles);
    view["shapes"] = std::move(shapes);
    view["links"] = links;
    view["tool_z"] = scene.taskHeight();
    data["view3d"] = std::move(view);
    data["start_pose"] = frameJson(scene, links, start);
    ordered_json poses = ordered_json::array();
    for (const Eigen::VectorXd& q : frames) poses.push_back(frameJson(scene, links, q));
    data["poses"] = std::move(poses);
}

bool fitView3dBudget(ordered_json& data, std::size_t budgetBytes) {
    if (!data.contains("view3d")) return false;
    ordered_json& view = data["view3d"];
    if (budgetBytes == 0) {
        data.erase("view3d");
        data.erase("start_pose");
        data.erase("poses");
        data["caption"] = data["caption"].get<std::string>() +
                          ". No 3-D view: the page's size budget leaves no room for three.js and the geometry";
        return true;
    }
    const std::size_t whole = view.dump().size();
    if (whole <= budgetBytes) return false;
    ordered_json& geometries = view["geometries"];
    std::vector<std::size_t> meshes;
    std::vector<Mesh> originals;
    std::size_t meshBytes = 0, triangles = 0;
    for (std::size_t i = 0; i < geometries.size(); ++i)
        if (geometries[i]["type"] == "mesh") {
            meshes.push_back(i);
            originals.push_back(readMesh(geometries[i]));
            meshBytes += geometries[i].dump().size();
            triangles += originals.back().t.size() / 3;
        }
    if (meshes.empty()) return false;
    const std::size_t fixed = whole - meshBytes;
    const std::size_t target = budgetBytes > fixed ? budgetBytes - fixed : 1;
    // Cubes per mesh extent: a first guess from the share of the bytes, then shrunk until it fits.
    double resolution = 1024.0 * std::sqrt(static_cast<double>(target) / static_cast<double>(meshBytes));
    std::size_t shown = 0;
    for (int attempt = 0; attempt < 16; ++attempt) {
        std::size_t bytes = 0;
        shown = 0;
        for (std::size_t k = 0; k < meshes.size(); ++k) {
            const auto cell =
                static_cast<std::int64_t>(std::ceil(static_cast<double>(extent(originals[k])) / resolution));
            const Mesh m = clustered(originals[k], std::max<std::int64_t>(cell, 1));
            ordered_json& g = geometries[meshes[k]];
            g["v"] = m.v;
            g["t"] = m.t;
            bytes += g.dump().size();
            shown += m.t.size() / 3;
        }
        if (bytes <= target || resolution <= 2.0) break;
        resolution =
            std::max(2.0, resolution * 0.9 * std::sqrt(static_cast<double>(target) / static_cast<double>(bytes)));
    }
    view["decimation"] = {{"triangles", triangles}, {"shown", shown}, {"budget_bytes", budgetBytes}};
    data["caption"] = data["caption"].get<std::string>() + ". The 3-D view's meshes are decimated to " +
                      std::to_string(shown) + " of their " + std::to_string(triangles) + " triangles, to stay within " +
                      megabytes(budgetBytes) + " MB of geometry";
    return true;
}

}  // namespace sensorplan::cli
