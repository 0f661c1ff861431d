#include "sensorplan/collision/TriangleMesh.h"

#include "MeshHeader.h"
#include "Values.h"

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tinyxml2.h>
#include <assimp/Importer.hpp>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

namespace sensorplan {

namespace {

using collision_detail::vectorText;

std::string prefix(const std::string& path) {
    return "mesh file \"" + path + "\": ";
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
    Eigen::Matrix4d r;
    r << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
    return r;
}

/// Collects the triangles of node and its children; counts meshes without triangles.
class Collector {
  public:
    Collector(const aiScene& scene, const std::string& path, const Eigen::Vector3d& scale,
              const Eigen::Isometry3d& pose, TriangleMesh& out)
        : scene_(scene), path_(path), out_(out) {
        outer_ = pose.matrix() * Eigen::Vector4d(scale.x(), scale.y(), scale.z(), 1.0).asDiagonal();
    }

    void walk(const aiNode& node, const Eigen::Matrix4d& parent, int depth) {
        // Assimp readers build trees, but a hand-made file could nest absurdly deep; stop well before the stack does.
        if (depth > 1000) throw InputError(prefix(path_) + "node tree deeper than 1000 levels");
        const Eigen::Matrix4d transform = parent * toEigen(node.mTransformation);
        for (unsigned i = 0; i < node.mNumMeshes; ++i) {
            if (node.mMeshes[i] >= scene_.mNumMeshes)
                throw InputError(prefix(path_) + "node \"" + node.mName.C_Str() + "\" refers to mesh " +
                                 std::to_string(node.mMeshes[i]) + " of " + std::to_string(scene_.mNumMeshes));
            addMesh(*scene_.mMeshes[node.mMeshes[i]], transform, node);
        }
        for (unsigned i = 0; i < node.mNumChildren; ++i) walk(*node.mChildren[i], transform, depth + 1);
    }

    std::size_t meshesWithoutTriangles() const { return withoutTriangles_; }

    /// Whether some triangle collected so far has an area once placed (not every vertex on one line).
    bool anyTriangleHasArea() const {
        for (const auto& t : out_.triangles) {
            const Eigen::Vector3d& a = out_.vertices[t[0]];
            if ((out_.vertices[t[1]] - a).cross(out_.vertices[t[2]] - a).squaredNorm() > 0.0) return true;
        }
        return false;
    }

  private:
    void addMesh(const aiMesh& mesh, const Eigen::Matrix4d& nodeTransform, const aiNode& node) {
        std::size_t triangles = 0;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) triangles += mesh.mFaces[f].mNumIndices == 3 ? 1 : 0;
        if (triangles == 0) {
            ++withoutTriangles_;
            return;
        }
        const Eigen::Matrix4d m = outer_ * nodeTransform;
        const int base = static_cast<int>(out_.vertices.size());
        out_.vertices.reserve(out_.vertices.size() + mesh.mNumVertices);
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            const Eigen::Vector3d raw(p.x, p.y, p.z);
            const Eigen::Vector3d world = (m * raw.homogeneous()).head<3>();
            if (!world.allFinite()) {
                throw InputError(prefix(path_) + "vertex " + std::to_string(v) + where(mesh, node) +
                                 " is not finite: " + vectorText(raw) +
                                 (raw.allFinite() ? " becomes " + vectorText(world) : std::string()));
            }
            if (world.cwiseAbs().maxCoeff() > kMaxMeshCoordinate) {
                throw InputError(prefix(path_) + "vertex " + std::to_string(v) + where(mesh, node) + " " +
                                 vectorText(raw) + " becomes " + vectorText(world) + " in the scene, more than " +
                                 formatNumber(kMaxMeshCoordinate) +
                                 " m from the origin along an axis (a file in other units? give its scale)");
            }
            out_.vertices.push_back(world);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;
            const std::array<int, 3> t{base + static_cast<int>(face.mIndices[0]),
                                       base + static_cast<int>(face.mIndices[1]),
                                       base + static_cast<int>(face.mIndices[2])};
            if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // zero area after joining vertices
            out_.triangles.push_back(t);
        }
    }

    static std::string where(const aiMesh& mesh, const aiNode& node) {
        std::string out;
        if (mesh.mName.length > 0) out += std::string(" of mesh \"") + mesh.mName.C_Str() + "\"";
        if (node.mName.length > 0) out += std::string(" in node \"") + node.mName.C_Str() + "\"";
        return out;
    }

    const aiScene& scene_;
    const std::string& path_;
    TriangleMesh& out_;
    Eigen::Matrix4d outer_;
    std::size_t withoutTriangles_ = 0;
};

