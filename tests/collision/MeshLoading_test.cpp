// Mesh loading (assimp) and the mesh cache: formats, node transforms, scale and pose, bad files.
#include "sensorplan/collision/MeshCache.h"
#include "sensorplan/collision/TriangleMesh.h"
#include "sensorplan/core/Error.h"

#include "common/ScratchDir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace sensorplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::vector<std::string> kFormats = {".stl", "_binary.stl", ".obj", ".ply", ".dae"};

std::string meshPath(const std::string& name) {
    return std::string(SENSORPLAN_DATA_DIR) + "/meshes/" + name;
}
std::string testMeshPath(const std::string& name) {
    return std::string(SENSORPLAN_SOURCE_DIR) + "/tests/data/meshes/" + name;
}

/// @return the InputError message f throws, or a marker saying what happened instead.
std::string inputError(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("<not an InputError: ") + e.what() + ">";
    }
    return "<no exception>";
}

void expectBounds(const TriangleMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double tol) {
    const Eigen::AlignedBox3d box = mesh.bounds();
    EXPECT_TRUE((box.min() - lo).norm() < tol)
        << mesh.source << ": min " << box.min().transpose() << " expected " << lo.transpose();
    EXPECT_TRUE((box.max() - hi).norm() < tol)
        << mesh.source << ": max " << box.max().transpose() << " expected " << hi.transpose();
}

/// The numbers of the first <float_array> of a Collada file: its raw, untransformed vertex positions.
std::vector<double> firstFloatArray(const std::string& path) {
    std::ifstream in(path);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const auto open = text.find("<float_array");
    const auto start = text.find('>', open) + 1;
    const auto end = text.find("</float_array>", start);
    std::istringstream numbers(text.substr(start, end - start));
    std::vector<double> out;
    for (double x; numbers >> x;) out.push_back(x);
    return out;
}

// Setup: the generated 1 x 0.6 x 0.4 box in every format. Expect 12 triangles, bounds +-(0.5, 0.3, 0.2).
GTEST_TEST(MeshLoading, BoxInEveryFormat) {
    for (const auto& format : kFormats) {
        const TriangleMesh mesh = loadMesh(meshPath("box" + format));
        EXPECT_EQ(mesh.triangles.size(), 12u) << format;
        EXPECT_EQ(mesh.source, meshPath("box" + format));
        expectBounds(mesh, Eigen::Vector3d(-0.5, -0.3, -0.2), Eigen::Vector3d(0.5, 0.3, 0.2), 1e-6);
        for (const auto& t : mesh.triangles)
            for (int i : t) ASSERT_TRUE(i >= 0 && i < static_cast<int>(mesh.vertices.size())) << format;
    }
}

// Setup: the 48-sided cylinder r = 0.3, length 0.8 in every format. Expect 192 triangles, every vertex on
// the axis or on the radius, z = +-0.4.
GTEST_TEST(MeshLoading, CylinderInEveryFormat) {
    for (const auto& format : kFormats) {
        const TriangleMesh mesh = loadMesh(meshPath("cylinder" + format));
        EXPECT_EQ(mesh.triangles.size(), 192u) << format;
        for (const auto& v : mesh.vertices) {
            const double r = std::hypot(v.x(), v.y());
            EXPECT_TRUE(r < 1e-6 || std::abs(r - 0.3) < 1e-6) << format << " r = " << r;
            EXPECT_NEAR(std::abs(v.z()), 0.4, 1e-6) << format;
        }
    }
}

// Setup: box.dae stores its geometry off-centre and rotated; nested nodes (translate; rotate + scale) put
// it at the origin. Expect the raw array bounds to differ from the loaded bounds, which match the box.
GTEST_TEST(MeshLoading, ColladaNodeTransformIsApplied) {
    for (const std::string name : {"box.dae", "cylinder.dae"}) {
        const std::vector<double> raw = firstFloatArray(meshPath(name));
        ASSERT_GE(raw.size(), 24u);
        Eigen::AlignedBox3d rawBox;
        for (std::size_t i = 0; i + 2 < raw.size(); i += 3)
            rawBox.extend(Eigen::Vector3d(raw[i], raw[i + 1], raw[i + 2]));
        const TriangleMesh mesh = loadMesh(meshPath(name));
        const Eigen::Vector3d half =
            name == "box.dae" ? Eigen::Vector3d(0.5, 0.3, 0.2) : Eigen::Vector3d(0.3, 0.3, 0.4);
        expectBounds(mesh, -half, half, 1e-6);
        EXPECT_GT((rawBox.min() + half).norm() + (rawBox.max() - half).norm(), 0.2)
            << name << ": the raw geometry already sits where the box is, so the test proves nothing";
    }
}

