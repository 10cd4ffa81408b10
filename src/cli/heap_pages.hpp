// Backs this process's heap with transparent huge pages.
//
// Why: on the machines measured here a page fault costs microseconds (the
// VM's paging is paravirtualised), and the classification builds its ray
// bundles and sample records in fresh memory: on small parts, faulting in
// the pages of a few vectors can be half the fast path's time (benchmarks
// in docs/benchmarks/). Debian's kernels have
// transparent huge pages on `madvise`, and glibc (2.36) advises its heap only
// when the environment says so at start-up (GLIBC_TUNABLES), too late for a
// process to choose: this reserves a stretch of the heap and advises it.
#pragma once

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace demold {

struct HeapPagesParams {
  /// Bytes of heap to reserve (address space only: a page costs memory when
  /// first touched). Cut to an eighth of RLIMIT_AS when that is set, so a
  /// --max-memory cap keeps its room for what does not come from the heap.
  size_t reserve_bytes = size_t{256} << 20;
  /// Blocks up to this size come from the heap (glibc's default starts at
  /// 128 KiB): a vector of rays is then on huge pages, and a freed one's
  /// pages are reused rather than unmapped.
  size_t mmap_threshold_bytes = size_t{32} << 20;
};

struct HeapPagesResult {
  /// The advised range, [begin, end); empty when nothing was advised.
  uintptr_t begin = 0, end = 0;
  bool advised() const { return end > begin; }
};

/// Reserves `reserve_bytes` at the top of the main heap and advises it for
/// huge pages. Call from the main thread before the work allocates (it
/// grows the heap once; later growth is plain). Does nothing when
/// DEMOLD_NO_HUGE_PAGES is set (to anything but "" or "0"), or where the
/// heap cannot grow. Where the kernel has transparent huge pages off, the
/// advice is taken and has no effect.
inline HeapPagesResult back_heap_with_huge_pages(
    const HeapPagesParams& params = {}) {
  HeapPagesResult result;
  const char* off = std::getenv("DEMOLD_NO_HUGE_PAGES");
  if (off && *off && !(off[0] == '0' && off[1] == '\0')) return result;
  size_t reserve = params.reserve_bytes;
  rlimit lim;
  if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
    reserve = std::min<size_t>(reserve, lim.rlim_cur / 8);
  constexpr size_t kHuge = size_t{2} << 20;
  if (reserve < 4 * kHuge) return result;
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(params.mmap_threshold_bytes));
  // Freed memory stays in the heap: the reservation must not be trimmed.
  mallopt(M_TRIM_THRESHOLD,
          static_cast<int>(std::min<size_t>(2 * reserve, size_t{1} << 30)));
  // One block larger than the heap's free top makes malloc grow the heap by
  // the block plus the pad: the reservation, in one piece.
  mallopt(M_TOP_PAD, static_cast<int>(reserve));
  const size_t top = mallinfo2().keepcost;
  void* block = std::malloc(top + 4096);
  mallopt(M_TOP_PAD, 128 * 1024);  // glibc's default again
  if (!block) return result;
  const uintptr_t begin =
      (reinterpret_cast<uintptr_t>(block) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = reinterpret_cast<uintptr_t>(sbrk(0)) & ~(kHuge - 1);
  std::free(block);
  if (end <= begin || end - begin < reserve / 2) return result;
  if (madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) != 0)
    return result;
  result.begin = begin;
  result.end = end;
  return result;
}

}  // namespace demold
