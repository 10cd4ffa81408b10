// Caps the address space of this process (analyze and compare's
// --max-memory; screen's worker processes), so that a part that would take
// the machine down fails alone: allocations then fail, and the stage that
// made them reports kOutOfMemory.
#pragma once

#include <sys/resource.h>

namespace demold {

/// Caps RLIMIT_AS at `mb` megabytes; 0 or less: no cap. Async-signal-safe
/// (callable between fork and exec).
inline void cap_address_space(double mb) {
  if (!(mb > 0)) return;
  rlimit lim;
  lim.rlim_cur = lim.rlim_max = static_cast<rlim_t>(mb * 1024.0 * 1024.0);
  setrlimit(RLIMIT_AS, &lim);
}

}  // namespace demold
