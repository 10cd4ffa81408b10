// Whether two faces' meshes, projected along d on the plane across it,
// overlap, and whether one lies in front of the other there. The exact path
// uses it to drop sweeps that cannot shadow a face before any boolean runs
// (shadow_tools), the hybrid policy to tell a thin face that hangs over a
// face from one that only stands beside it (mark_thin_occluders). Plain C++
// on the tagged mesh.
#pragma once

#include <vector>

#include "demold/part.hpp"

namespace demold {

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
  /// Whether a triangle of `b` overlaps one of `a` by more than `depth` mm
  /// (as in overlap) and reaches more than `lead` mm beyond it along
  /// `toward` (+d or -d): b's farthest corner along `toward` passes a's
  /// nearest by `lead`. Only such a b can shadow a along `toward`; a face
  /// that rises beside a, touching its outline, does not overlap it.
  /// Conservative: a pair whose triangles span each other's depths counts.
  /// `a_facing`, `b_facing` (+1: along +d, -1: along -d, 0: any way): only
  /// the parts of a and b facing that way count, for a silhouette piece of
  /// a dual face, whose sweep covers only the projection of its own side.
  /// A triangle is left out only when its normal points away from the
  /// wanted side by more than kFacingSlack (n.d beyond it), so that no
  /// triangle that may hold a point of the piece is lost: a triangle's
  /// normal is off the surface's by up to the tessellation's angular
  /// deflection (20 degrees by default).
  bool overlap_in_front(FaceId a, FaceId b, double depth, int toward,
                        double lead, int a_facing = 0, int b_facing = 0);
  /// Where `b` may shadow `a` along `toward` (+1: +d, -1: -d): for each pair
  /// of triangles that overlap_in_front(a, b, depth, toward, lead, toward,
  /// -toward) would count (a's triangle facing along `toward`, b's back,
  /// within kFacingSlack), the
  /// point of their projections' common polygon where b's triangle lies
  /// farthest in front of a's, half way in toward the polygon's centroid
  /// (off both triangles' edges), on a's triangle: a mesh point of
  /// face a, from which an exact line tells whether b's shadow is real.
  /// At most `max_points`, spread evenly over the pairs in mesh order; none
  /// when no such pair overlaps by a polygon of positive area. With
  /// `centroids`, also each point's polygon centroid on a's triangle, in
  /// the same order (a start farther from the triangles' edges).
  std::vector<Vec3> shadow_points(FaceId a, FaceId b, double depth, int toward,
                                  double lead, size_t max_points,
                                  std::vector<Vec3>* centroids = nullptr);
  /// sin 30 degrees: the default angular deflection of 20 degrees, and a
  /// margin for the normal's turn inside a triangle.
  static constexpr double kFacingSlack = 0.5;

 private:
  struct Tri2 {
    double x[3], y[3];
    double lo_x, hi_x, lo_y, hi_y;
    double z[3];        ///< the corners along d
    double lo_d, hi_d;  ///< span along d
    double nd;          ///< n.d of the triangle's unit normal
    bool flat;          ///< of no projected area
  };
  const std::vector<Tri2>& of(FaceId id);
  /// Whether a triangle of a and one of b overlap by more than `depth`
  /// (see overlap); a's flat triangles count when `flat_a`; with `toward`
  /// (+1 or -1), b's triangle must also pass a's by `lead` along toward x d.
  bool any_pair_overlaps(FaceId a, FaceId b, double depth, bool flat_a,
                         int toward = 0, double lead = 0, int a_facing = 0,
                         int b_facing = 0);

  const PartData& part_;
  Vec3 d_, e1_, e2_;
  std::vector<std::vector<Tri2>> tris_;
  std::vector<char> done_;
};

}  // namespace demold
