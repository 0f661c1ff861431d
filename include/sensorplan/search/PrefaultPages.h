#pragma once
/// @file Faulting a fresh array's pages in with one call (VertexMap's hash tables).
#include <cstddef>

namespace sensorplan {

/// Asks the kernel to back the whole pages inside [@p p, @p p + @p bytes) with writable memory
/// now, in one call (Linux's MADV_POPULATE_WRITE), instead of one page fault at a time as they are
/// first touched. For an array every page of which is about to be written anyway (a hash table:
/// its entries land all over it). Ranges under 64 KiB, other systems and kernels that refuse are
/// left alone: then nothing changes but the timing.
void prefaultPages(void* p, std::size_t bytes) noexcept;

}  // namespace sensorplan
