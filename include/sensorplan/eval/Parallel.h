#pragma once
/// @file The thread pool behind the experiments' trials.
#include <cstddef>
#include <functional>

namespace sensorplan::eval {

/// Runs @p count calls of @p work(index) on @p threads threads (0 = hardware concurrency),
/// reporting each finished index to @p progress (may be empty) as (done, count). An exception
/// in any call is rethrown after every thread has stopped.
void parallelFor(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace sensorplan::eval