// Setup: box.obj scaled by (2, 1, 0.5), then rotated 90 deg about z and moved to (1, 2, 3).
// Expect half extents (0.3, 1.0, 0.1) around (1, 2, 3).
GTEST_TEST(MeshLoading, ScaleThenPose) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Eigen::Vector3d(1, 2, 3));
    pose.rotate(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
    const TriangleMesh mesh = loadMesh(meshPath("box.obj"), Eigen::Vector3d(2.0, 1.0, 0.5), pose);
    const Eigen::Vector3d c(1, 2, 3), h(0.3, 1.0, 0.1);
    expectBounds(mesh, c - h, c + h, 1e-6);  // assimp holds floats
}

// Setup: the three scene meshes. Expect each to load, to be under 100 KB, and to have its documented size.
GTEST_TEST(MeshLoading, SceneMeshes) {
    const TriangleMesh conveyor = loadMesh(meshPath("conveyor.dae"));
    expectBounds(conveyor, Eigen::Vector3d(-1.0, -0.25, 0.0), Eigen::Vector3d(1.0, 0.25, 0.8), 1e-6);
    const TriangleMesh bucket = loadMesh(meshPath("bucket.stl"));
    expectBounds(bucket, Eigen::Vector3d(-0.15, -0.15, 0.0), Eigen::Vector3d(0.15, 0.15, 0.25), 1e-6);
    const TriangleMesh cell = loadMesh(meshPath("workcell.obj"));
    expectBounds(cell, Eigen::Vector3d(-0.96, -0.4, 0.0), Eigen::Vector3d(0.96, 0.75, 2.0), 1e-6);
    EXPECT_GT(conveyor.triangles.size(), 12u * 10);  // belt, 4 legs, 4 rails, 4 braces
    for (const auto& entry : std::filesystem::directory_iterator(std::string(SENSORPLAN_DATA_DIR) + "/meshes"))
        EXPECT_LT(std::filesystem::file_size(entry.path()), 100u * 1024) << entry.path();
}

// Setup: each bad file. Expect an InputError naming the file and the problem.
GTEST_TEST(MeshLoading, BadFilesThrowNamingTheFile) {
    struct Case {
        std::string path, problem;
    };
    const std::vector<Case> cases = {
        {testMeshPath("no_such_mesh.stl"), "does not exist"},
        {testMeshPath(""), "not a regular file"},  // the directory itself
        {testMeshPath("empty.stl"), "empty"},
        {testMeshPath("corrupt.stl"), "declares 100 triangles"},  // truncated binary STL: refused before assimp
        {testMeshPath("corrupt.dae"), "cannot be read: "},
        {testMeshPath("points.ply"), "no triangles"},
        {testMeshPath("lines.obj"), "no triangles"},
        {testMeshPath("nan.stl"), "not finite"},
        // A NaN in the last facet only: assimp's vertex joining dropped it without a word.
        {testMeshPath("nan-later-facet.stl"), "vertex 8 of mesh 0 is not finite: (nan, 1, 1)"},
    };
    for (const auto& c : cases) {
        const std::string message = inputError([&] { loadMesh(c.path); });
        EXPECT_NE(message.find(c.path), std::string::npos) << message;
        EXPECT_NE(message.find(c.problem), std::string::npos) << message;
    }
    // assimp's own reason is passed on, not only our prefix
    const std::string corrupt = inputError([&] { loadMesh(testMeshPath("corrupt.dae")); });
    EXPECT_GT(corrupt.size(), corrupt.find("cannot be read: ") + std::string("cannot be read: ").size() + 5) << corrupt;
}

