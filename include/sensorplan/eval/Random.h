#pragma once
/// @file The experiments' random numbers: seeded streams that give the same numbers on every platform.
#include <cstdint>
#include <string>

namespace sensorplan::eval {

/// A small deterministic generator (SplitMix64 seeding a xoshiro256**). The standard library's
/// distributions are implementation-defined, so the experiments draw through these members only:
/// the same seed gives the same problems with any compiler and any number of threads.
class Rng {
  public:
    explicit Rng(std::uint64_t seed);

    /// The stream of trial @p index of experiment @p experiment under the user's @p seed: each
    /// trial has its own generator, so trials can run on any thread in any order.
    static Rng forTrial(std::uint64_t seed, const std::string& experiment, std::uint64_t index);

    std::uint64_t next();
    /// Uniform in [0, n). @pre n > 0
    std::uint64_t below(std::uint64_t n);
    /// Uniform integer in [lo, hi]. @pre lo <= hi
    int between(int lo, int hi);
    /// Uniform in [0, 1).
    double unit();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

  private:
    std::uint64_t s_[4];
};

/// SplitMix64 finaliser: a well-mixed 64-bit hash of @p x.
std::uint64_t mix64(std::uint64_t x);

}  // namespace sensorplan::eval
