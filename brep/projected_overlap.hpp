// Private to brep/: whether two faces' meshes, projected along d on the
// plane across it, overlap. The exact path uses it to drop sweeps that
// cannot shadow a face before any boolean runs (ExactContext::shadow_tools).
// Plain C++ on the tagged mesh: no OCCT.
#pragma once

#include <vector>

#include "demold/part.hpp"

namespace demold {
namespace brep_detail {

/// The triangles of every face of a part, projected along the unit `d`.
/// Built lazily per face; not thread-safe.
class ProjectedFaces {
 public:
  ProjectedFaces(const PartData& part, const Vec3& d);

  /// Whether the projections of faces `a` and `b` overlap by more than
  /// `depth` mm. depth > 0: they must interpenetrate that deep (touching
  /// along a shared edge is no overlap); depth < 0: they count as
  /// overlapping unless a gap wider than -depth separates them. Triangles of
  /// no projected area (walls along d) are left out: they cover nothing.
  /// Conservative: may answer true for a pair within the tolerance at a
  /// corner (the test uses the triangles' edge normals only), never false
  /// for a pair that overlaps.
  bool overlap(FaceId a, FaceId b, double depth);
  /// Whether the projection of face `b` comes within `gap` mm of that of
  /// face `a`, whose triangles of no projected area count too (as the
  /// segments they project to): for a face `a` along d, whose projection
  /// is its outline, what `overlap` cannot tell. Conservative like overlap.
  bool near(FaceId a, FaceId b, double gap);

 private:
  struct Tri2 {
    double x[3], y[3];
    double lo_x, hi_x, lo_y, hi_y;
    bool flat;  ///< of no projected area
  };
  const std::vector<Tri2>& of(FaceId id);
  /// Whether a triangle of a and one of b overlap by more than `depth`
  /// (see overlap); a's flat triangles count when `flat_a`.
  bool any_pair_overlaps(FaceId a, FaceId b, double depth, bool flat_a);

  const PartData& part_;
  Vec3 e1_, e2_;
  std::vector<std::vector<Tri2>> tris_;
  std::vector<char> done_;
};

}  // namespace brep_detail
}  // namespace demold
