#pragma once
/// @file What a mesh file's header promises, checked against the file's size before assimp reads it.
/// Internal to src/collision.
#include <cstdint>
#include <string>

namespace sensorplan::collision_detail {

/// Refuses, before any allocation, a mesh file whose header declares more data than the file holds:
/// a PLY header (ascii or binary) whose element counts times the fewest bytes one element can take
/// exceed the bytes after the header, or a binary STL (a .stl file, @p path's extension) whose
/// triangle count needs more than 84 + 50 bytes per triangle than the file has. assimp reserves
/// memory for the declared counts (24-32 GB for a 1 kB file) before reading any.
/// @p bytes is the file's size. @throws InputError naming the file, the declared count and the size.
void checkMeshHeader(const std::string& path, std::uintmax_t bytes);

}  // namespace sensorplan::collision_detail
