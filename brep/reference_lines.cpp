// The reference's lines (docs/design/reference.md): from every sample point
// of a face, offset a little along its outward normal, an exact OCCT line
// along +d (n.d > sin band), -d (n.d < -sin band) or both ways (in between:
// blocked only when both are); a face's accessible fraction is the
// area-weighted share of its free points and its class is by counts.
// Releases are checked the same way along +r. Tests: tests/brep/.
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "brep/prepare.hpp"
#include "brep/reference_detail.hpp"

namespace demold {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

namespace reference_detail {
namespace {

// Whether the segment start + t dir, t in [t0, t1], meets `box`; t0 and t1
// are clipped to the part inside it.
bool segment_meets_box(const gp_Pnt& start, const gp_Dir& dir, double& t0,
                       double& t1, const Bnd_Box& box) {
  if (box.IsVoid()) return false;
  double lo[3], hi[3];
  box.Get(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  const double o[3] = {start.X(), start.Y(), start.Z()};
  const double v[3] = {dir.X(), dir.Y(), dir.Z()};
  for (int a = 0; a < 3; ++a) {
    if (std::abs(v[a]) < 1e-300) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / v[a], tb = (hi[a] - o[a]) / v[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

SolidLines::SolidLines(const TopoDS_Shape& solid, double tolerance)
    : tolerance_(tolerance) {
  TopExp::MapShapes(solid, TopAbs_FACE, faces_);
  Bnd_Box all;
  boxes_.resize(faces_.Extent());
  intersectors_.resize(faces_.Extent());
  classifiers_.resize(faces_.Extent());
  surfaces_.resize(faces_.Extent());
  flips_.resize(faces_.Extent());
  edge_tolerances_.resize(faces_.Extent());
  std::vector<FaceId> freeform;
  for (int i = 1; i <= faces_.Extent(); ++i) {
    const TopoDS_Face& face = TopoDS::Face(faces_(i));
    double edge_tolerance = std::max(tolerance, BRep_Tool::Tolerance(face));
    for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next())
      edge_tolerance = std::max(
          edge_tolerance, BRep_Tool::Tolerance(TopoDS::Edge(e.Current())));
    edge_tolerances_[i - 1] = edge_tolerance;
    const GeomAbs_SurfaceType type = BRepAdaptor_Surface(face).GetType();
    const bool analytic = type == GeomAbs_Plane || type == GeomAbs_Cylinder ||
                          type == GeomAbs_Cone || type == GeomAbs_Sphere ||
                          type == GeomAbs_Torus;
    // The tight box of the exact surface for every face: BRepBndLib::Add
    // can give a flat box for a torus ring face, and a line would skip it.
    BRepBndLib::AddOptimal(face, boxes_[i - 1], false, false);
    // Room for the classification of hits within the edges' tolerance.
    boxes_[i - 1].Enlarge(edge_tolerance + 1e-7);
    all.Add(boxes_[i - 1]);
    // Analytic faces first: most blocked lines stop there, before the
    // costly intersections with free-form surfaces.
    (analytic ? order_ : freeform).push_back(i - 1);
  }
  order_.insert(order_.end(), freeform.begin(), freeform.end());
  reach_ = all.IsVoid() ? 1.0 : 2.0 * std::sqrt(all.SquareExtent()) + 1.0;
}

// A line from the air is blocked where it enters the material: at a hit
// whose outward normal faces the line. A first hit where it would leave
// the material is the untrimmed surface of a neighbour that meets the
// line's own face at a grazing convex edge, inside that edge's tolerance
// (test ReferenceLines.GrazingConvexEdgeDoesNotBlock); tangent touches do
// not block either.
bool SolidLines::enters(int i, double u, double v, const gp_Dir& dir,
                        double* facing) const {
  *facing = -1;
  gp_Pnt p;
  gp_Vec du, dv;
  try {
    surfaces_[i]->D1(u, v, p, du, dv);
  } catch (const Standard_Failure&) {
    return true;
  }
  gp_Vec n = du.Crossed(dv);
  if (n.Magnitude() <= 1e-300) return true;  // a pole: keep the hit
  if (flips_[i]) n.Reverse();
  *facing = n.Normalized().Dot(gp_Vec(dir));
  return *facing < -1e-9;
}

// Past an in-band hit on its own face, whether the face stays within the
// band along the line: at 2, 4 and 8 times the hit's distance the nearest
// point of the face (where it is still on the face) has |n.dir| <= sin_slide.
// A shallow dish slides; a hole's wall seen from its silhouette turns out
// of the band right after the hit, and blocks.
bool SolidLines::stays_in_band(int i, const gp_Pnt& start, const gp_Dir& dir,
                               double t, double sin_slide) const {
  const TopoDS_Face& face = TopoDS::Face(faces_(i + 1));
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
  if (surface.IsNull()) return false;
  for (const double m : {2.0, 4.0, 8.0}) {
    const gp_Pnt q = start.Translated(gp_Vec(dir) * (m * t));
    try {
      GeomAPI_ProjectPointOnSurf proj(q, surface);
      if (proj.NbPoints() == 0) return false;
      double u, v;
      proj.LowerDistanceParameters(u, v);
      if (classifiers_[i]->Perform(gp_Pnt2d(u, v)) == TopAbs_OUT) return true;
      double facing;
      enters(i, u, v, dir, &facing);
      if (std::abs(facing) > sin_slide) return false;
    } catch (const Standard_Failure&) {
      return false;
    }
  }
  return true;
}

bool SolidLines::cast(const gp_Pnt& start, const gp_Dir& dir, double ignore,
                      bool nearest, int* face_hit, double* distance, int own,
                      double sin_slide) {
  ++lines_;
  bool hit = false;
  double best = reach_;
  // Where the line first slides into its own face (own > 0): it goes on
  // from there, lifted off the face again, and what it meets before that
  // point is all that blocks it here.
  double slide = reach_;
  double slide_u = 0, slide_v = 0;
  const bool all = nearest || own > 0;
  const gp_Lin line(start, dir);
  for (const int i : order_) {
    double t0 = ignore, t1 = reach_;
    if (!segment_meets_box(start, dir, t0, t1, boxes_[i])) continue;
    const TopoDS_Face& face = TopoDS::Face(faces_(i + 1));
    if (!intersectors_[i]) {
      intersectors_[i] = std::make_unique<IntCurvesFace_Intersector>(
          face, tolerance_, true, false);
      // A hit is on the face within the tolerance of its edges, as OCCT's
      // own intersector takes it with UseBToler.
      classifiers_[i] =
          std::make_unique<BRepTopAdaptor_FClass2d>(face, edge_tolerances_[i]);
      surfaces_[i] = std::make_unique<BRepAdaptor_Surface>(face);
      flips_[i] = (face.Orientation() == TopAbs_REVERSED) !=
                  face.Location().Transformation().IsNegative();
    }
    IntCurvesFace_Intersector& x = *intersectors_[i];
    try {
      // Only the part of the line inside the face's box: far fewer
      // candidates for the free-form surfaces' polyhedral search.
      x.Perform(line, t0, t1);
    } catch (const Standard_Failure&) {
      continue;
    }
    if (!x.IsDone()) continue;
    for (int k = 1; k <= x.NbPnt(); ++k) {
      const double t = x.WParameter(k);
      if (t < ignore) continue;
      const TopAbs_State state =
          classifiers_[i]->Perform(gp_Pnt2d(x.UParameter(k), x.VParameter(k)));
      if (state != TopAbs_IN && state != TopAbs_ON) continue;
      double facing;
      if (!enters(i, x.UParameter(k), x.VParameter(k), dir, &facing)) continue;
      if (i + 1 == own && -facing <= sin_slide &&
          stays_in_band(i, start, dir, t, sin_slide)) {
        if (t < slide) {
          slide = t;
          slide_u = x.UParameter(k);
          slide_v = x.VParameter(k);
        }
        continue;
      }
      if (!all) return true;
      if (!hit || t < best) {
        best = t;
        if (face_hit) *face_hit = i + 1;
        if (distance) *distance = best;
      }
      hit = true;
    }
  }
  if (hit && best < slide) return true;
  if (slide >= reach_) return false;
  if (slides_ >= kMaxSlides) return true;  // not shown free
  // Slid along the own face: on from the slide point, lifted off the face
  // by the start offset along its normal there, in the face's tangent
  // plane there (the line bends by less than the band), so that what
  // stands beyond a leaning face still blocks the line.
  gp_Pnt on;
  gp_Vec du, dv;
  try {
    surfaces_[own - 1]->D1(slide_u, slide_v, on, du, dv);
  } catch (const Standard_Failure&) {
    return true;
  }
  gp_Vec n = du.Crossed(dv);
  if (n.Magnitude() <= 1e-300) return true;
  if (flips_[own - 1]) n.Reverse();
  n.Normalize();
  const gp_Vec along = gp_Vec(dir) - n * gp_Vec(dir).Dot(n);
  if (along.Magnitude() < 0.5) return true;
  ++slides_;
  const bool blocked = cast(on.Translated(n * ignore), gp_Dir(along), ignore,
                            nearest, face_hit, distance, own, sin_slide);
  --slides_;
  if (blocked && distance) *distance += slide;
  return blocked;
}

}  // namespace reference_detail

namespace {

using reference_detail::FaceSamples;
using reference_detail::SamplePoint;
using reference_detail::SolidLines;

gp_Dir to_dir(const Vec3& v) { return gp_Dir(v.x, v.y, v.z); }

// Lazily sampled faces of one solid.
class SolidSampler {
 public:
  SolidSampler(const TopoDS_Shape& solid, const ReferenceParams& params)
      : params_(params) {
    TopExp::MapShapes(solid, TopAbs_FACE, faces_);
    TopExp::MapShapesAndAncestors(solid, TopAbs_EDGE, TopAbs_FACE, edge_faces_);
    cache_.resize(faces_.Extent());
    for (int i = 1; i <= faces_.Extent(); ++i) {
      GProp_GProps props;
      BRepGProp::SurfaceProperties(faces_(i), props);
      areas_.push_back(std::max(0.0, props.Mass()));
      total_area_ += areas_.back();
    }
  }
  int face_count() const { return faces_.Extent(); }
  const TopoDS_Face& face(FaceId id) const { return TopoDS::Face(faces_(id)); }
  const FaceSamples& samples(FaceId id) {
    std::optional<FaceSamples>& slot = cache_[id - 1];
    if (!slot) {
      const TopoDS_Face& f = face(id);
      const double share = total_area_ > 0 ? areas_[id - 1] / total_area_ : 0.0;
      const int aim = std::min(
          std::max(
              params_.samples_per_face,
              static_cast<int>(std::lround(share * params_.samples_per_solid))),
          std::max(params_.samples_per_face, params_.max_samples_per_face));
      slot = reference_detail::sample_face(
          f, static_cast<unsigned>(id),
          reference_detail::local_tolerance(f, edge_faces_), params_, aim);
    }
    return *slot;
  }

 private:
  const ReferenceParams& params_;
  TopTools_IndexedMapOfShape faces_;
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces_;
  std::vector<std::optional<FaceSamples>> cache_;
  std::vector<double> areas_;
  double total_area_ = 0;
};

Access access_by_counts(int samples, int blocked) {
  if (samples == 0) return Access::kUnknown;
  if (blocked == 0) return Access::kFullyAccessible;
  if (blocked == samples) return Access::kFullyInaccessible;
  return Access::kPartiallyAccessible;
}

Vec3 to_vec3(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// One line, traced into `trace` when it is not null.
bool cast(SolidLines& lines, const SamplePoint& p, const gp_Pnt& start,
          const gp_Dir& dir, double offset, std::vector<TracedLine>* trace,
          int own = 0, double sin_slide = 0) {
  if (!trace) return lines.blocked(start, dir, offset, own, sin_slide);
  TracedLine t;
  t.point = to_vec3(p.point.XYZ());
  t.normal = to_vec3(p.normal.XYZ());
  t.direction = to_vec3(dir.XYZ());
  t.offset = offset;
  int face = 0;
  t.blocked = lines.nearest_hit(start, dir, offset, face, t.hit_distance, own,
                                sin_slide);
  t.hit_face = t.blocked ? face : 0;
  trace->push_back(t);
  return t.blocked;
}

// Whether point p (line start `start`) is blocked along the parting
// direction: along +d or -d as it faces, both ways (and sliding along its
// own face `own`) within the band.
bool blocked_along_d(SolidLines& lines, const SamplePoint& p,
                     const gp_Pnt& start, const gp_Dir& d, double o,
                     double sin_band, int own, std::vector<TracedLine>* trace) {
  const double c = p.normal.Dot(d);
  if (c > sin_band) return cast(lines, p, start, d, o, trace);
  if (c < -sin_band) return cast(lines, p, start, d.Reversed(), o, trace);
  return cast(lines, p, start, d, o, trace, own, sin_band) &&
         cast(lines, p, start, d.Reversed(), o, trace, own, sin_band);
}

ReferenceFace judge_face(SolidSampler& sampler, SolidLines& lines, FaceId id,
                         const gp_Dir& d, const ReferenceParams& params,
                         std::vector<TracedLine>* trace) {
  ReferenceFace out;
  out.id = id;
  const FaceSamples& fs = sampler.samples(id);
  out.area = fs.area;
  out.margin = fs.margin;
  out.start_offset = fs.start_offset;
  const double sin_band = std::sin(params.perpendicular_band_deg * kPi / 180);
  const double o = fs.start_offset;
  double total = 0, free = 0;
  for (const SamplePoint& p : fs.points) {
    const double c = p.normal.Dot(d);
    const gp_Pnt start = p.point.Translated(gp_Vec(p.normal) * o);
    if (c > sin_band)
      ++out.positive;
    else if (c < -sin_band)
      ++out.negative;
    else
      ++out.perpendicular;
    const bool blocked = blocked_along_d(lines, p, start, d, o, sin_band,
                                         static_cast<int>(id), trace);
    ++out.samples;
    total += p.weight;
    if (blocked)
      ++out.blocked;
    else
      free += p.weight;
  }
  out.accessible_fraction = total > 0 ? free / total : 0;
  out.access = access_by_counts(out.samples, out.blocked);
  return out;
}

// A release along +r: each point of each face cast along +r; a point facing
// away from r (n.r < -sin(release band)) is blocked, as a side core pulled
// along r cannot form it.
//
// A face the mode split (Fig. 15c) is the feature's only where it is
// blocked along ±d: only its points the reference finds blocked along d are
// checked. A point within the release band slides along its own face.
void check_release(SolidSampler& sampler, SolidLines& lines,
                   ReleaseCheck& check, const gp_Dir& d,
                   const ReferenceParams& params) {
  const Vec3 r = check.query.direction;
  if (norm(r) < 1e-12) {
    check.problem = "zero release direction";
    return;
  }
  const gp_Dir dir = to_dir(normalized(r));
  const double sin_band = std::sin(params.release_band_deg * kPi / 180);
  check.free = true;
  for (FaceId id : check.query.faces) {
    if (id < 1 || id > sampler.face_count()) {
      check.problem = "face " + std::to_string(id) + " not in the solid";
      check.free = false;
      return;
    }
    const FaceSamples& fs = sampler.samples(id);
    const bool split = std::count(check.query.split_faces.begin(),
                                  check.query.split_faces.end(), id) > 0;
    const double sin_perp = std::sin(params.perpendicular_band_deg * kPi / 180);
    int blocked = 0, checked = 0;
    double total = 0, free = 0;
    for (const SamplePoint& p : fs.points) {
      const gp_Pnt start =
          p.point.Translated(gp_Vec(p.normal) * fs.start_offset);
      if (split && !blocked_along_d(lines, p, start, d, fs.start_offset,
                                    sin_perp, static_cast<int>(id), nullptr))
        continue;
      ++checked;
      total += p.weight;
      // Facing away from r: blocked by its own material, no line needed
      // (a line would enter the face at the start offset itself).
      const double c = p.normal.Dot(dir);
      if (c < -sin_band ||
          lines.blocked(start, dir, fs.start_offset,
                        c <= sin_band ? static_cast<int>(id) : 0, sin_band))
        ++blocked;
      else
        free += p.weight;
    }
    // A split face whose points are all free along d: nothing to check.
    const double share = total > 0 ? free / total : (split ? 1.0 : 0.0);
    check.samples.push_back(checked);
    check.blocked.push_back(blocked);
    check.free_fraction.push_back(share);
    if ((fs.points.empty() && !split) || share < params.release_free_share)
      check.free = false;
  }
}

}  // namespace

ReferenceResult reference_file(const std::string& path, const Vec3& d,
                               const std::vector<ReleaseQuery>& releases,
                               const ReferenceParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto ms_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now() - t)
        .count();
  };
  if (norm(d) < 1e-12)
    throw Error(ErrorKind::kInvalidDirection, "zero direction");
  ReferenceResult result;
  result.input = path;
  result.direction = normalized(d);
  result.params = params;
  LoadParams load;
  LoadResult info;
  const std::vector<FileSolid> solids = read_solids(path, load, info);
  result.warnings = info.warnings;
  for (const SolidError& e : info.solid_errors)
    result.warnings.push_back(e.message);
  const gp_Dir dir = to_dir(result.direction);
  std::map<int, std::vector<const ReleaseQuery*>> by_solid;
  for (const ReleaseQuery& q : releases) by_solid[q.solid_index].push_back(&q);
  for (const FileSolid& solid : solids) {
    const auto ts = std::chrono::steady_clock::now();
    ReferenceSolid rs;
    rs.solid_index = solid.solid_index;
    SolidSampler sampler(solid.shape, params);
    SolidLines lines(solid.shape, params.intersection_tolerance);
    for (FaceId id = 1; id <= sampler.face_count(); ++id)
      rs.faces.push_back(judge_face(
          sampler, lines, id, dir, params,
          params.trace_face == id && params.trace_solid == solid.solid_index
              ? &result.trace
              : nullptr));
    for (const ReleaseQuery* q : by_solid[solid.solid_index]) {
      ReleaseCheck check;
      check.query = *q;
      check_release(sampler, lines, check, dir, params);
      result.releases.push_back(std::move(check));
    }
    by_solid.erase(solid.solid_index);
    rs.lines = lines.lines();
    rs.ms = ms_since(ts);
    result.solids.push_back(std::move(rs));
  }
  for (const auto& [index, queries] : by_solid) {
    for (const ReleaseQuery* q : queries) {
      ReleaseCheck check;
      check.query = *q;
      check.problem = "solid " + std::to_string(index) + " not analyzed";
      result.releases.push_back(std::move(check));
    }
  }
  result.ms = ms_since(t0);
  return result;
}

}  // namespace demold
