#pragma once
/// @file The non-empty slots of a bucket queue: a two-level bitmap (BucketQueue, StackBucketQueue).
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace sensorplan {

/// One bit per slot and one summary bit per 64-bit word, so the lowest set bit at or above a slot
/// is found in a few word scans however far apart the set bits are.
class SlotBitmap {
  public:
    /// Slots covered (a multiple of 4096).
    std::size_t size() const { return words_.size() * 64; }
    /// Covers at least @p slots slots (new ones clear).
    void resize(std::size_t slots) {
        const std::size_t n = (slots + 4095) / 4096 * 4096;
        words_.resize(n / 64, 0);
        summary_.resize(n / 4096, 0);
    }

    void set(std::size_t s) {
        words_[s / 64] |= std::uint64_t{1} << (s % 64);
        summary_[s / 4096] |= std::uint64_t{1} << (s / 64 % 64);
    }
    void reset(std::size_t s) {
        words_[s / 64] &= ~(std::uint64_t{1} << (s % 64));
        if (words_[s / 64] == 0) summary_[s / 4096] &= ~(std::uint64_t{1} << (s / 64 % 64));
    }

    /// The lowest set slot at or above @p from. @pre some slot at or above it is set
    /// @throws std::logic_error when none is (a broken caller)
    std::size_t findFrom(std::size_t from) const {
        std::size_t w = from / 64;
        std::uint64_t bits = words_[w] & (~std::uint64_t{0} << (from % 64));
        if (bits != 0) return 64 * w + lowestBit(bits);
        ++w;  // the next non-empty word, through the summary
        std::size_t g = w / 64;
        if (g >= summary_.size()) throw std::logic_error("SlotBitmap: no slot set above the lowest");
        std::uint64_t sum = summary_[g] & (~std::uint64_t{0} << (w % 64));
        while (sum == 0) {
            if (++g >= summary_.size()) throw std::logic_error("SlotBitmap: no slot set above the lowest");
            sum = summary_[g];
        }
        w = 64 * g + lowestBit(sum);
        return 64 * w + lowestBit(words_[w]);
    }

    /// Calls f(slot) for every set slot, lowest first (f may reset bits).
    template <class F>
    void forEach(F&& f) const {
        for (std::size_t w = 0; w < words_.size(); ++w)
            for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1) f(64 * w + lowestBit(bits));
    }

    void clearAll() {
        std::fill(words_.begin(), words_.end(), 0);
        std::fill(summary_.begin(), summary_.end(), 0);
    }

  private:
    /// @pre bits != 0
    static std::size_t lowestBit(std::uint64_t bits) { return static_cast<std::size_t>(__builtin_ctzll(bits)); }

    std::vector<std::uint64_t> words_;    // bit s: slot s is set
    std::vector<std::uint64_t> summary_;  // bit w: words_[w] != 0
};

}  // namespace sensorplan
