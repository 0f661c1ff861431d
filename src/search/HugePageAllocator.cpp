#include "sensorplan/search/HugePageAllocator.h"

#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sensorplan {
namespace {

constexpr std::size_t kHuge = std::size_t{1} << 21;

}  // namespace

// Why: on this project's virtual machines a 4 KiB page fault costs microseconds. Filling a 16 MiB
// array took 48 ms with small pages and 0.2 ms with huge ones, and a search growing its tables
// must stop within a planner's time limit.
void* allocateHugePageArray(std::size_t bytes) {
    void* p = nullptr;
    if (bytes >= kHuge) {
        const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
        p = std::aligned_alloc(kHuge, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        if (p != nullptr) madvise(p, rounded, MADV_HUGEPAGE);
#endif
    } else {
        p = std::malloc(bytes == 0 ? 1 : bytes);
    }
    if (p == nullptr) throw std::bad_alloc();
    return p;
}

void freeHugePageArray(void* p) noexcept {
    std::free(p);
}

}  // namespace sensorplan
