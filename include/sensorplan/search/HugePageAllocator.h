#pragma once
/// @file An allocator for large per-vertex arrays (VertexMap) that asks Linux for transparent huge pages.
#include <cstddef>

namespace sensorplan {

/// The size of a transparent huge page: arrays this large get huge pages unless told otherwise.
constexpr std::size_t kHugePageBytes = std::size_t{1} << 21;

/// Allocates @p bytes: arrays of 2 MiB or more 2 MiB-aligned and advised MADV_HUGEPAGE (one page
/// fault per 2 MiB instead of per 4 KiB when touched), smaller ones by plain malloc. Elsewhere
/// than Linux, or when the kernel says no, the advice is ignored.
/// @throws std::bad_alloc when no memory is left
void* allocateHugePageArray(std::size_t bytes);
/// Frees what allocateHugePageArray returned.
void freeHugePageArray(void* p) noexcept;

/// Allocates @p bytes that read as zero without being written first: arrays of @p hugeFrom bytes or
/// more are fresh anonymous mappings (2 MiB-aligned, rounded up to whole huge pages, advised
/// MADV_HUGEPAGE), so allocating costs no time proportional to the size and a page costs memory
/// (resident set) only once it is written; smaller ones come from calloc. What VertexMap's tables
/// grow into without a pause. A @p hugeFrom below kHugePageBytes trades up to 2 MiB of resident
/// memory for the small-page faults of an array whose pages all get written (VertexMap's filled tables).
/// @throws std::bad_alloc when no memory is left
void* allocateZeroedHugePageArray(std::size_t bytes, std::size_t hugeFrom = kHugePageBytes);
/// Frees what allocateZeroedHugePageArray(@p bytes, @p hugeFrom) returned.
void freeZeroedHugePageArray(void* p, std::size_t bytes, std::size_t hugeFrom = kHugePageBytes) noexcept;
/// Enlarges an array from allocateZeroedHugePageArray(@p oldBytes) (or null; the default @p hugeFrom)
/// to @p newBytes, its first @p oldBytes kept, the rest reading as zero; returns where it now is (the
/// old pointer is then invalid). A large array is remapped (mremap): its pages move, none is copied,
/// and no second copy is ever resident.
/// @throws std::bad_alloc when no memory is left (the array is then unchanged)
void* growZeroedHugePageArray(void* p, std::size_t oldBytes, std::size_t newBytes);
/// Makes an array from allocateZeroedHugePageArray(@p bytes, @p hugeFrom) read as zero again; a large one
/// gives its pages back (they are zero-filled again when next touched) instead of being written.
void zeroHugePageArray(void* p, std::size_t bytes, std::size_t hugeFrom = kHugePageBytes) noexcept;

/// A standard allocator over allocateHugePageArray; all instances are interchangeable.
template <class T>
class HugePageAllocator {
  public:
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) { return static_cast<T*>(allocateHugePageArray(n * sizeof(T))); }
    void deallocate(T* p, std::size_t) { freeHugePageArray(p); }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
    template <class U>
    bool operator!=(const HugePageAllocator<U>&) const {
        return false;
    }
};

}  // namespace sensorplan
