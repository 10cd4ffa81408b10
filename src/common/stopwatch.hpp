// Wall-clock milliseconds since a point in time: how every stage is timed.
#pragma once

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <string>

namespace demold {

inline double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - t)
      .count();
}

/// Milliseconds since this process started: a forked process's fork, an
/// executed one's exec (Linux's start time in /proc/self/stat, in clock
/// ticks, usually of 10 ms), or 0 where it cannot be read.
inline double ms_since_process_start() {
  std::ifstream in("/proc/self/stat");
  std::string stat;
  std::getline(in, stat);
  const size_t comm_end = stat.rfind(')');  // the name may hold spaces
  if (comm_end == std::string::npos) return 0;
  std::string field;
  size_t pos = comm_end + 2;
  // Field 22, starttime; field 3 (the state) follows the name.
  for (int i = 3; i <= 22 && pos < stat.size(); ++i) {
    const size_t end = stat.find(' ', pos);
    field = stat.substr(pos, end - pos);
    pos = end == std::string::npos ? stat.size() : end + 1;
  }
  timespec now{};
  const long ticks = sysconf(_SC_CLK_TCK);
  if (field.empty() || ticks <= 0 || clock_gettime(CLOCK_BOOTTIME, &now) != 0)
    return 0;
  const double start_ms = std::stod(field) * 1000.0 / ticks;
  const double now_ms = now.tv_sec * 1000.0 + now.tv_nsec / 1e6;
  return now_ms > start_ms ? now_ms - start_ms : 0;
}

}  // namespace demold
