#include "MeshHeader.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "sensorplan/core/Error.h"
#include "sensorplan/core/Text.h"

namespace sensorplan::collision_detail {

namespace {

/// A PLY header is a few lines; one that has not ended by then is left to assimp to refuse.
constexpr std::size_t kMaxPlyHeader = 64 * 1024;

std::string prefix(const std::string& path) {
    return "mesh file \"" + path + "\": ";
}

/// Bytes of a PLY scalar type, 0 for an unknown one.
std::uint64_t plyTypeBytes(const std::string& type) {
    static const std::map<std::string, std::uint64_t> kBytes = {
        {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},  {"short", 2}, {"int16", 2},
        {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},  {"uint", 4},  {"uint32", 4},
        {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
    const auto it = kBytes.find(type);
    return it == kBytes.end() ? 0 : it->second;
}

struct PlyElement {
    std::string name;
    unsigned long long count = 0;
    std::uint64_t leastBytes = 0;  ///< the fewest bytes one element takes in the file's format
};

void checkPly(const std::string& path, const std::string& head, std::uintmax_t bytes) {
    std::istringstream lines(head);
    std::string line;
    bool ascii = true, ended = false;
    std::vector<PlyElement> elements;
    std::size_t headerBytes = 0;
    while (std::getline(lines, line)) {
        headerBytes += line.size() + 1;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "format") {
            std::string format;
            words >> format;
            ascii = format == "ascii";
        } else if (keyword == "element") {
            PlyElement e;
            std::string count;
            words >> e.name >> count;
            // A count that is no whole number is assimp's to refuse; only a readable one is checked.
            if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 19)
                return;
            e.count = std::stoull(count);
            elements.push_back(e);
        } else if (keyword == "property" && !elements.empty()) {
            std::string type;
            words >> type;
            if (type == "list") {
                std::string countType;
                words >> countType;
                // An empty list still writes its length: one number (ascii: a digit and a separator).
                elements.back().leastBytes += ascii ? 2 : plyTypeBytes(countType);
            } else {
                elements.back().leastBytes += ascii ? 2 : plyTypeBytes(type);
            }
        } else if (keyword == "end_header") {
            ended = true;
            break;
        }
    }
    if (!ended) return;
    const std::uintmax_t body = bytes > headerBytes ? bytes - headerBytes : 0;
    long double needed = 0;
    for (const PlyElement& e : elements) {
        // An element without properties still takes a line in an ascii file; in a binary one it is
        // nothing, so a count of them beyond the file's size is refused all the same.
        const std::uint64_t least = std::max<std::uint64_t>(1, e.leastBytes);
        needed += static_cast<long double>(e.count) * static_cast<long double>(least);
        if (needed > static_cast<long double>(body))
            throw InputError(prefix(path) + "the PLY header declares " + std::to_string(e.count) + " \"" +
                             quotedPrefix(e.name, 40) + "\" elements of at least " + std::to_string(least) +
                             (least == 1 ? " byte" : " bytes") + " each, more than the file holds (" +
                             std::to_string(body) + " bytes after the header, " + std::to_string(bytes) + " in all)");
    }
}

void checkBinaryStl(const std::string& path, const std::string& head, std::uintmax_t bytes) {
    if (bytes < 84 || head.size() < 84) return;  // too short for a binary STL: assimp reads it as ascii or refuses it
    std::uint32_t triangles = 0;
    std::memcpy(&triangles, head.data() + 80, 4);  // little-endian, as the format and every platform we build on
    const std::uint64_t needed = 84 + 50 * std::uint64_t{triangles};
    if (needed == bytes) return;
    // An ascii STL ("solid ...") has text where the count would be: only refuse it when assimp would
    // take it for binary anyway, its 32-bit size check wrapping around to the file's size.
    const bool looksAscii = head.compare(0, 5, "solid") == 0;
    const bool wraps = static_cast<std::uint32_t>(needed) == static_cast<std::uint32_t>(bytes);
    if ((looksAscii && !wraps) || needed < bytes) return;
    throw InputError(prefix(path) + "the binary STL header declares " + std::to_string(triangles) +
                     " triangles (84 + 50 bytes each = " + std::to_string(needed) + " bytes), but the file has " +
                     std::to_string(bytes) + " bytes");
}

}  // namespace

void checkMeshHeader(const std::string& path, std::uintmax_t bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;  // assimp says why it cannot open it
    std::string head(static_cast<std::size_t>(std::min<std::uintmax_t>(bytes, kMaxPlyHeader)), '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    if (head.compare(0, 4, "ply\n") == 0 || head.compare(0, 5, "ply\r\n") == 0) return checkPly(path, head, bytes);
    if (toLower(std::filesystem::path(path).extension().string()) == ".stl") checkBinaryStl(path, head, bytes);
}

}  // namespace sensorplan::collision_detail
