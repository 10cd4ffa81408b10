#include "labelled_parts.hpp"

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <GeomLProp_SLProps.hxx>
#include <Geom_Surface.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <cmath>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>

#include "part_builders.hpp"

namespace demold::datasets {

namespace {

struct Entry {
  const char* name;
  LabelledPart (*build)();
};

// Constant-initialized, so labelled_part_names() works before main().
constexpr Entry kParts[] = {
    {"plain_box", detail::plain_box},
    {"chamfered_drafted_block", detail::chamfered_drafted_block},
    {"overhang_slot_type1", detail::overhang_slot_type1},
    {"stepped_overhangs_type2", detail::stepped_overhangs_type2},
    {"roof_hole_cavity", detail::roof_hole_cavity},
    {"overhang_step_partial", detail::overhang_step_partial},
    {"t_slot", detail::t_slot},
    {"side_groove", detail::side_groove},
    {"half_ledge_wall", detail::half_ledge_wall},
    {"box_through_side_hole", detail::box_through_side_hole},
    {"box_blind_side_hole", detail::box_blind_side_hole},
    {"box_top_pocket", detail::box_top_pocket},
    {"box_top_boss", detail::box_top_boss},
    {"box_horizontal_cylinder", detail::box_horizontal_cylinder},
    {"free_rod", detail::free_rod},
    {"box_top_pocket_oblique", detail::box_top_pocket_oblique},
    {"t_slot_oblique", detail::t_slot_oblique},
};

constexpr Entry kLocalDepthParts[] = {
    {"shallow_pocket_0p01_plate30", detail::shallow_pocket_0p01_plate30},
    {"shallow_pocket_0p05_plate30", detail::shallow_pocket_0p05_plate30},
    {"shallow_pocket_0p3_plate30", detail::shallow_pocket_0p3_plate30},
    {"shallow_pocket_0p01_plate300", detail::shallow_pocket_0p01_plate300},
    {"shallow_pocket_0p05_plate300", detail::shallow_pocket_0p05_plate300},
    {"shallow_pocket_0p3_plate300", detail::shallow_pocket_0p3_plate300},
    {"neck_under_collar_10", detail::neck_under_collar_10},
    {"neck_under_collar_280", detail::neck_under_collar_280},
    {"flat_cone_pocket_plate30", detail::flat_cone_pocket_plate30},
    {"flat_cone_pocket_plate300", detail::flat_cone_pocket_plate300},
    {"wall_over_leaning_face_20", detail::wall_over_leaning_face_20},
    {"wall_over_leaning_face_300", detail::wall_over_leaning_face_300},
};

// sin(0.5 deg): the perpendicular band of the contract.
const double kPerpendicularBand = std::sin(0.5 * M_PI / 180.0);

double distance(const TopoDS_Shape& a, const TopoDS_Shape& b) {
  BRepExtrema_DistShapeShape dist(a, b);
  return dist.IsDone() ? dist.Value() : -1.0;
}

/// Outward unit normal of `face` at the point of it nearest `p`.
Vec3 normal_at(const TopoDS_Face& face, const Vec3& p) {
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(face);
  GeomAPI_ProjectPointOnSurf proj(gp_Pnt(p.x, p.y, p.z), surface);
  if (!proj.IsDone() || proj.NbPoints() == 0) return {};
  double u = 0, v = 0;
  proj.LowerDistanceParameters(u, v);
  GeomLProp_SLProps props(surface, u, v, 1, 1e-9);
  if (!props.IsNormalDefined()) return {};
  gp_Dir n = props.Normal();
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  return {n.X(), n.Y(), n.Z()};
}

bool one_of(const std::string& s, std::initializer_list<const char*> set) {
  for (const char* v : set)
    if (s == v) return true;
  return false;
}

/// The label rules of the contract (labelled_parts.hpp), so that a builder
/// cannot hand out an expectation that is self-contradictory.
void check_labels(const ExpectedFace& f, std::vector<std::string>& out) {
  auto fail = [&](const std::string& msg) {
    out.push_back(f.name + ": " + msg);
  };
  if (!one_of(f.orientation, {kPositive, kNegative, kPerpendicular, kDual}))
    fail("bad orientation '" + f.orientation + "'");
  if (!one_of(f.access,
              {kFullyAccessible, kFullyInaccessible, kPartiallyAccessible}))
    fail("bad access '" + f.access + "'");
  if (!f.element.empty() &&
      !one_of(f.element, {kCavity, kCore, kCoreCavity, kSideCore}))
    fail("bad element '" + f.element + "'");
  const bool fully = f.access == kFullyAccessible;
  if (!f.element.empty() && fully == (f.element == kSideCore))
    fail("element side_core iff not fully accessible");
  if (fully && f.orientation == kPositive && !f.element.empty() &&
      f.element != kCavity)
    fail("a fully accessible positive face is cavity");
  if (fully && f.orientation == kNegative && !f.element.empty() &&
      f.element != kCore)
    fail("a fully accessible negative face is core");
  if (f.inaccessible_type) {
    const int t = *f.inaccessible_type;
    if (f.access == kFullyInaccessible ? (t != 1 && t != 2) : t != 0)
      fail("inaccessible_type is 1|2 for fully inaccessible faces, else null");
  }
  if (f.boundary) {
    const bool wants = f.access == kPartiallyAccessible &&
                       one_of(f.orientation, {kPositive, kNegative});
    if (wants ? !one_of(*f.boundary, {kOuterBoundaryInaccessible,
                                      kPartialOuterBoundaryAccessible})
              : !f.boundary->empty())
      fail("boundary is set exactly for partially accessible +/- faces");
  }
  if ((f.orientation == kDual) != !f.regions.empty())
    fail("regions are given exactly for dual faces");
  for (const auto& [o, a] : f.regions) {
    if (!one_of(o, {kPositive, kNegative})) fail("bad region orientation");
    if (!one_of(a,
                {kFullyAccessible, kFullyInaccessible, kPartiallyAccessible}))
      fail("bad region access");
  }
  if (std::abs(norm(f.normal) - 1.0) > 1e-9) fail("normal is not unit");
}

}  // namespace

double shape_size(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/false);
  if (box.IsVoid()) return 0;
  return std::sqrt(box.SquareExtent());
}

