#pragma once
/// @file An allocator for large per-vertex arrays that asks Linux for transparent huge pages.
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sensorplan {

/// Arrays of 2 MiB or more are 2 MiB-aligned and advised MADV_HUGEPAGE, so touching them costs one
/// page fault per 2 MiB instead of one per 4 KiB. On this project's virtual machines a 4 KiB fault
/// costs microseconds: filling a 16 MiB array took 48 ms with small pages and 0.2 ms with huge
/// ones, and a search growing its tables must stop within a planner's time limit. Smaller arrays
/// use plain malloc. Elsewhere than Linux, or when the kernel says no, the advice is simply ignored.
template <class T>
class HugePageAllocator {
  public:
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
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
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) {
        std::free(p);
    }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }
    template <class U>
    bool operator!=(const HugePageAllocator<U>&) const {
        return false;
    }

  private:
    static constexpr std::size_t kHuge = std::size_t{1} << 21;
};

}  // namespace sensorplan
