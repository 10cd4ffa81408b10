// Internal to demold_datasets: the per-part builder functions and the small
// modelling and labelling helpers they share.
#pragma once

#include <TopoDS_Shape.hxx>
#include <array>
#include <gp_Trsf.hxx>
#include <optional>
#include <string>
#include <vector>

#include "labelled_parts.hpp"

namespace demold::datasets::detail {

// ---- modelling --------------------------------------------------------

/// A closed polygon in the XZ plane, as (x, z) pairs, counter-clockwise
/// when viewed with x to the right and z up (positive signed area).
using Profile = std::vector<std::array<double, 2>>;

/// The polygon at y = y0 extruded to y = y1 (> y0). Lateral face i is built
/// on the edge from vertex i to vertex i + 1; the caps are y = y0 and y1.
TopoDS_Shape prism_xz(const Profile& profile, double y0, double y1);

/// The axis-aligned box [lo, hi].
TopoDS_Shape box(const Vec3& lo, const Vec3& hi);

/// A cylinder of radius r and height h on the base point `base`, along the
/// unit `axis`. `seam` (unit, perpendicular to axis) is where OCCT puts the
/// seam edge of the lateral face: builders point it where the face is cut
/// away or where no probe goes.
TopoDS_Shape cylinder(const Vec3& base, const Vec3& axis, const Vec3& seam,
                      double r, double h);

/// A cone frustum on the base point `base` along the unit `axis`: radius r1
/// at the base, r2 at height h (seam as for cylinder()).
TopoDS_Shape cone(const Vec3& base, const Vec3& axis, const Vec3& seam,
                  double r1, double r2, double h);

/// A truncated pyramid standing on the z = lo.z plane: its base is the
/// rectangle [lo.x, hi.x] x [lo.y, hi.y], its top (at z = hi.z) the base
/// inset by `inset` on every side. Every face but the base faces +z.
TopoDS_Shape frustum(const Vec3& lo, const Vec3& hi, double inset);

/// Boolean union / difference, with coplanar and co-cylindrical faces merged
/// (ShapeUpgrade_UnifySameDomain) so that the face list is the one a CAD
/// user would draw. The result is the single solid of the operation; throws
/// std::runtime_error when there is not exactly one.
TopoDS_Shape fuse(const TopoDS_Shape& a, const TopoDS_Shape& b);
TopoDS_Shape cut(const TopoDS_Shape& a, const TopoDS_Shape& b);

// ---- labelling --------------------------------------------------------

/// A probe point with the outward normal there.
struct Probe {
  Vec3 p, n;
};

/// The middle of lateral face i of prism_xz(profile, y0, y1), taken at y,
/// with its outward normal (the edge direction turned clockwise).
Probe edge_probe(const Profile& profile, size_t i, double y);

/// A fully accessible face of orientation `orientation` that demolds as
/// `element`; inaccessible_type and boundary must be null.
ExpectedFace accessible(const std::string& name, const Probe& at,
                        const char* orientation, const char* element);

/// A fully inaccessible non-dual face (element side_core, boundary null).
/// `type` is 1 or 2, or std::nullopt when it is borderline; perpendicular
/// faces always pass std::nullopt (the paper types positive/negative faces
/// only).
ExpectedFace inaccessible(const std::string& name, const Probe& at,
                          const char* orientation, std::optional<int> type);

/// A partially accessible non-dual face (element side_core, type null).
/// `boundary` is a boundary name for positive/negative faces, "" (null) for
/// perpendicular ones, or std::nullopt when borderline.
ExpectedFace partial(const std::string& name, const Probe& at,
                     const char* orientation,
                     std::optional<std::string> boundary);

/// A dual face: its overall access and element, and its regions.
ExpectedFace dual(const std::string& name, const Probe& at, const char* access,
                  const char* element,
                  std::vector<std::pair<std::string, std::string>> regions,
                  std::optional<int> type, std::optional<std::string> boundary);

/// `part` moved rigidly by `trsf`, its direction, probes and normals moved
/// with it: the classes do not change under a rigid motion of both.
LabelledPart transformed(const LabelledPart& part, const gp_Trsf& trsf,
                         const std::string& name,
                         const std::string& description);

// ---- the parts ------------------------------------------------------------

// parts_basic.cpp
LabelledPart plain_box();
LabelledPart chamfered_drafted_block();
LabelledPart box_top_pocket();
LabelledPart box_top_boss();
LabelledPart free_rod();
LabelledPart box_top_pocket_oblique();
LabelledPart t_slot_oblique();
// parts_paper.cpp
LabelledPart overhang_slot_type1();
LabelledPart stepped_overhangs_type2();
LabelledPart roof_hole_cavity();
LabelledPart overhang_step_partial();
// parts_undercuts.cpp
LabelledPart t_slot();
LabelledPart side_groove();
LabelledPart half_ledge_wall();
LabelledPart box_through_side_hole();
LabelledPart box_blind_side_hole();
LabelledPart box_horizontal_cylinder();
// parts_local_depth.cpp
LabelledPart shallow_pocket_0p01_plate30();
LabelledPart shallow_pocket_0p05_plate30();
LabelledPart shallow_pocket_0p3_plate30();
LabelledPart shallow_pocket_0p01_plate300();
LabelledPart shallow_pocket_0p05_plate300();
LabelledPart shallow_pocket_0p3_plate300();
LabelledPart neck_under_collar_10();
LabelledPart neck_under_collar_280();
LabelledPart flat_cone_pocket_plate30();
LabelledPart flat_cone_pocket_plate300();
LabelledPart wall_over_leaning_face_20();
LabelledPart wall_over_leaning_face_300();

}  // namespace demold::datasets::detail
