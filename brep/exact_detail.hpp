// Private to brep/: the shared state of the exact path (include/demold/
// exact.hpp explains the method). exact_face.cpp holds the ExactAnalyzer and
// the cache, exact_sweep.cpp the positive/negative test (Eqs. 1-3, §3.2.4),
// exact_perpendicular.cpp §3.3, silhouette_split.cpp Fig. 3, exact_naive.cpp
// the benchmark baseline.
#pragma once

#include <BRepAlgoAPI_BooleanOperation.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <Bnd_Box.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <Message_ProgressIndicator.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <array>
#include <chrono>
#include <functional>
#include <gp_Dir.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec.hxx>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "demold/exact.hpp"
#include "demold/projected_faces.hpp"

namespace demold {
namespace brep_detail {

using Clock = std::chrono::steady_clock;

/// `from` + `seconds`, or Clock::time_point::max() when seconds <= 0 (no
/// budget).
inline Clock::time_point deadline_after(Clock::time_point from,
                                        double seconds) {
  if (!(seconds > 0)) return Clock::time_point::max();
  return from + std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(seconds));
}

/// OCCT user break at a deadline: pass `Start()` to an algorithm's Build.
class DeadlineIndicator : public Message_ProgressIndicator {
 public:
  explicit DeadlineIndicator(Clock::time_point deadline)
      : deadline_(deadline) {}
  Standard_Boolean UserBreak() override { return Clock::now() > deadline_; }
  void Show(const Message_ProgressScope&, const Standard_Boolean) override {}

 private:
  Clock::time_point deadline_;
};

/// Thrown inside the exact path when the deadline passes or OCCT fails;
/// caught by ExactAnalyzer::face.
struct ExactTimeout {
  bool gave_up = false;  ///< projected past the deadline (give_up_factor)
};
struct ExactFailure {
  std::string what;
};

/// One single-orientation piece of a face (Fig. 3).
struct SilhouettePiece {
  TopoDS_Face face;  ///< same surface and orientation as the original face
  Orientation orientation = Orientation::kPositive;
  double area = 0;
  /// True when the numeric split stopped at its depth limit on a piece that
  /// still straddles the silhouette (labelled by its majority).
  bool straddles = false;
};

class OutwardSurface;

/// Calls `visit(u, v, point, outward normal, surface)` at the centres of a
/// `grid` x `grid` lattice over `face`'s UV box that lie inside the face,
/// where the normal is defined.
void for_each_inner_grid_point(
    const TopoDS_Face& face, int grid,
    const std::function<void(double, double, const Vec3&, const Vec3&,
                             const OutwardSurface&)>& visit);

/// Min and max of n.d (outward unit normal) over a grid of points inside
/// `face` and over the nodes of its triangulation, if it has one; false
/// when no grid point falls inside and it has none.
bool normal_dot_range(const TopoDS_Face& face, const gp_Dir& d, int grid,
                      double& lo, double& hi);

/// A curve in a face's UV box, as points; `closed`: the last point joins
/// the first. `swing`: the largest |n.d| at the grid nodes on either side of
/// its points (a curve of sign flips within the perpendicular band, along a
/// face's edge on a vertical wall, swings less than the band).
struct UvPolyline {
  std::vector<gp_Pnt2d> points;
  bool closed = false;
  double swing = 0;
};

/// The curves of `face`'s UV box where n.d = 0 (n the outward normal):
/// marching squares on a `cells` x `cells` grid over the box, each point
/// where n.d changes sign along a grid edge refined on the surface to a
/// millionth of the edge. Zero counts as positive. Precondition: a face with
/// a surface (no check that the curves lie inside the face).
std::vector<UvPolyline> silhouette_contours(const TopoDS_Face& face,
                                            const gp_Dir& d, int cells);

/// Splits `face` at its silhouettes along `d` (see exact.hpp). `sin_band`:
/// |n.d| <= sin_band is perpendicular. `fuzzy`: boolean fuzzy value, mm.
/// Never returns an empty list for a face with area.
std::vector<SilhouettePiece> silhouette_split(const TopoDS_Face& face,
                                              const gp_Dir& d, double sin_band,
                                              double fuzzy);

/// DEMOLD_EXACT_TRACE: 0 (unset), 1 (a line per face on stderr), 2 (also
/// every sweep used and the area left after every cut).
int trace_level();

double face_area_of(const TopoDS_Shape& s);
/// The sweep of `face` by `v` (BRepPrimAPI_MakePrism), turned the right way
/// out where OCCT made it inside out; null where MakePrism fails. (MakePrism
/// orients the solid by the normal at the middle of the face's UV box, which
/// for a piece cut along a curved silhouette can lie past the silhouette:
/// the sweep then has a negative volume, and a cut by it empties what it
/// touches.)
TopoDS_Shape sweep_of(const TopoDS_Face& face, const gp_Vec& v);
/// The area by OCCT's adaptive integration, to a relative 1e-5: slower
/// than face_area_of, whose fixed Gauss points can be off by 0.3 % on
/// B-spline faces and on faces bounded by B-spline curves.
double face_area_precise(const TopoDS_Shape& s);
/// A point inside the face (on a grid of its UV box) and the outward
/// normal there; false when no grid point is inside.
bool inner_point(const TopoDS_Face& face, Vec3& p, Vec3& n);
/// True when one of the face's edges is its surface's seam (an edge with
/// two p-curves on the face).
bool has_seam_edge(const TopoDS_Face& face);
double volume_of(const TopoDS_Shape& s);
/// A lower bound c of |n.d| over `faces`: the least over their planes
/// (`exact` true when all are planes), and for curved faces half the least
/// on a grid in each (`exact` false); 0 where a normal vanishes.
double facing_cos(const TopoDS_Shape& faces, const gp_Dir& d, bool& exact);
int count_solids(const TopoDS_Shape& s);

/// The part-level cache of the exact path.
class ExactContext {
 public:
  /// `part` (optional; must outlive the context, its faces in the solid's
  /// order): its mesh lets shadow_tools drop faces by their projections.
  ExactContext(const TopoDS_Shape& solid, const Vec3& direction,
               double diagonal, const ExactParams& params,
               const PartData* part = nullptr);