int face_at_probe(const TopoDS_Shape& solid, const Vec3& probe,
                  double max_distance) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid, TopAbs_FACE, faces);
  const TopoDS_Vertex v =
      BRepBuilderAPI_MakeVertex(gp_Pnt(probe.x, probe.y, probe.z));
  int best = 0;
  double best_d = max_distance;
  for (int i = 1; i <= faces.Extent(); ++i) {
    const double d = distance(v, faces(i));
    if (d >= 0 && d <= best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

std::vector<std::string> labelled_part_names() {
  std::vector<std::string> names;
  for (const Entry& e : kParts) names.emplace_back(e.name);
  return names;
}

std::vector<std::string> check_labelled_part(const LabelledPart& part) {
  std::vector<std::string> out;
  auto fail = [&](const std::string& msg) {
    out.push_back(part.name + ": " + msg);
  };
  if (part.shape.IsNull() || part.shape.ShapeType() != TopAbs_SOLID) {
    fail("shape is not a solid");
    return out;
  }
  if (!BRepCheck_Analyzer(part.shape).IsValid()) fail("BRepCheck: invalid");
  for (TopExp_Explorer ex(part.shape, TopAbs_SHELL); ex.More(); ex.Next())
    if (!BRep_Tool::IsClosed(ex.Current())) fail("open shell");
  GProp_GProps props;
  BRepGProp::VolumeProperties(part.shape, props);
  if (props.Mass() <= 0) fail("non-positive volume");
  if (std::abs(norm(part.direction) - 1.0) > 1e-12)
    fail("direction is not unit");

  const double size = shape_size(part.shape);
  const double on_tol = 1e-6 * size;
  const double margin = part.probe_margin > 0 ? part.probe_margin : 1e-2 * size;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(part.shape, TopAbs_FACE, faces);
  std::vector<int> hits(faces.Extent() + 1, 0);
  std::set<std::string> names;

  for (const ExpectedFace& f : part.faces) {
    if (!names.insert(f.name).second) fail("duplicate face name " + f.name);
    check_labels(f, out);
    const TopoDS_Vertex v =
        BRepBuilderAPI_MakeVertex(gp_Pnt(f.probe.x, f.probe.y, f.probe.z));
    int on = 0;
    for (int i = 1; i <= faces.Extent(); ++i) {
      const double d = distance(v, faces(i));
      if (d < 0) {
        fail(f.name + ": distance computation failed");
      } else if (d < on_tol) {
        ++on;
        ++hits[i];
        const TopoDS_Face& face = TopoDS::Face(faces(i));
        BRepClass_FaceClassifier cls(
            face, gp_Pnt(f.probe.x, f.probe.y, f.probe.z), on_tol);
        if (cls.State() != TopAbs_IN) fail(f.name + ": probe not IN its face");
        for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
          if (distance(v, ex.Current()) < margin)
            fail(f.name + ": probe too close to an edge of its face");
        const Vec3 n = normal_at(face, f.probe);
        if (norm(n - f.normal) > 1e-6) {
          std::ostringstream msg;
          msg << f.name << ": normal (" << n.x << "," << n.y << "," << n.z
              << ") differs from the label's";
          fail(msg.str());
        }
      } else if (d < margin) {
        fail(f.name + ": probe within the margin of another face");
      }
    }
    if (on != 1)
      fail(f.name + ": probe lies on " + std::to_string(on) + " faces");
    if (f.orientation != kDual) {
      const double c = dot(f.normal, part.direction);
      const bool ok = f.orientation == kPositive ? c > kPerpendicularBand
                      : f.orientation == kNegative
                          ? c < -kPerpendicularBand
                          : std::abs(c) <= kPerpendicularBand;
      if (!ok) fail(f.name + ": orientation disagrees with normal.d");
    }
  }
  for (int i = 1; i <= faces.Extent(); ++i)
    if (hits[i] != 1)
      fail("face " + std::to_string(i) + " has " + std::to_string(hits[i]) +
           " labels");
  return out;
}

namespace {

LabelledPart build_from(const Entry* begin, const Entry* end,
                        const std::string& name) {
  for (const Entry* it = begin; it != end; ++it) {
    const Entry& e = *it;
    if (name != e.name) continue;
    LabelledPart part = e.build();
    if (part.name != name)
      throw std::runtime_error("builder of " + name + " named it " + part.name);
    const std::vector<std::string> problems = check_labelled_part(part);
    if (!problems.empty()) {
      std::string msg = "labelled part " + name + " fails its checks:";
      for (const std::string& p : problems) msg += "\n  " + p;
      throw std::runtime_error(msg);
    }
    return part;
  }
  throw std::invalid_argument("no labelled part named " + name);
}

}  // namespace

LabelledPart build_labelled_part(const std::string& name) {
  return build_from(std::begin(kParts), std::end(kParts), name);
}

std::vector<std::string> local_depth_part_names() {
  std::vector<std::string> names;
  for (const Entry& e : kLocalDepthParts) names.emplace_back(e.name);
  return names;
}

LabelledPart build_local_depth_part(const std::string& name) {
  return build_from(std::begin(kLocalDepthParts), std::end(kLocalDepthParts),
                    name);
}

std::vector<LabelledPart> build_labelled_parts() {
  std::vector<LabelledPart> parts;
  for (const Entry& e : kParts) parts.push_back(build_labelled_part(e.name));
  return parts;
}

}  // namespace demold::datasets
