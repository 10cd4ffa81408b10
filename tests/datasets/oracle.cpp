#include "oracle.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepClass3d_SolidClassifier.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <IntCurvesFace_ShapeIntersector.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "labelled_parts.hpp"

namespace demold::datasets::testing {

namespace {

// sin(0.5 deg): the contract's perpendicular band.
const double kBand = std::sin(0.5 * M_PI / 180.0);

}  // namespace

struct Oracle::Impl {
  TopoDS_Shape solid;
  gp_Dir d;
  double size = 0;
  TopTools_IndexedMapOfShape faces;
  std::vector<std::unique_ptr<BRepAdaptor_Surface>> surfaces;  // by face id
  std::vector<std::set<int>> adjacency;                        // by face id
  // OCCT's intersector and classifier cache per-shape data and are not
  // const-correct; the oracle is single-threaded.
  mutable IntCurvesFace_ShapeIntersector intersector;
  mutable BRepClass3d_SolidClassifier classifier;

  /// Outward unit normal of face `id` at (u, v); null vector if degenerate.
  gp_Vec normal(int id, double u, double v) const {
    gp_Pnt p;
    gp_Vec du, dv;
    surfaces[id]->D1(u, v, p, du, dv);
    gp_Vec n = du.Crossed(dv);
    if (n.Magnitude() < 1e-12) return gp_Vec();
    n.Normalize();
    if (faces(id).Orientation() == TopAbs_REVERSED) n.Reverse();
    return n;
  }

  bool inside(const gp_Pnt& p) const {
    classifier.Perform(p, 1e-7 * size);
    return classifier.State() == TopAbs_IN;
  }