// Setup: mesh files whose header declares more than the file holds: ascii and binary PLYs with
// 10^9 vertices or faces in a few hundred bytes, a binary STL declaring 4e9 triangles, a "solid"
// STL whose count wraps assimp's 32-bit size check round to the file's size, and a file one byte
// over kMaxMeshBytes (sparse). Expect each refused before assimp allocates, naming the file, the
// declared count and the size; a PLY whose counts fit still loads.
GTEST_TEST(MeshLoading, HeaderCountsBeyondTheFileAreRefusedBeforeReading) {
    const sensorplan::testing::ScratchDir dir("mesh-header");
    auto write = [&](const std::string& name, const std::string& text) {
        const std::string p = (dir / name).string();
        std::ofstream(p, std::ios::binary) << text;
        return p;
    };
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    EXPECT_EQ(loadMesh(write("ok.ply", header + body)).triangles.size(), 1u);
    auto replaced = [](std::string text, const std::string& from, const std::string& to) {
        return text.replace(text.find(from), from.size(), to);
    };
    struct Case {
        std::string path;
        std::vector<std::string> words;
    };
    std::string stl(84, '\0');
    const std::uint32_t many = 4000000000u;
    std::memcpy(&stl[80], &many, 4);
    // 84 + 50 n = 2^32 + 188 wraps to 188 in 32 bits: n = 85899348.
    std::string wrapped = "solid x" + std::string(181, ' ');
    const std::uint32_t wraps = 85899348u;
    std::memcpy(&wrapped[80], &wraps, 4);
    const std::vector<Case> cases = {
        {write("huge-vertices.ply", replaced(header, "vertex 3", "vertex 1000000000") + body),
         {"PLY header declares 1000000000 \"vertex\" elements of at least 6 bytes each", "bytes after the header"}},
        {write("huge-faces.ply", replaced(header, "face 1", "face 1000000000") + body),
         {"1000000000 \"face\" elements of at least 2 bytes"}},
        {write("huge-binary.ply",
               replaced(replaced(header, "ascii", "binary_little_endian"), "face 1", "face 4000000000") +
                   std::string(3 * 12 + 13, '\0')),
         {"4000000000 \"face\" elements of at least 1 byte", "49 bytes after the header"}},
        {write("huge.stl", stl), {"binary STL header declares 4000000000 triangles", "200000000084 bytes", "84 bytes"}},
        {write("wrapped.stl", wrapped), {"declares 85899348 triangles", "4294967484 bytes", "has 188 bytes"}},
    };
    for (const Case& c : cases) {
        const std::string message = inputError([&] { loadMesh(c.path); });
        EXPECT_NE(message.find(c.path), std::string::npos) << message;
        for (const std::string& w : c.words) EXPECT_NE(message.find(w), std::string::npos) << w << " in " << message;
    }
    const std::string big = write("big.stl", "solid big\n");
    std::filesystem::resize_file(big, kMaxMeshBytes + 1);
    const std::string message = inputError([&] { loadMesh(big); });
    EXPECT_NE(message.find(std::to_string(kMaxMeshBytes + 1) + " bytes, more than the 64 MiB"), std::string::npos)
        << message;
}