  const TopoDS_Shape& solid() const { return solid_; }
  const gp_Dir& d() const { return d_; }
  const ExactParams& params() const { return params_; }
  double size() const { return size_; }
  double sweep_length() const { return length_; }
  double fuzzy() const { return fuzzy_; }
  double sin_band() const { return sin_band_; }
  int face_count() const { return faces_.Extent(); }
  TopoDS_Face face(FaceId id) const;
  double solid_volume();
  /// Whether `p` lies inside the solid (OCCT's classifier, loaded once).
  bool inside_solid(const Vec3& p);
  /// Whether face `id` has a concave edge whose material-side angle is at
  /// least `min_deg` (from the part's face graph; false without one).
  bool has_concave_edge_over(FaceId id, double min_deg) const;
  /// The part given on construction (null without one).
  const PartData* part() const { return part_; }

  /// The silhouette pieces of face `id` (cached).
  const std::vector<SilhouettePiece>& pieces(FaceId id);
  /// How many pieces face `id` has, 0 when not split yet (or no such face).
  size_t piece_count(FaceId id) const;
  /// Prism of piece `k` of face `id` along its outward side of d (+d for a
  /// positive piece, -d for a negative one) by the sweep length: the
  /// paper's Bswept of that piece. Null for perpendicular pieces. Cached.
  const TopoDS_Shape& prism(FaceId id, size_t k);
  const Bnd_Box& prism_box(FaceId id, size_t k);

