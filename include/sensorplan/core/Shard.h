#pragma once
/// @file One of N disjoint slices of a sweep (`reproduce --shard K/N`, `benchmark --shard K/N`):
/// the unit of work a cluster's array task, or one of GNU parallel's jobs, runs (docs/CLUSTERS.md).
#include <cstddef>
#include <string>

#include "sensorplan/core/Parsed.h"

namespace sensorplan {

/// Shard @c index of @c count. Which work is whose is the command's to say: `reproduce` gives trial i
/// of every problem set to shard i % count (owns), `benchmark` gives each shard a block of run
/// indices (block). Every trial or run draws from a stream seeded by its own index, so a result does
/// not depend on the shard that ran it.
struct Shard {
    std::size_t index = 0;
    std::size_t count = 1;  ///< 1: the whole sweep

    bool owns(std::size_t i) const { return i % count == index; }
    /// How many of items 0..n-1 owns() gives this shard.
    std::size_t share(std::size_t n) const { return n > index ? (n - index + count - 1) / count : 0; }
    /// The block [first, last) of items 0..n-1 that is this shard's when they are cut in count
    /// consecutive blocks whose sizes differ by at most one.
    std::size_t blockBegin(std::size_t n) const { return index * n / count; }
    std::size_t blockEnd(std::size_t n) const { return (index + 1) * n / count; }
};

/// The largest N of --shard K/N.
inline constexpr std::size_t kMaxShards = 100000;

/// "K/N" (decimal, 0 <= K < N <= kMaxShards) as a Shard, or the reason it is not one. Never throws.
Parsed<Shard> shardNamed(const std::string& text);

}  // namespace sensorplan
