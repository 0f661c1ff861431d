#pragma once
/// @file The suppression node of the subsumption architecture (thesis fig. 3-1, Brooks [10]).
#include <cstdint>
#include <optional>

namespace sensorplan {

/// An "S" node: a higher layer's output, when it gives one, replaces the lower layer's on the wire
/// they share ("the mechanism allows higher level behaviours to override lower level behaviours",
/// ch. 3.1). A behaviour that has nothing to say outputs std::nullopt and lets the lower one through.
template <class T>
class Suppressor {
  public:
    std::optional<T> step(const std::optional<T>& lower, const std::optional<T>& higher) {
        if (higher) {
            if (lower) ++suppressed_;
            return higher;
        }
        return lower;
    }
    /// Steps on which a lower output was present and replaced.
    std::uint64_t suppressed() const { return suppressed_; }

  private:
    std::uint64_t suppressed_ = 0;
};

}  // namespace sensorplan