  /// Prisms of every non-perpendicular piece, of orientation `wanted`, of any
  /// face whose prism's box meets `box`, except the pieces of (`skip_face`,
  /// `skip_piece`). Ids of the faces go to `owners` when not null. With
  /// Prune::kOverlap (for a positive or negative source `skip_face`),
  /// faces whose meshes, seen along d, do not overlap the source's, or lie
  /// behind it there, are left out too; with Prune::kNear (a perpendicular
  /// source), faces whose meshes, seen along d, stay farther than the offset
  /// body's thickness from the source's outline (may_reach_along_d).
  enum class Prune { kBoxes, kOverlap, kNear };
  TopTools_ListOfShape shadow_tools(const Bnd_Box& box, Orientation wanted,
                                    FaceId skip_face, size_t skip_piece,
                                    std::vector<FaceId>* owners,
                                    Prune prune = Prune::kBoxes);
  /// Whether face `id` is meshed exactly (a plane bounded by lines).
  bool exact_mesh(FaceId id);
  /// The depth tolerance of ProjectedFaces::overlap for faces a and b.
  double overlap_depth(FaceId a, FaceId b);
  /// Whether faces a and b, seen along d, may overlap (by their meshes,
  /// within overlap_depth), with b in front of a along toward x d (+1 or
  /// -1), within twice the deflection: only such a b, swept back along d,
  /// can reach a. True when the context has no mesh or
  /// params().prune_by_projection is off. `a_facing`, `b_facing`: only the
  /// sides of a and b facing that way along d count (0: any;
  /// ProjectedFaces::overlap_in_front): a piece of a dual face is shadowed
  /// only over its own side, and a sweep covers only its piece's.
  bool may_overlap_along_d(FaceId a, FaceId b, int toward, int a_facing = 0,
                           int b_facing = 0);
  /// Whether face b, seen along d, comes within the offset body's
  /// thickness (plus the meshes' error) of the outline of face a, a face
  /// along d: only then can b's sweep meet a's offset body (§3.3). True
  /// when the context has no mesh or params().prune_by_projection is off.
  bool may_reach_along_d(FaceId a, FaceId b);

  /// The face being classified (0: none): sweeps of its own pieces are
  /// checked against lines where they cut it (boolean_cut).
  void set_face(FaceId id);
  /// The rays' type of the face being classified (0: none), and whether a
  /// region's type 1 was taken from it (ExactParams::type_from_rays).
  void set_rays_type(int type) {
    rays_type_ = type;
    type_from_rays_ = false;
  }
  bool take_type_from_rays() {
    if (!params_.type_from_rays || rays_type_ != 1) return false;
    type_from_rays_ = true;
    return true;
  }
  bool type_from_rays() const { return type_from_rays_; }

  /// Deadline of the current face; throws ExactTimeout once it passed.
  void set_deadline(Clock::time_point t) { deadline_ = t; }
  Clock::time_point deadline() const { return deadline_; }
  void check_deadline() const {
    if (Clock::now() > deadline_) throw ExactTimeout{};
  }

  /// One cut of boolean_cut on faces: the tool and the area left after it.
  struct CutStep {
    TopoDS_Shape tool;
    double area_after = 0;
  };
  /// Runs a boolean of `object` by `tools` (op: cut or common) with the
  /// fuzzy value, non-destructive, single-threaded, under the deadline.
  /// `steps` (optional, faces only) gets every cut that ran, in order.
  TopoDS_Shape boolean_cut(const TopTools_ListOfShape& objects,
                           const TopTools_ListOfShape& tools,
                           TopTools_ListOfShape* outer_edges_kept = nullptr,
                           const TopTools_ListOfShape* outer_edges = nullptr,
                           std::vector<CutStep>* steps = nullptr);
  /// Whether `tool` is a sweep of prism() whose piece lies on a plane,
  /// cylinder, cone, sphere or torus: a piece of one orientation of such a
  /// surface is a graph over its projection along d (it never lies over
  /// itself, as a helicoid's can).
  bool sweeps_a_graph(const TopoDS_Shape& tool) const;
  TopoDS_Shape boolean_common(const TopoDS_Shape& a, const TopoDS_Shape& b);
  /// True when a cut of `before` by a tool with box `tool` left nothing,
  /// though some of `before` lies outside that box (an OCCT failure).
  bool emptied_outside(const TopoDS_Shape& before, const Bnd_Box& tool,
                       const TopoDS_Shape& result) const;
  /// `result` of a cut of faces (not solids) by `tool` (box `tool_box`),
  /// less the faces that lie inside the tool though the cut kept them (by
  /// a point inside each face).
  TopoDS_Shape drop_faces_inside(const TopoDS_Shape& tool,
                                 const Bnd_Box& tool_box,
                                 const TopoDS_Shape& result);
  /// Runs `op` single-threaded with the fuzzy value, under the deadline;
  /// throws ExactTimeout or ExactFailure.
  void run_boolean(BRepAlgoAPI_BooleanOperation& op,
                   const TopTools_ListOfShape& objects,
                   const TopTools_ListOfShape& tools, const char* name);
  /// The same for a splitter (objects split by tools of any kind).
  void run_builder(BRepAlgoAPI_Splitter& op,
                   const TopTools_ListOfShape& objects,
                   const TopTools_ListOfShape& tools, const char* name);
  /// Box of face `id` itself (not swept), enlarged to cover its surface.
  const Bnd_Box& face_box(FaceId id) const {
    return raw_boxes_[static_cast<size_t>(id)];
  }

