#pragma once
/// @file Vertex ids numbered as mixed-radix digits (a regular lattice), decoded without division.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sensorplan/core/Types.h"

namespace sensorplan {

/// Ids of a regular lattice: id = d_0 + r_0 (d_1 + r_1 (d_2 + ...)), digit j in [0, r_j), digit
/// 0 least significant; a wrapping digit is a circle (r_j - 1 and 0 are one apart). Digits are
/// read with an exact division by multiplication (two multiplications and a correction per
/// digit, every digit independent of the others), where `v % r` and `v / r` cost a chain of
/// 64-bit divisions: the focused marker computes a lattice's L1 heuristic once per queue
/// operation, and with divisions that was half its time on a 10-joint arm.
class MixedRadixIds {
  public:
    /// @param radices one per digit, each >= 1, their product below 2^63
    /// @param wraps one per digit (or empty: none wraps)
    /// @throws std::invalid_argument for a radix of 0, sizes that differ, or too large a product
    MixedRadixIds(const std::vector<std::uint32_t>& radices, const std::vector<bool>& wraps);

    std::size_t size() const { return digits_.size(); }

    /// Digit @p j of @p v. @pre j < size()
    std::uint32_t digit(VertexId v, std::size_t j) const {
        const Digit& d = digits_[j];
        const std::uint64_t q = j == 0 ? v : quotient(v, d.stride);
        return static_cast<std::uint32_t>(q - d.radix.d * quotient(q, d.radix));
    }

    /// Every digit of @p v into @p out (size() of them).
    void decode(VertexId v, std::uint32_t* out) const {
        for (std::size_t j = 0; j < digits_.size(); ++j) out[j] = digit(v, j);
    }

    /// L1 over the digits between @p v and the decoded digits @p t, the short way round on
    /// wrapping digits.
    std::uint64_t distance(VertexId v, const std::uint32_t* t) const {
        std::uint64_t sum = 0;
        for (std::size_t j = 0; j < digits_.size(); ++j) sum += digitDistance(j, digit(v, j), t[j]);
        return sum;
    }

    /// |x - y| on digit @p j, the short way round when it wraps. @pre j < size(), x, y < its radix
    std::uint32_t digitDistance(std::size_t j, std::uint32_t x, std::uint32_t y) const {
        std::uint32_t diff = x > y ? x - y : y - x;
        if (digits_[j].wrap) {
            const std::uint32_t around = static_cast<std::uint32_t>(digits_[j].radix.d) - diff;
            diff = around < diff ? around : diff;
        }
        return diff;
    }

    /// L1 between two ids (as distance(a, decoded b)).
    std::uint64_t distance(VertexId a, VertexId b) const;

    /// Whether every digit fits one 64-bit word of bit fields (pack()): the sum over digits of
    /// the bits of r_j - 1 is at most 64.
    bool packable() const { return packedBits_ <= 64; }
    /// The digits of @p v as bit fields of one word, digit 0 lowest, each as wide as its radix
    /// needs (a 10-joint lattice of 31 steps: 50 bits). A packed word gives its digits back with
    /// a shift and a mask where an id costs two multiplications per digit: the focused marker
    /// keeps its queue's items packed and re-keys them from the word. @pre packable()
    std::uint64_t pack(VertexId v) const {
        std::uint64_t p = 0;
        for (std::size_t j = 0; j < digits_.size(); ++j) p |= std::uint64_t{digit(v, j)} << digits_[j].shift;
        return p;
    }
    /// The id whose digits @p p holds (pack()'s inverse). @pre packable()
    VertexId unpack(std::uint64_t p) const {
        VertexId v = 0;
        for (const Digit& d : digits_) v += ((p >> d.shift) & d.mask) * d.stride.d;
        return v;
    }
    /// Digit @p j of a packed word: (p >> packedShift(j)) & packedMask(j). @pre packable()
    std::uint32_t packedDigit(std::uint64_t p, std::size_t j) const {
        return static_cast<std::uint32_t>((p >> digits_[j].shift) & digits_[j].mask);
    }
    unsigned packedShift(std::size_t j) const { return digits_[j].shift; }
    std::uint64_t packedMask(std::size_t j) const { return digits_[j].mask; }
    /// The radix of digit @p j.
    std::uint32_t radix(std::size_t j) const { return static_cast<std::uint32_t>(digits_[j].radix.d); }

  private:
    /// Division by d as a multiplication by m = floor((2^64 - 1) / d): the product's high half is
    /// the quotient or at most two below it, fixed up from the remainder.
    struct Divisor {
        std::uint64_t d = 1;
        std::uint64_t m = ~std::uint64_t{0};
    };
    static Divisor divisor(std::uint64_t d) { return Divisor{d, ~std::uint64_t{0} / d}; }
    static std::uint64_t quotient(std::uint64_t n, const Divisor& dv) {
        std::uint64_t q = static_cast<std::uint64_t>((static_cast<unsigned __int128>(n) * dv.m) >> 64);
        std::uint64_t r = n - q * dv.d;
        // n (2^64 - 1 - d) / (d 2^64) < n m / 2^64 gives q > n / d - 2: at most two corrections.
        if (r >= dv.d) {
            ++q;
            r -= dv.d;
            if (r >= dv.d) ++q;
        }
        return q;
    }
    struct Digit {
        Divisor stride;  // the product of the radices below this digit
        Divisor radix;
        bool wrap = false;
        unsigned shift = 0;      // pack(): the digit's lowest bit ...
        std::uint64_t mask = 0;  // ... and its bits' mask, shifted down
    };
    std::vector<Digit> digits_;
    unsigned packedBits_ = 0;  // pack()'s word: the digits' bits in all
};

}  // namespace sensorplan
