// Keeps freed memory in the process for reuse (glibc malloc), called first
// thing by the CLI.
//
// By default glibc serves blocks of 128 KB and more with their own mmap
// (raising the threshold as such blocks are freed), and gives the top of the
// heap back to the system past 128 KB free. Every stage of demold (reading,
// meshing, the ray bundles, the exact workers' results) allocates and frees
// large blocks, so each reuse came back as fresh pages, and each page costs
// a fault on first touch. On this project's machines (virtual, where a
// fault costs ~13 us) that was a third of the fast path: occt/screw.step
// along +x, 117 ms -> 71 ms in total (tessellation 32 -> 14 ms);
// occt/r103ec.stp 558 -> 360-480 ms; results unchanged.
#pragma once

#include <malloc.h>

namespace demold {

/// Blocks up to 32 MB (glibc's maximum threshold) come from the heap, the
/// heap is never trimmed, and it grows 16 MB at a time. The pad counts
/// against --max-memory's address-space cap, the retained memory does not
/// raise the peak. Returns false when glibc refused a setting (nothing then
/// changes but speed).
inline bool keep_freed_memory() {
  bool ok = mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1;
  ok = mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1 && ok;
  ok = mallopt(M_TOP_PAD, 16 << 20) == 1 && ok;
  return ok;
}

}  // namespace demold
