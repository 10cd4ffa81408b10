// The phases of classify_accessibility (paper §3 with ray bundles in place of
// the swept-body booleans), each a function on plain data so that each can be
// tested on its own (tests/classify/test_ray_bundles.cpp,
// test_ray_tallies.cpp, test_doubtful_samples.cpp):
//
//   set_up_samples        regions of one orientation, samples for unsampled
//                         regions
//   build_ray_bundles     one ray per sample (two for a perpendicular region)
//   trace_ray_bundles     first casts, back-facing facets crossed
//   recast_doubtful_starts  casts from closer where a ray started inside or
//                         grazed a curved face
//   recast_free_from_closer free rays off curved faces cast from closer
//                         (offset_sensitive)
//   interpret_rays        tallies per region, reasons, occluders, records
//   classify_faces        region and face classes from the tallies
//   mark_beside_unsampled_pieces
//   select_doubtful_samples  the samples hybrid's exact lines re-decide
//   assign_sweep_types    Eq. 2 type of fully inaccessible faces (and of the
//                         partial ones that hybrid's lines may block)
#pragma once

#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "demold/accessibility.hpp"
#include "demold/ray_origin.hpp"
#include "demold/rays.hpp"
#include "inaccessible_type.hpp"

namespace demold::access_phases {

/// The part, the scene, the direction and every length and angle the
/// phases derive from AccessParams (see there for the rules).
class ClassifyContext {
 public:
  /// `direction` need not be unit; `d` is. `part` and `scene` must outlive
  /// the context.
  ClassifyContext(const PartData& part, const RayScene& scene,
                  const Vec3& direction, const AccessParams& params);

  const PartData& part;
  const RayScene& scene;
  const AccessParams& params;
  Vec3 d;
  /// Where every ray starts and which back-facing facets it crosses: the
  /// one rule the release checks share (include/demold/ray_origin.hpp).
  ProbeOrigins origins;
  double size, deflection;
  double offset;    ///< rays off curved directed faces, mm
  double near_hit;  ///< hits nearer than this are within the error
  double sin_band, sin_near, sin_grazing, sin_close_hit;

  /// How far a curved perpendicular face fi (index into part.faces) is
  /// probed from (ProbeOrigins::curved_perpendicular_offset).
  double curved_perp_offset(uint32_t fi) const;
  /// The exact normal at the centroid of mesh triangle t (the facet's own
  /// where its face has none); computed for all triangles on first use.
  const Vec3& exact_normal(uint32_t t) const;
  /// Whether face `id` (1-based) exists and is planar.
  bool planar(FaceId id) const;
  /// A first hit on a facet's back (more than grazing): the ray started
  /// inside the meshed solid.
  bool starts_inside(const Ray& r, const RayHit& h) const;
  /// A hit within the grazing angle of a curved face's facet.
  bool grazes_curved(const Ray& r, const RayHit& h) const;

 private:
  mutable std::vector<Vec3> exact_normals_;
};

/// The exact surface normal at each mesh triangle's centroid
/// (FaceData::triangle_normals), the facet's own where a face has none.
std::vector<Vec3> exact_triangle_normals(const PartData& part);

/// Every face's regions and the samples that probe them.
struct SampleSet {
  /// Per face, its regions of one orientation (split_regions).
  std::vector<std::vector<RegionAccess>> regions;
  /// Per mesh triangle, its region's index within its face; -1: none.
  std::vector<int32_t> region_of_triangle;
  /// Per face, samples for regions that fewer than three of the face's
  /// interior samples fall in (a thin sliver of a dual face past its
  /// silhouette): the centroids of their largest triangles, at most three,
  /// weighing the region's area between them. Indexed after the face's own
  /// samples.
  std::vector<std::vector<FaceSample>> extra;

