#include "sensorplan/search/HugePageAllocator.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sensorplan {
namespace {

constexpr std::size_t kHuge = kHugePageBytes;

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

namespace {

std::size_t roundedUp(std::size_t bytes) {
    return (bytes + kHuge - 1) / kHuge * kHuge;
}

}  // namespace

// Why: a table that doubles must not stop the search while its new half is filled. A fresh
// anonymous mapping reads as zero and is filled one page at a time when first written, so the
// cost of a large allocation is spread over the operations that use it (VertexMap stores a free
// slot as zero for this reason).
#if defined(__linux__)
namespace {

/// A fresh anonymous mapping of @p rounded bytes (a multiple of 2 MiB), 2 MiB-aligned so the
/// kernel can back it with huge pages.
void* alignedMapping(std::size_t rounded) {
    void* raw = mmap(nullptr, rounded + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto base = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (base + kHuge - 1) / kHuge * kHuge;
    const std::size_t head = aligned - base, tail = kHuge - head;
    if (head > 0) munmap(raw, head);
    if (tail > 0) munmap(reinterpret_cast<void*>(aligned + rounded), tail);
    return reinterpret_cast<void*>(aligned);
}

void adviseHuge(void* p, std::size_t rounded) {
#if defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);
#else
    (void)p;
    (void)rounded;
#endif
}

}  // namespace
#endif

void* allocateZeroedHugePageArray(std::size_t bytes, [[maybe_unused]] std::size_t hugeFrom) {
#if defined(__linux__)
    if (bytes >= hugeFrom) {
        const std::size_t rounded = roundedUp(bytes);
        void* p = alignedMapping(rounded);
        adviseHuge(p, rounded);
        return p;
    }
#endif
    void* p = std::calloc(bytes == 0 ? 1 : bytes, 1);
    if (p == nullptr) throw std::bad_alloc();
    return p;
}

void freeZeroedHugePageArray(void* p, std::size_t bytes, [[maybe_unused]] std::size_t hugeFrom) noexcept {
    if (p == nullptr) return;
#if defined(__linux__)
    if (bytes >= hugeFrom) {
        munmap(p, roundedUp(bytes));
        return;
    }
#endif
    std::free(p);
}

// Why: a hash table that doubles by allocating a second table holds both while it moves its
// entries (the focused marker's states on the 15-link horn: an old 6 and a new 12 MiB, 18 of the
// run's 29.9 MiB peak). Remapped, the old pages become the first part of the new array: no copy,
// and no second table.
void* growZeroedHugePageArray(void* p, std::size_t oldBytes, std::size_t newBytes) {
    if (p == nullptr || oldBytes == 0) return allocateZeroedHugePageArray(newBytes);
    if (newBytes <= oldBytes) return p;
#if defined(__linux__) && defined(MREMAP_MAYMOVE) && defined(MREMAP_FIXED)
    if (oldBytes >= kHuge) {
        const std::size_t from = roundedUp(oldBytes), to = roundedUp(newBytes);
        if (to == from) return p;
        if (mremap(p, from, to, 0) != MAP_FAILED) {  // extended where it is: the address space after it was free
            adviseHuge(p, to);
            return p;
        }
        void* window = alignedMapping(to);  // (2 MiB-aligned, so the moved huge pages stay whole)
        void* q = mremap(p, from, to, MREMAP_MAYMOVE | MREMAP_FIXED, window);
        if (q == MAP_FAILED) {
            munmap(window, to);
            throw std::bad_alloc();
        }
        adviseHuge(q, to);
        return q;
    }
#endif
    void* q = allocateZeroedHugePageArray(newBytes);  // (small: a copy of under 2 MiB)
    std::memcpy(q, p, oldBytes);
    freeZeroedHugePageArray(p, oldBytes);
    return q;
}

void zeroHugePageArray(void* p, std::size_t bytes, [[maybe_unused]] std::size_t hugeFrom) noexcept {
    if (p == nullptr) return;
#if defined(__linux__)
    if (bytes >= hugeFrom && madvise(p, roundedUp(bytes), MADV_DONTNEED) == 0) return;
#endif
    std::memset(p, 0, bytes);
}

}  // namespace sensorplan
