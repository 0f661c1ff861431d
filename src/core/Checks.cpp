#include "sensorplan/core/Checks.h"

#include <stdexcept>

namespace sensorplan {

void checkGridSize(const std::string& what, int width, int height, std::uint64_t maxCells) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument(what + ": width and height must be positive, got " + std::to_string(width) + " x " +
                                    std::to_string(height));
    if (static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) > maxCells)
        throw std::invalid_argument(what + ": " + std::to_string(width) + " x " + std::to_string(height) +
                                    " cells exceeds the limit of " + std::to_string(maxCells));
}

}  // namespace sensorplan