  /// Sample si of face fi: its own, then the extra ones.
  const FaceSample& at(const PartData& part, uint32_t fi, uint32_t si) const {
    const auto& own = part.faces[fi].samples;
    return si < own.size() ? own[si] : extra[fi][si - own.size()];
  }
};

/// Regions and the extra samples of every face.
SampleSet set_up_samples(const ClassifyContext& ctx);

/// One ray's provenance. Perpendicular samples cast two rays, +d then -d,
/// stored next to each other.
struct Probe {
  uint32_t face;    ///< index into part.faces
  uint32_t sample;  ///< index for SampleSet::at
  int32_t region;
  bool wire;
  double weight;
  bool twin;  ///< a wire sample's strip twin (FaceSample::strip_twin)
};

/// Per region tallies while rays are interpreted.
struct Tally {
  double weight = 0, free_weight = 0, free_plus_weight = 0,
         free_minus_weight = 0;
  int interior = 0, interior_free = 0, wire = 0, wire_free = 0;
  int plus_free = 0, minus_free = 0, probes = 0;
  int near_perpendicular = 0;
  int skipped_across_silhouette = 0;
  /// Of those, samples beyond the band: of the other orientation outright.
  int beyond_silhouette = 0;
  /// Samples whose rays all started inside the part (held back).
  int held_interior = 0, held_wire = 0;
  double held_weight = 0;
  double max_abs_nd = 0;  ///< over the samples' exact normals
  /// Strip twins of the wire samples surely blocked, and the sum of their
  /// insets, mm.
  int twin_blocked = 0;
  double twin_blocked_inset = 0;
};

/// Why a ray's verdict came from a cast from closer.
enum Recast : char { kNotRecast, kFromInside, kFromGrazing };

/// The rays of every sample and what they met. Parallel per ray: rays,
/// probes, hits, first_origin, crossed_back, recast, offset_sensitive.
struct RayBundle {
  std::vector<Ray> rays;
  std::vector<Probe> probes;
  /// Each face's probes are contiguous: [probe_begin[fi], probe_begin[fi+1]).
  std::vector<size_t> probe_begin;
  /// Per face and region; build_ray_bundles counts the samples it skips.
  std::vector<std::vector<Tally>> tallies;
  std::vector<RayHit> hits;
  /// The first casts' origins (recasts move some rays closer to the face).
  std::vector<Vec3> first_origin;
  /// Rays that crossed a back-facing facet in the chordal band.
  std::vector<char> crossed_back;
  std::vector<char> recast;  ///< Recast
  /// Free rays that a cast from closer found blocked.
  std::vector<char> offset_sensitive;
  size_t ray_count = 0;  ///< every ray cast, recasts and crossings included
};

/// One ray per sample along its region's direction (+d and -d for a
/// perpendicular region), from the sample's point offset along its normal
/// and shifted sideways by the jitter, by ProbeOrigins' rule.
/// Samples whose own normal lies across the silhouette from their region
/// cast nothing (Tally::skipped_across_silhouette). Casts nothing yet.
RayBundle build_ray_bundles(const ClassifyContext& ctx,
                            const SampleSet& samples);

/// Traces `cast` on past back-facing facets within the chordal band of the
/// origin (ProbeOrigins::cross_chordal_backs), at most
/// params.max_back_crossings times, updating
/// `hits` in place; `crossed` (optional) flags the rays that needed it.
/// Returns the rays cast again.
size_t cross_back_facets(const ClassifyContext& ctx,
                         const std::vector<Ray>& cast,
                         std::vector<RayHit>& hits, std::vector<char>* crossed);

/// The first casts of every ray, back-facing facets crossed; fills hits,
/// first_origin, crossed_back and sizes recast and offset_sensitive.
void trace_ray_bundles(const ClassifyContext& ctx, RayBundle& bundle);

/// A ray that started inside (a facet's back after the crossings) or
/// grazed a curved face is cast again from a quarter, then a sixteenth, of
/// its offset; the first cast that is neither takes its place, and
/// `recast` says why.
void recast_doubtful_starts(const ClassifyContext& ctx,
                            const SampleSet& samples, RayBundle& bundle);

/// A free ray off a curved directed face is cast again from a quarter, a
/// sixteenth, and none of the offset; one that then meets a face from the
/// front farther than near_hit is offset_sensitive, and where that face
/// faces it by more than close_hit_deg (exact normal) the hit is taken.
void recast_free_from_closer(const ClassifyContext& ctx,
                             const SampleSet& samples, RayBundle& bundle);

/// One sample's verdict, for the doubtful samples of hybrid's lines.
struct SampleRecord {
  uint32_t probe;  ///< index into RayBundle::probes
  uint32_t ray;    ///< its (first) ray
  bool perpendicular, free, held, doubt, overridden;
};

/// What interpret_rays gathers beside the tallies.
struct Interpretation {
  std::vector<SampleRecord> records;        ///< every sample but strip twins
  std::vector<std::set<FaceId>> occluders;  ///< per face, first-hit faces
};

/// Tallies each ray's verdict into its region (RayBundle::tallies), adds
/// the reasons its hits give to faces[probe.face] (sized to the faces), and
/// records each sample. A sample whose every cast started inside is held
/// back (inside_hit); a twin counts only when surely blocked.
Interpretation interpret_rays(const ClassifyContext& ctx,
                              const SampleSet& samples, RayBundle& bundle,
                              std::vector<FaceAccess>& faces);

/// What classify_faces leaves for the later phases.
struct FaceClassNotes {
  /// Faces with an unsampled piece, and that piece's orientation.
  std::vector<std::pair<FaceId, Orientation>> unsampled_pieces;
  /// Per face and region, where the interior overrode the wire samples
  /// (wire_only, no strip): the interior's verdict, 1 free, 0 blocked;
  /// else -1.
  std::vector<std::vector<int8_t>> wire_override;
  /// Per face and region, whether its few free samples were taken as none.
  std::vector<std::vector<char>> few_free_taken;
  /// The sweeps of the fully inaccessible faces' regions, and whose.
  std::vector<SweepJob> sweeps;
  std::vector<size_t> sweep_face;
};

/// Region and face classes from the tallies; moves `samples.regions` into
/// the faces. Fully inaccessible faces get type 1 and their sweeps queued.
FaceClassNotes classify_faces(const ClassifyContext& ctx, SampleSet& samples,
                              const RayBundle& bundle,
                              const Interpretation& seen,
                              std::vector<FaceAccess>& faces);

/// Appends the sweeps (Eq. 2) of face fi's regions `rs`, one a region,
/// whose columns are the region's ray origins.
void add_sweeps(const ClassifyContext& ctx, const RayBundle& bundle, size_t fi,
                const std::vector<RegionAccess>& rs, FaceClassNotes& notes);

/// Marks beside_unsampled_piece the fully accessible neighbours of each
/// unsampled piece that the piece's rise meets (a piece facing +d meets
/// faces looking along -d, or perpendicular ones).
void mark_beside_unsampled_pieces(
    const PartData& part,
    const std::vector<std::pair<FaceId, Orientation>>& pieces,
    std::vector<FaceAccess>& faces);

/// The samples hybrid's lines re-decide (AccessResult::doubtful_samples):
/// each face's doubtful ones, every sample of a partial face's smaller side
/// where it has doubtful ones, and witnesses of each side of a partial face.
std::vector<DoubtfulSample> select_doubtful_samples(
    const ClassifyContext& ctx, const SampleSet& samples,
    const RayBundle& bundle, std::vector<SampleRecord>& records,
    const FaceClassNotes& notes, const std::vector<FaceAccess>& faces);

/// Queues the sweeps of every partial face whose free side is listed whole
/// in `doubtful` (type_if_blocked), traces all sweeps, and sets type 2
/// where a sweep says so.
void assign_sweep_types(const ClassifyContext& ctx, const RayBundle& bundle,
                        const std::vector<DoubtfulSample>& doubtful,
                        FaceClassNotes& notes, std::vector<FaceAccess>& faces);

}  // namespace demold::access_phases
