// How faces are sampled, shared by the B-rep path (brep/face_samples.cpp)
// and the mesh path (mesh/mesh_part.cpp), so both place the same number of
// samples the same way.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "demold/brep.hpp"

namespace demold {

/// Interior samples of a face of `area` when the solid's faces total
/// `total_area`: the solid's budget spread by area, clamped per face.
/// @param area the face's area, mm²
/// @param total_area the solid's area, mm²
/// @param params samples_per_solid, min_ and max_samples_per_face
inline int interior_sample_count(double area, double total_area,
                                 const LoadParams& params) {
  const double share = total_area > 0 ? area / total_area : 0.0;
  const long wanted = std::lround(params.samples_per_solid * share);
  const long lo = std::max(0, params.min_samples_per_face);
  const long hi = std::max<long>(lo, params.max_samples_per_face);
  return static_cast<int>(std::clamp(wanted, lo, hi));
}

/// Barycentric weights of the k-th point of the R2 low-discrepancy sequence
/// (1/g and 1/g² for the plastic number g), mapped uniformly onto a
/// triangle: evenly spread points in any number.
inline std::array<double, 3> r2_barycentric(int k) {
  constexpr double kPlastic = 1.32471795724474602596;
  constexpr double kR2a = 1.0 / kPlastic;
  constexpr double kR2b = 1.0 / (kPlastic * kPlastic);
  const auto fraction = [](double x) { return x - std::floor(x); };
  const double r = std::sqrt(fraction(0.5 + kR2a * k));
  const double s = fraction(0.5 + kR2b * k);
  return {1 - r, r * (1 - s), r * s};
}

}  // namespace demold