// Setup: files a tool could write with the wrong units: an OBJ with one vertex at 1e30 m, a good OBJ of
// vertices within 2 m scaled by 1e6 (a legal scale), and a Collada box whose <unit meter="0"> shrinks it
// to a point. Expect each refused naming the file and what is wrong (the vertex and the bound; no area),
// where before the first two loaded as a sliver reaching past FCL's precision and the third as a point
// that touches nothing; the same files at a sane scale or unit load.
GTEST_TEST(MeshLoading, AVertexFarOffOrAMeshWithoutAreaIsRefused) {
    const sensorplan::testing::ScratchDir dir("mesh-units");
    auto write = [&](const std::string& name, const std::string& text) {
        const std::string p = (dir / name).string();
        std::ofstream(p, std::ios::binary) << text;
        return p;
    };
    const std::string obj = "v 0 0 0\nv 2 0 0\nv 0 2 0\nv 0 0 2\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";
    const std::string tetra = write("tetra.obj", obj);
    EXPECT_EQ(loadMesh(tetra, Eigen::Vector3d::Constant(1e5)).triangles.size(), 4u);
    const std::string far = write("far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string farMessage = inputError([&] { loadMesh(far); });
    for (const std::string& w : {far, std::string("vertex 1"), std::string("1e+30"), std::string("1000000 m")})
        EXPECT_NE(farMessage.find(w), std::string::npos) << w << " in " << farMessage;
    const std::string scaled = inputError([&] { loadMesh(tetra, Eigen::Vector3d::Constant(1e6)); });
    for (const std::string& w : {tetra, std::string("(2, 0, 0) becomes (2e+06, 0, 0)"), std::string("1000000 m")})
        EXPECT_NE(scaled.find(w), std::string::npos) << w << " in " << scaled;

    std::ifstream in(testMeshPath("zup-box-cm.dae"));
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string dae = buffer.str();
    const auto unit = dae.find("meter=\"");
    ASSERT_NE(unit, std::string::npos);
    const auto close = dae.find('"', unit + 7);
    EXPECT_FALSE(loadMesh(write("cm.dae", dae)).triangles.empty());
    const std::string flat = write("unit-zero.dae", dae.replace(unit + 7, close - unit - 7, "0"));
    const std::string flatMessage = inputError([&] { loadMesh(flat); });
    for (const std::string& w : {flat, std::string("zero area")})
        EXPECT_NE(flatMessage.find(w), std::string::npos) << w << " in " << flatMessage;
}

// Setup: a good file with scale (1, 0, 1), (1, -2, 1), (nan, 1, 1) and a non-finite pose. Expect InputErrors
// naming the file and the scale.
GTEST_TEST(MeshLoading, BadScaleOrPoseThrows) {
    const std::string path = meshPath("box.obj");
    for (const Eigen::Vector3d& scale : {Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(1, -2, 1),
                                         Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 1, 1)}) {
        const std::string message = inputError([&] { loadMesh(path, scale); });
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find("scale"), std::string::npos) << message;
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation().x() = std::numeric_limits<double>::infinity();
    const std::string message = inputError([&] { loadMesh(path, Eigen::Vector3d::Ones(), pose); });
    EXPECT_NE(message.find("pose"), std::string::npos) << message;
}

// Setup: one cache; the same file twice (once through a different spelling of its path), then another
// scale. Expect one load and one shared BVH for the first two, a second load and BVH for the new scale.
// Setup: one Z_UP Collada box, x 0..1, y 0..2, z 0..3 as written. Expect ros (the default) to keep
// those coordinates and ompl_app to apply assimp's y-up rotation (x, y, z) -> (x, z, -y), as
// OMPL.app loads its environments: x 0..1, y 0..3, z -2..0.
GTEST_TEST(MeshLoading, ZUpColladaInBothConventions) {
    const std::string path = testMeshPath("zup-box.dae");
    expectBounds(loadMesh(path), {0, 0, 0}, {1, 2, 3}, 1e-9);
    expectBounds(loadMesh(path, Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), MeshConvention::Ros), {0, 0, 0},
                 {1, 2, 3}, 1e-9);
    expectBounds(loadMesh(path, Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), MeshConvention::OmplApp),
                 {0, 0, -2}, {1, 3, 0}, 1e-9);
    // The file's unit applies in both: the same box written in centimetres.
    const std::string cm = testMeshPath("zup-box-cm.dae");
    expectBounds(loadMesh(cm), {0, 0, 0}, {0.01, 0.02, 0.03}, 1e-8);  // assimp keeps floats
    expectBounds(loadMesh(cm, Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), MeshConvention::OmplApp),
                 {0, 0, -0.02}, {0.01, 0.03, 0}, 1e-8);
    // Formats without an up axis read the same either way.
    const TriangleMesh obj =
        loadMesh(meshPath("box.obj"), Eigen::Vector3d::Ones(), Eigen::Isometry3d::Identity(), MeshConvention::OmplApp);
    EXPECT_TRUE(obj.bounds().isApprox(loadMesh(meshPath("box.obj")).bounds(), 1e-12));
    EXPECT_STREQ(toString(MeshConvention::OmplApp), "ompl_app");
    EXPECT_EQ(parseMeshConvention("ros"), MeshConvention::Ros);
    EXPECT_EQ(parseMeshConvention("ompl_app"), MeshConvention::OmplApp);
    EXPECT_FALSE(parseMeshConvention("ROS").has_value());
}

