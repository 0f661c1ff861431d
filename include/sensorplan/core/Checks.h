#pragma once
/// @file Argument checks more than one class makes the same way.
#include <cstdint>
#include <string>

namespace sensorplan {

/// Refuses a grid of @p width x @p height cells that is empty or larger than @p maxCells.
/// @throws std::invalid_argument "<what>: width and height must be positive, got W x H" or
///         "<what>: W x H cells exceeds the limit of N".
void checkGridSize(const std::string& what, int width, int height, std::uint64_t maxCells);

}  // namespace sensorplan
