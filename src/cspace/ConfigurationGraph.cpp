#include "sensorplan/cspace/ConfigurationGraph.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sensorplan {

namespace {
constexpr std::uint32_t kNoCell = 0xffffffffu;  // a vertex in no task cell (taskGroups' scratch)
}  // namespace

std::optional<TaskGroups> ConfigurationGraph::taskGroups(const TaskMap& map, std::size_t cellCount,
                                                         const std::function<bool()>& shouldStop,
                                                         unsigned threads) const {
    if (!vertexCount())
        throw std::logic_error("taskGroups: " + std::to_string(idBound()) + " vertices are too many to enumerate");
    const std::uint64_t n = idBound();
    TaskGroups groups(cellCount, n);
    constexpr std::uint64_t kChunk = 1u << 16;
    if (threads <= 1 || n < 2 * kChunk || cellCount >= kNoCell) {
        for (VertexId v = 0; v < n; ++v) {
            if (v % 4096 == 0 && shouldStop && shouldStop()) return std::nullopt;
            if (!isVertex(v)) continue;
            const std::optional<std::size_t> c = map(configuration(v));
            if (c && *c < cellCount) groups.add(v, *c);
        }
        return groups;
    }
    // Polled before any work, as the serial loop polls at vertex 0: otherwise, when the other threads
    // take every chunk before the caller takes one, a stop asked from the outset went unseen.
    if (shouldStop && shouldStop()) return std::nullopt;
    // Each vertex's cell, chunk by chunk on every thread; then the groups in id order.
    std::vector<std::uint32_t> cellOf(static_cast<std::size_t>(n), kNoCell);
    std::atomic<std::uint64_t> next{0};
    std::atomic<bool> stop{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto work = [&](bool caller) {
        try {
            for (std::uint64_t begin; !stop && (begin = next.fetch_add(kChunk)) < n;) {
                if (caller && shouldStop && shouldStop()) {
                    stop = true;
                    break;
                }
                const std::uint64_t end = std::min(n, begin + kChunk);
                for (VertexId v = begin; v < end; ++v) {
                    if (!isVertex(v)) continue;
                    const std::optional<std::size_t> c = map(configuration(v));
                    if (c && *c < cellCount) cellOf[static_cast<std::size_t>(v)] = static_cast<std::uint32_t>(*c);
                }
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(errorMutex);
            if (!error) error = std::current_exception();
            stop = true;
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, false);
    work(true);
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    if (stop) return std::nullopt;
    for (VertexId v = 0; v < n; ++v)
        if (cellOf[static_cast<std::size_t>(v)] != kNoCell) groups.add(v, cellOf[static_cast<std::size_t>(v)]);
    return groups;
}

}  // namespace sensorplan