GTEST_TEST(MeshCache, ConventionsAreCachedApart) {
    MeshCache cache;
    const std::string path = testMeshPath("zup-box.dae");
    const auto ros = cache.bvh(path);
    const auto app = cache.bvh(path, Eigen::Vector3d::Ones(), MeshConvention::OmplApp);
    EXPECT_NE(ros.get(), app.get());
    EXPECT_EQ(cache.fileLoads(), 2u);
    EXPECT_NEAR(ros->aabb_local.max_.z(), 3.0, 1e-9);
    EXPECT_NEAR(app->aabb_local.min_.z(), -2.0, 1e-9);
    EXPECT_EQ(cache.bvh(path, Eigen::Vector3d::Ones(), MeshConvention::OmplApp).get(), app.get());
}

GTEST_TEST(MeshCache, SameFileAndScaleLoadedOnce) {
    MeshCache cache;
    const auto a = cache.bvh(meshPath("box.obj"));
    const auto b = cache.bvh(std::string(SENSORPLAN_DATA_DIR) + "/meshes/../meshes/./box.obj");
    EXPECT_EQ(a.get(), b.get());
    EXPECT_EQ(cache.mesh(meshPath("box.obj")).get(), cache.get(meshPath("box.obj")).mesh.get());
    EXPECT_EQ(cache.fileLoads(), 1u);
    EXPECT_EQ(a->num_tris, 12);
    const auto c = cache.bvh(meshPath("box.obj"), Eigen::Vector3d(2, 2, 2));
    EXPECT_NE(a.get(), c.get());
    EXPECT_EQ(cache.fileLoads(), 2u);
    EXPECT_EQ(cache.size(), 2u);
    EXPECT_NEAR(c->aabb_local.max_.x(), 1.0, 1e-9);  // scaled geometry
    EXPECT_NEAR(a->aabb_local.max_.x(), 0.5, 1e-9);
}

// Setup: a cache asked twice for a missing file. Expect two InputErrors and nothing cached; after clear()
// a file is read again and the old geometry stays valid for its holders.
GTEST_TEST(MeshCache, FailuresNotCachedAndClearReloads) {
    MeshCache cache;
    EXPECT_THROW(cache.get(testMeshPath("no_such_mesh.stl")), InputError);
    EXPECT_THROW(cache.get(testMeshPath("no_such_mesh.stl")), InputError);
    EXPECT_EQ(cache.size(), 0u);
    const auto first = cache.bvh(meshPath("cylinder.ply"));
    cache.clear();
    EXPECT_EQ(cache.size(), 0u);
    const auto second = cache.bvh(meshPath("cylinder.ply"));
    EXPECT_NE(first.get(), second.get());
    EXPECT_EQ(first->num_tris, second->num_tris);
    EXPECT_EQ(cache.fileLoads(), 2u);
}

