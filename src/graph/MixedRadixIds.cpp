#include "sensorplan/graph/MixedRadixIds.h"

#include <stdexcept>
#include <string>

namespace sensorplan {

MixedRadixIds::MixedRadixIds(const std::vector<std::uint32_t>& radices, const std::vector<bool>& wraps) {
    if (!wraps.empty() && wraps.size() != radices.size())
        throw std::invalid_argument("MixedRadixIds: " + std::to_string(wraps.size()) + " wrap flags for " +
                                    std::to_string(radices.size()) + " digits");
    std::uint64_t stride = 1;
    for (std::size_t j = 0; j < radices.size(); ++j) {
        if (radices[j] == 0) throw std::invalid_argument("MixedRadixIds: digit " + std::to_string(j) + " has radix 0");
        Digit d;
        d.stride = divisor(stride);
        d.radix = divisor(radices[j]);
        d.wrap = !wraps.empty() && wraps[j];
        unsigned bits = 0;  // of radix - 1
        while (bits < 32 && (std::uint64_t{radices[j] - 1} >> bits) != 0) ++bits;
        d.shift = packedBits_ < 64 ? packedBits_ : 0;  // (past 64 bits: not packable, never read)
        d.mask = (std::uint64_t{1} << bits) - 1;
        packedBits_ += bits;
        digits_.push_back(d);
        if (stride > (std::uint64_t{1} << 63) / radices[j])
            throw std::invalid_argument("MixedRadixIds: the radices' product reaches 2^63");
        stride *= radices[j];
    }
}

std::uint64_t MixedRadixIds::distance(VertexId a, VertexId b) const {
    std::uint32_t t[64];
    if (digits_.size() > 64) {
        std::vector<std::uint32_t> many(digits_.size());
        decode(b, many.data());
        return distance(a, many.data());
    }
    decode(b, t);
    return distance(a, t);
}

}  // namespace sensorplan
