// Type 1 or type 2 of a fully inaccessible face (paper §3.2.2, Eq. 2), by
// rays: Bswept − O splits into several bodies exactly when the free space
// next to the face cannot reach the far end of the sweep.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "demold/part.hpp"

namespace demold {

class RayScene;

/// One column of the swept body: a ray origin just off the face.
struct SweepColumn {
  Vec3 origin;
};

/// Parameters of inaccessible_type (lengths in mm, set from the part).
struct SweepParams {
  Vec3 direction;  ///< unit sweep direction (+d or −d)
  /// Perpendicular faces are swept both ways (the paper's Bcombined, Eq. 4).
  bool two_sided = false;
  double step = 1e-5;     ///< how far past a hit the next ray starts, mm
  double overlap = 1e-4;  ///< free intervals must overlap this much, mm
  /// Hits followed along one column; one cut short in free space is
  /// followed on to the next material it enters (no path out seen).
  int max_layers = 32;
  int neighbours = 8;      ///< lateral links per column
  int max_columns = 1500;  ///< columns used (evenly thinned beyond this)
  /// Links beyond the face's own free space need a free ray across.
  bool lateral_check = true;
};

/// Symmetric k-nearest-neighbour links between 2D points: entry a lists a's
/// k nearest (by distance, ties by index) and every point that has a among
/// its own k nearest, in no set order (a point may appear twice). The
/// lateral links of inaccessible_type's columns, in the plane across the
/// sweep. Precondition: k < points.size() unless points has fewer than two.
std::vector<std::vector<uint32_t>> nearest_neighbours(
    const std::vector<std::pair<double, double>>& points, size_t k);

/// Moves each column whose `wire[c]` is set across `direction` (the sweep's
/// axis) towards the nearest column that is not, by `by` (mm; at most half
/// the way there). The other columns stay; with none, nothing moves.
/// Precondition: wire.size() == columns.size().
void inset_wire_columns(std::vector<SweepColumn>& columns,
                        const std::vector<bool>& wire, const Vec3& direction,
                        double by);

/// Keeps the columns that lie over face `face`: a ray from the column back
/// along −`direction` meets it first. Where none does, keeps them all.
void keep_columns_over_face(const RayScene& scene,
                            std::vector<SweepColumn>& columns,
                            const Vec3& direction, FaceId face);

/// Returns 1 if the free space touching the face is cut off from the end of
/// the sweep (Bswept − O has several bodies: one connected obstacle shadows
/// the face), else 2; 0 when every column runs straight out of the sweep
/// (or there is none): no column is then a path of the face's free space
/// (each is a sample its class did not count), and the sweep tells neither
/// type. A face's type is 2 where one of its regions' sweeps gives 2, else
/// 1 (exact's type 1 is 99 % of the fully inaccessible faces of the real
/// parts). Follows the columns through the layers of material
/// (up to max_layers, as far as the links need) and links free intervals of
/// neighbouring columns (nearest in the plane across the sweep) where they
/// overlap.
int inaccessible_type(const RayScene& scene, const TaggedMesh& mesh,
                      const std::vector<SweepColumn>& columns,
                      const SweepParams& params);

/// One sweep of inaccessible_types: its columns and parameters.
struct SweepJob {
  std::vector<SweepColumn> columns;
  SweepParams params;
};

/// inaccessible_type of every job, the same answers, faster: the first
/// free interval of every column of every job is traced in one bundle of
/// rays per layer, and each job's flood then traces its columns further,
/// one ray at a time, only where a neighbour's interval reaches past what
/// is known (a trace through every layer of every column, one ray at a
/// time, would be most of the rays' classification time on a part with
/// many inaccessible faces). The floods run in parallel (oneTBB).
std::vector<int> inaccessible_types(const RayScene& scene,
                                    const TaggedMesh& mesh,
                                    const std::vector<SweepJob>& jobs);

}  // namespace demold