// Setup: PLY files with malformed headers: no end_header line (once only a comment mentioning it), a
// garbled property, a second "ply" line, a list whose count type is a float; and the same triangle with a
// good header. Expect an InputError naming the file, the header line and the problem for each bad one
// (assimp 5.2 hung on the first two and died of SIGSEGV or "double free" on headers like the others:
// found by tests/fuzz/fuzz_mesh), a triangle for the good one, so that the check refuses no good file.
GTEST_TEST(MeshLoading, AMalformedPlyHeaderIsRefusedBeforeAssimpReadsIt) {
    for (const std::string name : {"no-end-header.ply", "commented-end-header.ply"}) {
        const std::string path = testMeshPath(name);
        const std::string message = inputError([&] { loadMesh(path); });
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find("of the PLY header: unknown keyword \"0\""), std::string::npos) << message;
    }
    const testing::ScratchDir scratch("ply-header");
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n";
    const std::string body = "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    const auto write = [&](const std::string& name, const std::string& text) {
        const std::string path = (scratch.path() / name).string();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    };
    struct Case {
        std::string name, text, problem;
    };
    const std::vector<Case> cases = {
        {"garbled.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperro(erty float y\n" + body,
         "line 5 of the PLY header: unknown keyword \"properro(erty\""},
        {"twice.ply", "ply\nformat ascii 1.0\nply\n" + body, "line 3 of the PLY header: unknown keyword \"ply\""},
        {"listtype.ply", header.substr(0, header.size() - 39) + "property list float int vertex_indices\n" + body,
         "line 8 of the PLY header: expected \"property TYPE NAME\""},
        {"format.ply", "ply\nformat ascii 1.0\nformat ascii 1.0\n" + body, "line 3 of the PLY header: a second format"},
        {"binary.ply", "ply\nformat ascii 1.0\ncomment \x01\xff\nelement v\xfe \x01\n" + body,
         "line 4 of the PLY header: expected \"element NAME COUNT\" with a whole COUNT, in \"element v\\xfe "
         "\\x01\""},
    };
    for (const Case& c : cases) {
        const std::string path = write(c.name, c.text);
        const std::string message = inputError([&] { loadMesh(path); });
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(c.problem), std::string::npos) << c.name << ": " << message;
    }
    // Lists longer than the file (assimp reserved them up front: 25 GB for one face; fuzz_mesh), and a
    // list length that is no number.
    const std::string longList = write("long.ply", header + "end_header\n0 0 0\n1 0 0\n0 1 0\n3182628429 0 1 2\n");
    std::string m = inputError([&] { loadMesh(longList); });
    EXPECT_NE(m.find(longList), std::string::npos) << m;
    EXPECT_NE(m.find("PLY element \"face\" 0: a list of 3182628429 values, more than the 3 values left on its line"),
              std::string::npos)
        << m;
    m = inputError([&] { loadMesh(write("nolength.ply", header + "end_header\n0 0 0\n1 0 0\n0 1 0\n3x 0 1 2\n")); });
    EXPECT_NE(m.find("PLY element \"face\" 0: a list's length \"3x\" is no whole number"), std::string::npos) << m;
    EXPECT_EQ(loadMesh(write("triangle.ply", header + body)).triangles.size(), 1u);
    EXPECT_EQ(loadMesh(write("crlf.ply",
                             "ply\r\nformat ascii 1.0\r\ncomment crlf\r\nelement vertex 3\r\n"
                             "property float x\r\nproperty float y\r\nproperty float z\r\n"
                             "element face 1\r\nproperty list uchar int vertex_indices\r\n"
                             "end_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n"))
                  .triangles.size(),
              1u);
}

// Setup: environments/meshes/box.dae with one index of its <p> written "xgl0", and with one coordinate of
// its <float_array> written "0.5x". Expect an InputError naming the file, the element and the token for
// both (assimp 5.2 took 184 s and 19 GB on the first: found by tests/fuzz/fuzz_mesh); the file as it is loads.
GTEST_TEST(MeshLoading, AColladaNumberListWithANonNumberIsRefusedBeforeAssimpReadsIt) {
    std::ifstream in(meshPath("box.dae"));
    std::stringstream text;
    text << in.rdbuf();
    const std::string box = text.str();
    const testing::ScratchDir scratch("collada-lists");
    const auto edited = [&](const std::string& name, const std::string& from, const std::string& to) {
        std::string t = box;
        const std::size_t at = t.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) t.replace(at, from.size(), to);
        const std::string path = (scratch.path() / name).string();
        std::ofstream(path, std::ios::binary) << t;
        return path;
    };
    const std::string index = edited("index.dae", "<p>0 ", "<p>xgl0 ");
    std::string m = inputError([&] { loadMesh(index); });
    EXPECT_NE(m.find(index), std::string::npos) << m;
    EXPECT_NE(m.find("<p> holds \"xgl0\", which is no vertex index"), std::string::npos) << m;
    const std::size_t array = box.find("<float_array");
    ASSERT_NE(array, std::string::npos);
    const std::size_t first = box.find('>', array) + 1;
    const std::string number = box.substr(first, box.find(' ', first) - first);
    const std::string coordinate = edited("coordinate.dae", box.substr(array, first - array) + number,
                                          box.substr(array, first - array) + number + "x");
    m = inputError([&] { loadMesh(coordinate); });
    EXPECT_NE(m.find("<float_array> holds \"" + number + "x\", which is no number"), std::string::npos) << m;
    // A count that is no number (assimp wrote through a null pointer).
    const std::string count = edited("count.dae", "count=\"", "count=\"~");
    m = inputError([&] { loadMesh(count); });
    EXPECT_NE(m.find("count=\"~"), std::string::npos) << m;
    EXPECT_NE(m.find("is no whole number"), std::string::npos) << m;
    EXPECT_EQ(loadMesh(edited("same.dae", "<p>", "<p>")).triangles.size(),
              loadMesh(meshPath("box.dae")).triangles.size());
}

}  // namespace
}  // namespace sensorplan
