// The real parts of ../shared/datasets/real (DEMOLD_SHARED_DIR) for the
// tests that name one; they skip when it is absent (a fresh clone).
#pragma once

#include <cstdio>
#include <string>

namespace demold {

/// Path of `relative` under datasets/real, or "" when it cannot be opened.
inline std::string real_part_or_empty(const std::string& relative) {
  const std::string path =
      std::string(DEMOLD_SHARED_DIR) + "/datasets/real/" + relative;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "";
  std::fclose(f);
  return path;
}

}  // namespace demold
