#pragma once
// What the tests read of a PNG file without decoding it: the signature, the IHDR size, the byte count.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace sensorplan::testing {

struct PngHeader {
    bool png = false;  ///< the signature and an IHDR chunk first
    unsigned width = 0, height = 0;
    std::size_t bytes = 0;  ///< the file's size (a blank picture compresses to a few kB)
};

inline PngHeader readPngHeader(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    PngHeader h;
    h.bytes = b.size();
    if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || b.compare(12, 4, "IHDR") != 0) return h;
    const auto be32 = [&](std::size_t at) {
        return (static_cast<unsigned>(static_cast<unsigned char>(b[at])) << 24) |
               (static_cast<unsigned>(static_cast<unsigned char>(b[at + 1])) << 16) |
               (static_cast<unsigned>(static_cast<unsigned char>(b[at + 2])) << 8) |
               static_cast<unsigned>(static_cast<unsigned char>(b[at + 3]));
    };
    h.png = true;
    h.width = be32(16);
    h.height = be32(20);
    return h;
}

}  // namespace sensorplan::testing