  /// 0 when the ray from p along v never enters the interior of the solid,
  /// otherwise the id of the face through which it first enters.
  int first_entry(const gp_Pnt& p, const gp_Dir& v) const {
    intersector.Perform(gp_Lin(p, v), 0.0, 4.0 * size);
    if (!intersector.IsDone()) throw std::runtime_error("ray failed");
    struct Hit {
      double w, u, v;
      int face;
    };
    std::vector<Hit> hits;
    for (int i = 1; i <= intersector.NbPnt(); ++i) {
      const double w = intersector.WParameter(i);
      if (w <= 1e-7 * size) continue;  // the start point's own face
      hits.push_back({w, intersector.UParameter(i), intersector.VParameter(i),
                      faces.FindIndex(intersector.Face(i))});
    }
    std::sort(hits.begin(), hits.end(),
              [](const Hit& a, const Hit& b) { return a.w < b.w; });
    for (size_t i = 0; i < hits.size(); ++i) {
      const Hit& h = hits[i];
      if (h.face <= 0) continue;
      // Entering means the ray crosses against the outward normal; a
      // candidate is confirmed by classifying a point just beyond it, which
      // rejects grazing hits at edges.
      if (normal(h.face, h.u, h.v).Dot(gp_Vec(v)) >= -1e-9) continue;
      double step = 1e-3 * size;
      for (size_t j = i + 1; j < hits.size(); ++j)
        if (hits[j].w > h.w + 1e-9 * size) {
          step = std::min(step, 0.5 * (hits[j].w - h.w));
          break;
        }
      if (inside(p.Translated(gp_Vec(v) * (h.w + step)))) return h.face;
    }
    return 0;
  }
};

Oracle::Oracle(const TopoDS_Shape& solid, const Vec3& direction)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.solid = solid;
  m.d = gp_Dir(direction.x, direction.y, direction.z);
  m.size = shape_size(solid);
  TopExp::MapShapes(solid, TopAbs_FACE, m.faces);
  m.surfaces.resize(m.faces.Extent() + 1);
  for (int i = 1; i <= m.faces.Extent(); ++i)
    m.surfaces[i] =
        std::make_unique<BRepAdaptor_Surface>(TopoDS::Face(m.faces(i)));
  m.adjacency.resize(m.faces.Extent() + 1);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(solid, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  for (int e = 1; e <= edge_faces.Extent(); ++e) {
    std::vector<int> ids;
    for (const TopoDS_Shape& f : edge_faces(e))
      ids.push_back(m.faces.FindIndex(f));
    for (int a : ids)
      for (int b : ids)
        if (a != b) m.adjacency[a].insert(b);
  }
  m.intersector.Load(solid, 1e-9 * m.size);
  m.classifier.Load(solid);
}

Oracle::~Oracle() = default;

int Oracle::face_count() const { return impl_->faces.Extent(); }

const TopoDS_Face& Oracle::face(int id) const {
  return TopoDS::Face(impl_->faces(id));
}

OracleFace Oracle::classify(int id, double spacing) const {
  const Impl& m = *impl_;
  const TopoDS_Face& f = face(id);
  const BRepAdaptor_Surface& surface = *m.surfaces[id];
  const gp_Vec d(m.d);
  const double eps = 1e-3 * m.size;  // perpendicular offset and wire inset

  double u0, u1, v0, v1;
  BRepTools::UVBounds(f, u0, u1, v0, v1);
  // Parameter spans in mm, along three iso-lines each, so that the grid
  // spacing is metric on cylinders too.
  auto span = [&](bool along_u) {
    double best = 0;
    for (double s : {0.0, 0.5, 1.0}) {
      double len = 0;
      gp_Pnt prev;
      for (int k = 0; k <= 32; ++k) {
        const double t = k / 32.0;
        const gp_Pnt p =
            along_u ? surface.Value(u0 + t * (u1 - u0), v0 + s * (v1 - v0))
                    : surface.Value(u0 + s * (u1 - u0), v0 + t * (v1 - v0));
        if (k) len += prev.Distance(p);
        prev = p;
      }
      best = std::max(best, len);
    }
    return best;
  };
  const int nu =
      std::clamp(static_cast<int>(std::ceil(span(true) / spacing)), 4, 400);
  const int nv =
      std::clamp(static_cast<int>(std::ceil(span(false) / spacing)), 4, 400);
  const double uv_tol = 1e-4 * std::min(u1 - u0, v1 - v0);

  OracleFace out;
  int pos = 0, neg = 0, perp = 0;
  int pos_free = 0, neg_free = 0, perp_free = 0;
  bool perp_all_up = true, perp_all_down = true;
  // The faces the rays first enter through, from the positive and from the
  // negative samples: a dual face is typed region by region.
  std::set<int> pos_entries, neg_entries;
  // Off-centre fractions keep sample coordinates off the round numbers the
  // parts are built on, so rays do not run exactly along other faces.
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const double u = u0 + (i + 0.37) / nu * (u1 - u0);
      const double v = v0 + (j + 0.61) / nv * (v1 - v0);
      BRepClass_FaceClassifier in_face(f, gp_Pnt2d(u, v), uv_tol);
      if (in_face.State() != TopAbs_IN) continue;
      const gp_Vec n = m.normal(id, u, v);
      if (n.Magnitude() == 0) continue;
      const gp_Pnt p = surface.Value(u, v);
      const double c = n.Dot(d);
      ++out.samples;
      if (c > kBand) {
        ++pos;
        const int e = m.first_entry(p, m.d);
        if (e)
          pos_entries.insert(e);
        else
          ++pos_free;
      } else if (c < -kBand) {
        ++neg;
        const int e = m.first_entry(p, m.d.Reversed());
        if (e)
          neg_entries.insert(e);
        else
          ++neg_free;
      } else {
        ++perp;
        const gp_Pnt q = p.Translated(n * eps);
        const bool up = m.first_entry(q, m.d) == 0;
        const bool down = m.first_entry(q, m.d.Reversed()) == 0;
        perp_all_up = perp_all_up && up;
        perp_all_down = perp_all_down && down;
        if (up || down) ++perp_free;
      }
    }
  }
  if (out.samples == 0) throw std::runtime_error("no samples on a face");

  if (pos && neg)
    out.orientation = kDual;
  else if (pos)
    out.orientation = kPositive;
  else if (neg)
    out.orientation = kNegative;
  else
    out.orientation = kPerpendicular;

  auto access_of = [](int free, int total) -> std::string {
    if (free == total) return kFullyAccessible;
    if (free == 0) return kFullyInaccessible;
    return kPartiallyAccessible;
  };
  out.access = access_of(pos_free + neg_free + perp_free, out.samples);
  const bool fully = out.access == kFullyAccessible;
  const std::string& o = out.orientation;

  if (!fully) {
    out.element = kSideCore;
  } else if (o == kDual) {
    out.element = kCoreCavity;  // positive part cavity, negative part core
  } else if (o == kPositive) {
    out.element = kCavity;
  } else if (o == kNegative) {
    out.element = kCore;
  } else if (perp_all_up && perp_all_down) {
    out.element = kCoreCavity;
  } else if (perp_all_up) {
    out.element = kCavity;
  } else if (perp_all_down) {
    out.element = kCore;
  }  // else: free, but some points only up and others only down: no rule

  if (o == kDual) {
    out.regions[kPositive] = access_of(pos_free, pos);
    out.regions[kNegative] = access_of(neg_free, neg);
  }

  const bool signed_face = o == kPositive || o == kNegative;
  // Whether the faces in `set` (not empty) are connected.
  auto connected = [&](const std::set<int>& set) {
    std::set<int> seen{*set.begin()};
    std::vector<int> stack{*set.begin()};
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int b : m.adjacency[a])
        if (set.count(b) && seen.insert(b).second) stack.push_back(b);
    }
    return seen.size() == set.size();
  };
  // Type 1 iff the faces the rays first enter through are connected: on a
  // dual face, those of each region's samples, as the paper types the
  // pieces after splitting at the silhouettes (samples within the band of
  // a silhouette, taken as perpendicular, are none of them); type 2 if
  // either region's are not.
  if ((signed_face || o == kDual) && out.access == kFullyInaccessible) {
    bool one = true;
    for (const std::set<int>* set : {&pos_entries, &neg_entries})
      if (!set->empty()) one = one && connected(*set);
    out.inaccessible_type = one ? 1 : 2;
  }

  if (signed_face && out.access == kPartiallyAccessible) {
    const gp_Dir ray = o == kPositive ? m.d : m.d.Reversed();
    int free = 0;
    const TopoDS_Wire outer = BRepTools::OuterWire(f);
    const Handle(Geom_Surface) geom = BRep_Tool::Surface(f);
    for (TopExp_Explorer ex(outer, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
      if (BRep_Tool::Degenerated(edge)) continue;
      BRepAdaptor_Curve curve(edge);
      const double len = GCPnts_AbscissaPoint::Length(curve);
      const int count = std::max(4, static_cast<int>(std::ceil(len / spacing)));
      for (int k = 0; k < count; ++k) {
        const double t = curve.FirstParameter() +
                         (k + 0.43) / count *
                             (curve.LastParameter() - curve.FirstParameter());
        gp_Pnt p;
        gp_Vec tangent;
        curve.D1(t, p, tangent);
        GeomAPI_ProjectPointOnSurf proj(p, geom);
        double u = 0, v = 0;
        proj.LowerDistanceParameters(u, v);
        const gp_Vec side = m.normal(id, u, v).Crossed(tangent);
        if (side.Magnitude() < 1e-12) continue;
        // Step into the face: whichever side the face classifier calls IN.
        for (double sign : {1.0, -1.0}) {
          const gp_Pnt q = p.Translated(side.Normalized() * (sign * eps));
          BRepClass_FaceClassifier in_face(f, q, 1e-7 * m.size);
          if (in_face.State() != TopAbs_IN) continue;
          ++out.wire_samples;
          if (m.first_entry(q, ray) == 0) ++free;
          break;
        }
      }
    }
    if (out.wire_samples == 0) throw std::runtime_error("no wire samples");
    out.boundary =
        free ? kPartialOuterBoundaryAccessible : kOuterBoundaryInaccessible;
  }
  return out;
}

}  // namespace demold::datasets::testing
