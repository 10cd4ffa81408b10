// Wall-clock milliseconds since a point in time: how every stage is timed.
#pragma once

#include <chrono>

namespace demold {

inline double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - t)
      .count();
}

}  // namespace demold