/// @p text with bytes that are no printable ASCII shown as \xNN (a binary file's bytes in a message).
std::string printable(const std::string& text) {
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c >= 0x20 && c < 0x7f)
            out += ch;
        else
            out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
    return out;
}

struct PlyElement {
    std::string name;
    unsigned long long count = 0;
    std::vector<bool> lists;  ///< per property: a list (count, then values) or one value
};

/// Assimp 5.2 reserves an ascii PLY list's values as soon as it reads the list's count: one face saying
/// it has 3182628429 vertices made it ask for 25 GB, 391578577 took minutes (found by tests/fuzz/fuzz_mesh).
/// So the body is walked once, line by line as assimp reads it and value by value as the header lays it
/// out, and a list longer than the values left on its line is refused. A body that ends early is left
/// to assimp, which refuses it.
void requireAsciiPlyListsFit(const std::string& path, std::size_t headerBytes,
                             const std::vector<PlyElement>& elements) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(headerBytes));
    std::ostringstream text;
    text << in.rdbuf();
    const std::string body = text.str();
    // Assimp reads an ascii element per line; so does this walk.
    std::istringstream lines(body);
    std::string line;
    const auto nextLine = [&](std::vector<std::string>& tokens) {
        while (std::getline(lines, line)) {
            std::istringstream words(line);
            tokens.clear();
            for (std::string t; words >> t;) tokens.push_back(t);
            if (!tokens.empty()) return true;
        }
        return false;
    };
    std::vector<std::string> tokens;
    for (const PlyElement& e : elements)
        for (unsigned long long i = 0; i < e.count; ++i) {
            if (!nextLine(tokens)) return;
            std::size_t at = 0;
            for (const bool list : e.lists) {
                if (at >= tokens.size()) break;
                const std::string& t = tokens[at++];
                if (!list) continue;
                if (t.size() > 19 || t.find_first_not_of("0123456789") != std::string::npos)
                    throw InputError(prefix(path) + "PLY element \"" + printable(quotedPrefix(e.name, 40)) + "\" " +
                                     std::to_string(i) + ": a list's length \"" + printable(quotedPrefix(t, 40)) +
                                     "\" is no whole number");
                const unsigned long long n = std::stoull(t);
                if (n > tokens.size() - at)
                    throw InputError(prefix(path) + "PLY element \"" + printable(quotedPrefix(e.name, 40)) + "\" " +
                                     std::to_string(i) + ": a list of " + t + " values, more than the " +
                                     std::to_string(tokens.size() - at) + " values left on its line");
                at += static_cast<std::size_t>(n);
            }
        }
}

