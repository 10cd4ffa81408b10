// The parting line (docs/design/parting-line.md): where the faces the core
// forms meet the faces the cavity forms, with the silhouette curves that
// split dual faces between the halves, chained into loops. Plain C++ on
// PartData (edges with exact lengths from brep/) and the classes.
#pragma once

#include <vector>

#include "demold/accessibility.hpp"
#include "demold/part.hpp"

namespace demold {

struct PartingParams {
  /// Pieces whose ends lie within this many deflections join (a silhouette
  /// traced on the mesh ends within about one of the edge it meets).
  /// Default 3.
  double join_deflections = 3.0;
  /// A loop with a silhouette piece (traced on the mesh) is planar within
  /// this many deflections; one of B-rep edges only within its edges'
  /// tolerances plus 1e-6 of the part's diagonal. Default 2.
  double planar_deflections = 2.0;
};

/// One closed loop (or an open chain) of the parting line.
struct PartingLoop {
  std::vector<EdgeId> edges;  ///< B-rep edges on it (whole or in part)
  /// Dual faces whose silhouette it follows (split between the halves).
  std::vector<FaceId> silhouette_faces;
  double length = 0;  ///< mm
  bool closed = false;
  bool planar = false;
  /// With planar: the plane n.x = offset, n unit with n.d >= 0.
  Vec3 plane_normal;
  double plane_offset = 0;
  std::vector<Vec3> points;  ///< the loop as a polyline (drawing)
};

struct PartingLine {
  std::vector<PartingLoop> loops;  ///< closed loops first, longest first
  int closed_loops = 0;
  int planar_loops = 0;
};

/// The mold half (+1 cavity, -1 core, 0 neither: a side core) that forms a
/// face at a point whose outward normal is n, by the face's classes: a
/// perpendicular face both halves could form goes with the cavity (the
/// parting line runs along its -d end); a dual face split between the halves
/// by the side n faces. Index FaceId - 1 of the result of parting_sides.
struct FaceSide {
  int half = 0;        ///< +1, -1 or 0
  bool split = false;  ///< dual, split at its silhouette: half by n.d
};
std::vector<FaceSide> parting_sides(const AccessResult& access);

/// The parting line of `part` along access.direction.
PartingLine find_parting_line(const PartData& part, const AccessResult& access,
                              const PartingParams& params = {});

}  // namespace demold
