// The real parts of ../shared/datasets/real (DEMOLD_SHARED_DIR) for the
// tests that name one; they skip when it is absent (a fresh clone).
#pragma once

#include <cstdio>
#include <string>

#include "demold/exact.hpp"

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

/// Budgets for the exact checks of a real part's faces in a test: 60 s a
/// face, 120 s in all, and the whole face budget for the Eq. 2 type (the
/// defaults, 1 s, 3 s and a quarter, are for interactive use). Budgets are
/// wall-clock: on a loaded machine a test must not fail by a budget.
inline ExactParams patient_exact() {
  ExactParams p;
  p.face_timeout_s = 60;
  p.part_timeout_s = 120;
  p.type_budget_fraction = 1.0;
  return p;
}

}  // namespace demold