/// Assimp 5.2's PLY reader is not safe on a malformed header: it never returns on a .ply file whose
/// header has no end_header line (it seeks at the end of the file forever: a 20-byte
/// "ply\nformat ascii 1.0\n" hung the CLI), and reads out of bounds on headers with a garbled
/// property or a second "ply" or "format" line (the CLI died of SIGSEGV or "double free"). Both found
/// by tests/fuzz/fuzz_mesh. So a .ply file's header is checked line by line against the format
/// (paulbourke.net/dataformats/ply) before assimp sees it: "ply", one "format", "comment" and
/// "obj_info" lines, "element NAME COUNT", "property TYPE NAME", "property list TYPE TYPE NAME",
/// "end_header".
void requireWellFormedPlyHeader(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension != ".ply") return;
    constexpr std::size_t kMaxHeader = 64 * 1024;
    std::ifstream in(path, std::ios::binary);
    std::string head(kMaxHeader, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    static const std::set<std::string> kTypes = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                                 "float", "double", "int8",    "uint8",  "int16", "uint16",
                                                 "int32", "uint32", "float32", "float64"};
    static const std::set<std::string> kCountTypes = {"char", "uchar", "short", "ushort", "int",   "uint",
                                                      "int8", "uint8", "int16", "uint16", "int32", "uint32"};
    std::istringstream lines(head);
    int number = 0;
    bool format = false, element = false, ascii = false;
    std::vector<PlyElement> elements;
    std::size_t headerBytes = 0;
    for (std::string line; std::getline(lines, line);) {
        ++number;
        headerBytes += line.size() + 1;
        const auto bad = [&](const std::string& what) {
            throw InputError(prefix(path) + "line " + std::to_string(number) + " of the PLY header: " + what +
                             ", in \"" + printable(quotedPrefix(line, 60)) + "\"");
        };
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string word; words >> word;) w.push_back(word);
        if (number == 1) {
            if (w.size() != 1 || w[0] != "ply") bad("a PLY file starts with a line \"ply\"");
            continue;
        }
        const std::string keyword = w.empty() ? "" : w[0];
        if (keyword == "comment" || keyword == "obj_info") continue;
        if (keyword == "end_header") {
            if (!format) bad("end_header before a format line");
            if (ascii) requireAsciiPlyListsFit(path, headerBytes, elements);
            return;
        }
        if (keyword == "format") {
            if (format) bad("a second format line");
            if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian") ||
                w[2] != "1.0")
                bad("expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
            format = true;
            ascii = w[1] == "ascii";
        } else if (keyword == "element") {
            if (!format) bad("an element before the format line");
            if (w.size() != 3 || w[2].find_first_not_of("0123456789") != std::string::npos || w[2].size() > 19)
                bad("expected \"element NAME COUNT\" with a whole COUNT");
            element = true;
            elements.push_back({w[1], std::stoull(w[2]), {}});
        } else if (keyword == "property") {
            if (!element) bad("a property before any element");
            const bool list = w.size() == 5 && w[1] == "list" && kCountTypes.count(w[2]) && kTypes.count(w[3]);
            const bool scalar = w.size() == 3 && kTypes.count(w[1]);
            if (!list && !scalar) bad("expected \"property TYPE NAME\" or \"property list TYPE TYPE NAME\"");
            elements.back().lists.push_back(list);
        } else {
            bad("unknown keyword \"" + printable(quotedPrefix(keyword, 20)) +
                "\" (a header line, or the data before an end_header line)");
        }
    }
    if (number == 0) return;  // empty: refused before
    throw InputError(prefix(path) + "the PLY header has no end_header line" +
                     (head.size() == kMaxHeader ? " in its first " + std::to_string(kMaxHeader) + " bytes" : ""));
}

/// Assimp 5.2's Collada reader takes a token that is no number in an index list for a huge one: a
/// 2 kB box.dae with "xgl0" among the indices of its <p> made the CLI take 184 s and 19 GB (found by
/// tests/fuzz/fuzz_mesh). So the number lists of a Collada file (<float_array>, <int_array>, and the
/// index lists <p>, <v>, <vcount>, <h>) are checked to hold only numbers before assimp reads it. A
/// file tinyxml2 cannot parse is left to assimp, which says why.
void requireNumericColladaLists(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string xml = text.str();
    if (extension != ".dae" && xml.substr(0, 4096).find("<COLLADA") == std::string::npos) return;
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return;
    std::vector<const tinyxml2::XMLElement*> todo{doc.RootElement()};
    while (!todo.empty()) {
        const tinyxml2::XMLElement* e = todo.back();
        todo.pop_back();
        if (e == nullptr) continue;
        for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
        const std::string name = e->Name();
        // Counts, strides, offsets and sets are whole numbers (assimp read count="~4" as garbage and
        // wrote through a null pointer: SIGSEGV; fuzz_mesh).
        for (const char* attribute : {"count", "stride", "offset", "set"}) {
            const char* value = e->Attribute(attribute);
            if (value == nullptr) continue;
            const std::string v = value;
            if (v.empty() || v.size() > 9 || v.find_first_not_of("0123456789") != std::string::npos)
                throw InputError(prefix(path) + "line " + std::to_string(e->GetLineNum()) + ": <" + name + " " +
                                 attribute + "=\"" + printable(quotedPrefix(v, 40)) +
                                 "\"> is no whole number (at most 999999999)");
        }
        const bool floats = name == "float_array", ints = name == "int_array";
        if (!floats && !ints && name != "p" && name != "v" && name != "vcount" && name != "h") continue;
        std::istringstream tokens(e->GetText() ? e->GetText() : "");
        for (std::string t; tokens >> t;) {
            bool ok = false;
            if (floats) {
                char* end = nullptr;
                std::strtod(t.c_str(), &end);
                ok = end != t.c_str() && *end == '\0';
            } else {
                const std::size_t digits = ints && (t[0] == '-' || t[0] == '+') ? 1 : 0;
                ok = t.size() > digits && t.find_first_not_of("0123456789", digits) == std::string::npos;
            }
            if (!ok)
                throw InputError(prefix(path) + "line " + std::to_string(e->GetLineNum()) + ": <" + name +
                                 "> holds \"" + printable(quotedPrefix(t, 40)) + "\", which is no " +
                                 (floats ? "number"
                                  : ints ? "whole number"
                                         : "vertex index (a whole number from 0)"));
        }
    }
}

}  // namespace

