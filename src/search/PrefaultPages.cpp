#include "sensorplan/search/PrefaultPages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace sensorplan {

// Why: on this project's virtual machines a page fault costs about 5 us (the 7-link chain horn:
// 1,900 faults, a seventh of OSP's time), and a fresh hash table is read (the zero page mapped)
// and then written (faulted again) page by page as its entries spread over it. One populate call
// for the table does the same allocation and zeroing without a trap per page.
void prefaultPages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
    constexpr std::size_t kMinBytes = std::size_t{1} << 16;
    if (p == nullptr || bytes < kMinBytes) return;
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto begin = (reinterpret_cast<std::uintptr_t>(p) + page - 1) / page * page;
    const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) / page * page;
    if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#else
    (void)p;
    (void)bytes;
#endif
}

}  // namespace sensorplan