  /// Work counters of the current face, for DEMOLD_EXACT_TRACE.
  struct Counters {
    int tools = 0;     ///< sweeps listed by shadow_tools
    int booleans = 0;  ///< booleans and splitters run
    double boolean_ms = 0;
    double split_ms = 0;  ///< silhouette splits (own and tools' faces)
    double prism_ms = 0;  ///< sweeps built (and mended)
  };
  Counters& counters() { return counters_; }

 private:
  struct PieceCache {
    std::vector<SilhouettePiece> pieces;
    std::vector<std::optional<TopoDS_Shape>> prisms;
    std::vector<Bnd_Box> boxes;
  };
  PieceCache& cache(FaceId id);

  TopoDS_Shape solid_;
  TopTools_IndexedMapOfShape faces_;
  gp_Dir d_;
  ExactParams params_;
  double size_, length_, fuzzy_, sin_band_;
  std::optional<double> volume_;
  std::vector<std::optional<PieceCache>> cache_;
  std::vector<Bnd_Box> face_boxes_;  ///< swept both ways, index = FaceId
  std::vector<Bnd_Box> raw_boxes_;   ///< not swept, index = FaceId
  std::vector<int> exact_mesh_;      ///< -1 unknown, 0, 1; index = FaceId
  std::unique_ptr<ProjectedFaces> projected_;
  std::unique_ptr<BRepClass3d_SolidClassifier> classifier_;
  const PartData* part_ = nullptr;  ///< its faces in the solid's order
  /// What each sweep of prism() swept, by the sweep's TShape (the sweeps
  /// live in cache_, so no address is reused).
  struct SweepSource {
    FaceId owner = 0;  ///< the face whose piece `face` is
    TopoDS_Face face;
    double sign = 1;
    double area = 0;  ///< of `face`, mm^2: bounds its shadow's projection
    std::unique_ptr<IntCurvesFace_ShapeIntersector> intersector;
    /// Classifies the intersector's ON hits again, with the 3D tolerance
    /// turned into the surface's parameters (the intersector takes its 3D
    /// tolerance for a UV one).
    std::unique_ptr<BRepTopAdaptor_FClass2d> classifier;
  };
  std::unordered_map<const void*, SweepSource> sweep_sources_;
  /// True when `p` lies in the sweep `src` stands for.
  bool in_sweep(SweepSource& src, const Vec3& p);
  /// The share of `faces`' area in the sweep of `source`, by in_sweep on a
  /// `grid` x `grid` lattice of each face's UV box weighted by the area
  /// element (0 where no lattice point lies in a face).
  double fraction_in_sweep(const TopoDS_Shape& faces, SweepSource& source,
                           int grid = 9);
  /// Whether lines from a 25 x 25 grid of each face of `faces` find it
  /// wholly inside the sweep of `source`.
  bool wholly_in_sweep(const TopoDS_Shape& faces, SweepSource& source);
  /// `faces` split by the sweep `tool` of prism() (box `tool_box`, source
  /// `source`) with `op` (whose history stays there), less the faces of the
  /// split that lie in the sweep (by a point inside each): a cut that does
  /// not trust OCCT's classification.
  /// The faces of `shape` that lie outside the sweep `source` stands for
  /// (box `tool_box`), by a point inside each; `dropped` says whether any
  /// lay inside. A face with no inner point is kept, or with `strict` an
  /// ExactFailure.
  TopoDS_Shape faces_outside(const TopoDS_Shape& shape, const Bnd_Box& tool_box,
                             SweepSource& source, bool strict, bool& dropped);
  TopoDS_Shape split_outside(BRepAlgoAPI_Splitter& op,
                             const TopoDS_Shape& faces,
                             const TopoDS_Shape& tool, const Bnd_Box& tool_box,
                             SweepSource& source);
  /// boolean_cut's state, and one tool's cut (exact_cut.cpp), and the
  /// steps of a tool's cut of faces: the cut (or a split where it fails),
  /// its checks against lines (false: the tool is skipped), the result
  /// checked, and the outer edges kept.
  struct CutState;
  struct ToolCut;
  void cut_or_split(CutState& s, ToolCut& c);
  bool open_wire_stands(CutState& s, ToolCut& c,
                        const TopTools_ListOfShape& objects);
  void check_own_piece_cut(CutState& s, ToolCut& c);
  void check_cut_within_cover(CutState& s, ToolCut& c);
  TopoDS_Shape checked_cut(CutState& s, ToolCut& c,
                           std::vector<CutStep>* steps);
  TopTools_ListOfShape kept_edges(const CutState& s, ToolCut& c,
                                  const TopoDS_Shape& result);
  double deflection_ = 0;
  Clock::time_point deadline_ = Clock::time_point::max();
  Counters counters_;
  FaceId face_ = 0;  ///< set_face
  int rays_type_ = 0;
  bool type_from_rays_ = false;
};

/// Access of the positive or negative pieces `ks` of face `id`, all of one
/// orientation, taken together (exact_sweep.cpp): fills region.orientation,
/// .area, .access, .accessible_fraction, .boundary; returns the inaccessible
/// type (0 when accessible, 1 or 2, -1 when Eq. 2 ran out of its budget,
/// -2 when an OCCT operation of it failed).
int classify_directed_pieces(ExactContext& ctx, FaceId id,
                             const std::vector<size_t>& ks,
                             RegionAccess& region);

/// Access of one perpendicular piece (exact_perpendicular.cpp): fills
/// region.access, .accessible_fraction, .free_plus/minus_fraction.
void classify_perpendicular_piece(ExactContext& ctx, FaceId id, size_t k,
                                  RegionAccess& region);

/// The thickness of the offset body of perpendicular face `id` (§3.3):
/// offset_relative x size, but its mid-surface no farther out than
/// kDepthShare x the face's local_depth (what stands next to it: a 0.05 mm
/// pocket's floor is probed from 0.0125 mm on any part), and no nearer
/// than twice the largest tolerance of the face's edges (inside that band
/// the booleans cannot tell the body from the face). Pinned by
/// tests/hybrid/test_local_depth.cpp.
double perpendicular_thickness(ExactContext& ctx, FaceId id);
/// The perpendicular face thickened outward by `thickness` (Boffset of
/// §3.3). Throws ExactFailure.
TopoDS_Shape offset_body(ExactContext& ctx, const TopoDS_Face& face,
                         double thickness);
/// The body's mid-surface: the face moved (planes) or offset (curved faces)
/// outward by half that thickness; null when OCCT cannot offset it.
TopoDS_Shape mid_face(ExactContext& ctx, const TopoDS_Face& face,
                      double thickness);

/// The benchmark baseline (exact_naive.cpp): prism of the whole face along
/// its direction (both ways for perpendicular faces), Eq. 1 and Eq. 2
/// against the whole solid. Orientation from a normal grid.
ExactFaceResult naive_face_access(ExactContext& ctx, FaceId id);

}  // namespace brep_detail
}  // namespace demold