Eigen::AlignedBox3d TriangleMesh::bounds() const {
    Eigen::AlignedBox3d box;
    for (const auto& v : vertices) box.extend(v);
    return box;
}

const char* toString(MeshConvention convention) {
    return convention == MeshConvention::OmplApp ? "ompl_app" : "ros";
}

std::optional<MeshConvention> parseMeshConvention(std::string_view text) {
    if (text == "ros") return MeshConvention::Ros;
    if (text == "ompl_app") return MeshConvention::OmplApp;
    return std::nullopt;
}

TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale, const Eigen::Isometry3d& pose,
                      MeshConvention convention) {
    if (!scale.allFinite() || (scale.array() <= 0.0).any())
        throw InputError(prefix(path) + "scale must be positive and finite, got " + vectorText(scale));
    if (!pose.matrix().allFinite()) throw InputError(prefix(path) + "pose is not finite");

    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) throw InputError(prefix(path) + "file does not exist");
    if (!fs::is_regular_file(status)) throw InputError(prefix(path) + "not a regular file");
    const auto bytes = fs::file_size(path, ec);
    if (ec) throw InputError(prefix(path) + "cannot read the file size: " + ec.message());
    if (bytes == 0) throw InputError(prefix(path) + "file is empty (0 bytes)");
    if (bytes > kMaxMeshBytes)
        throw InputError(prefix(path) + "file is " + std::to_string(bytes) + " bytes, more than the " +
                         std::to_string(kMaxMeshBytes >> 20) + " MiB a mesh file may have");
    collision_detail::checkMeshHeader(path, bytes);

    Assimp::Importer importer;
    // sensorplan is z-up: take Collada coordinates as written (ros) instead of letting assimp turn
    // them y-up, unless the file is to be read as OMPL.app reads it.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, convention == MeshConvention::Ros);
    // Read first, then post-process: a file of only points or lines should be reported as that, not as
    // the validation failure ("mesh contains no faces") the post-processing step would turn it into.
    requireWellFormedPlyHeader(path);
    requireNumericColladaLists(path);
    const aiScene* scene = importer.ReadFile(path, 0);
    if (scene == nullptr) throw InputError(prefix(path) + "cannot be read: " + importer.GetErrorString());
    // Before the post-processing: joining identical vertices loses a NaN vertex of a later STL
    // facet without a word (a NaN equals nothing), where the OBJ of the same mesh is refused.
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        for (unsigned v = 0; v < scene->mMeshes[m]->mNumVertices; ++v) {
            const aiVector3D& p = scene->mMeshes[m]->mVertices[v];
            const Eigen::Vector3d raw(p.x, p.y, p.z);
            if (!raw.allFinite())
                throw InputError(prefix(path) + "vertex " + std::to_string(v) + " of mesh " + std::to_string(m) +
                                 " is not finite: " + vectorText(raw));
        }
    std::size_t polygons = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f)
            polygons += scene->mMeshes[m]->mFaces[f].mNumIndices >= 3 ? 1 : 0;
    if (polygons == 0 || scene->mRootNode == nullptr) {
        throw InputError(prefix(path) + "contains no triangles" +
                         (scene->mNumMeshes == 0
                              ? std::string(" (no meshes)")
                              : " (its " + std::to_string(scene->mNumMeshes) + " mesh(es) hold only points or lines)"));
    }
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                           aiProcess_ValidateDataStructure;
    scene = importer.ApplyPostProcessing(flags);
    if (scene == nullptr) throw InputError(prefix(path) + "cannot be read: " + importer.GetErrorString());

    TriangleMesh out;
    out.source = path;
    Collector collector(*scene, path, scale, pose, out);
    collector.walk(*scene->mRootNode, Eigen::Matrix4d::Identity(), 0);
    if (out.triangles.empty()) {
        throw InputError(prefix(path) + "contains no triangles (" + std::to_string(scene->mNumMeshes) + " mesh(es), " +
                         std::to_string(collector.meshesWithoutTriangles()) +
                         " placed in the scene with only points or lines)");
    }
    // A Collada <unit meter="0"> (or node transforms that flatten every triangle) leaves triangles that
    // touch nothing: an obstacle that is not there, which no check would report.
    if (!collector.anyTriangleHasArea())
        throw InputError(prefix(path) + "each of its " + std::to_string(out.triangles.size()) +
                         " triangles has zero area once scaled and placed (its unit or node transforms shrink "
                         "it to a point or a line)");
    return out;
}

}  // namespace sensorplan
