// Labelled parts for issue 35 (mold_parts.hpp): draft classes, side actions
// and parting lines. d = +z throughout. Every expectation is derived in the
// comment above its builder from the geometry alone.
#include <BRepPrimAPI_MakeSphere.hxx>
#include <cmath>
#include <gp_Pnt.hxx>
#include <stdexcept>

#include "mold_parts.hpp"
#include "part_builders.hpp"

namespace demold::datasets {
namespace {

using detail::box;
using detail::cut;
using detail::cylinder;
using detail::frustum;
using detail::fuse;
using detail::prism_xz;

const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};
constexpr double kDeg = M_PI / 180;

ExpectedDraft draft(const Vec3& probe, const char* cls, double lo, double hi,
                    double tolerance = 0.05) {
  return {probe, cls, lo, hi, tolerance};
}

// A 60 x 40 x 30 box. Its four walls lie along d: free both ways, molded by
// both halves, draft 0 everywhere (requires_draft). The top opens to the
// cavity and the bottom to the core, at 90 degrees. The walls go with the
// cavity, so the parting line is the bottom's rim: one planar loop of
// 2 x (60 + 40) = 200 mm.
MoldPart box_no_draft() {
  MoldPart p;
  p.name = "mold_box_no_draft";
  p.description = "box without draft: walls requires_draft, one planar loop";
  p.shape = box({0, 0, 0}, {60, 40, 30});
  p.direction = kZ;
  p.drafts = {draft({0, 20, 15}, "requires_draft", 0, 0),
              draft({60, 20, 15}, "requires_draft", 0, 0),
              draft({30, 0, 15}, "requires_draft", 0, 0),
              draft({30, 40, 15}, "requires_draft", 0, 0),
              draft({30, 20, 30}, "draft_ok", 90, 90),
              draft({30, 20, 0}, "draft_ok", 90, 90)};
  p.parting = {1, 1, 200};
  p.side_cores = 0;
  return p;
}

// The same box drafted 2 degrees: its walls lean in by 30 tan 2deg toward
// the top and face the cavity at 2 degrees (draft_ok at the default 1).
// They are positive, so the cavity forms them down to the bottom's rim:
// one planar loop of 200 mm.
MoldPart box_draft_2deg() {
  MoldPart p;
  p.name = "mold_box_draft_2deg";
  p.description = "box drafted 2 degrees: every face draft_ok";
  const double inset = 30 * std::tan(2 * kDeg);
  p.shape = frustum({0, 0, 0}, {60, 40, 30}, inset);
  p.direction = kZ;
  const double mid = inset / 2;  // the walls' offset at half height
  p.drafts = {draft({mid, 20, 15}, "draft_ok", 2, 2),
              draft({60 - mid, 20, 15}, "draft_ok", 2, 2),
              draft({30, mid, 15}, "draft_ok", 2, 2),
              draft({30, 40 - mid, 15}, "draft_ok", 2, 2),
              draft({30, 20, 30}, "draft_ok", 90, 90)};
  p.parting = {1, 1, 200};
  p.side_cores = 0;
  return p;
}

// A 60 x 40 x 30 block with a dovetail slot along y: 10 wide at the top
// (x 25..35), 20 wide at its floor (z 15). The slot's walls face into the
// slot and down: n.d = -5 / sqrt(250), asin = -18.43 degrees. Each wall
// meets the top, which the cavity forms, so it is drafted against the
// cavity and leans over it: negative. The floor faces +z, partly under the
// walls (a side core forms it); it meets only the walls, drafted against
// the cavity too: 90 degrees, draft_ok. The parting line is the bottom's
// rim, as on the plain box: one planar loop of 200 mm.
MoldPart dovetail_slot() {
  MoldPart p;
  p.name = "mold_dovetail_slot";
  p.description = "dovetail slot: its walls lean over (negative draft)";
  p.shape = prism_xz({{0, 0},
                      {60, 0},
                      {60, 30},
                      {35, 30},
                      {40, 15},
                      {20, 15},
                      {25, 30},
                      {0, 30}},
                     0, 40);
  p.direction = kZ;
  const double lean = std::asin(5 / std::sqrt(250.0)) / kDeg;
  p.drafts = {draft({37.5, 20, 22.5}, "negative", -lean, -lean),
              draft({22.5, 20, 22.5}, "negative", -lean, -lean),
              draft({30, 20, 15}, "draft_ok", 90, 90)};
  p.parting = {1, 1, 200};
  return p;
}

// An 80 x 60 x 20 box with a cylinder r 8 along x (x 20..60) on its top,
// axis at z 26: it sinks 2 mm into the box. The cylinder's upper half faces
// the cavity, which forms it (draft up to 90 degrees); its lower half down
// to the box top is shadowed by the box (a side core), drafted against the
// cavity like the rest of the face: it leans over down to the line where
// it enters the box, n.d = -6/8, asin = -48.59 degrees. Both signs on one
// face: straddle.
MoldPart horizontal_boss() {
  MoldPart p;
  p.name = "mold_horizontal_boss";
  p.description = "horizontal cylinder on a box: straddle";
  p.shape =
      fuse(box({0, 0, 0}, {80, 60, 20}), cylinder({20, 30, 26}, kX, kZ, 8, 40));
  p.direction = kZ;
  const double low = -std::asin(6.0 / 8.0) / kDeg;
  // The samples come within 0.4 degrees of the top line.
  p.drafts = {draft({40, 30, 34}, "straddle", low, 90, 0.5)};
  return p;
}

// A 60 x 40 x 40 block whose bottom steps: z 0 for x 0..30, z 10 for x
// 30..60 (a prism along y). The riser at x 30 faces +x; up from it the
// rays meet the upper bottom, down they run free: the core forms it, as it
// forms both bottoms. The walls along d go with the cavity, so the parting
// line runs along the bottoms' rims and up the riser's two ends: one loop,
// not planar, of 40 + 40 (the x walls) + 2 x (30 + 10 + 30) = 220 mm.
MoldPart stepped_parting() {
  MoldPart p;
  p.name = "mold_stepped_parting";
  p.description = "stepped bottom: one parting loop, not planar";
  p.shape =
      prism_xz({{0, 0}, {30, 0}, {30, 10}, {60, 10}, {60, 40}, {0, 40}}, 0, 40);
  p.direction = kZ;
  p.parting = {1, 0, 220};
  p.side_cores = 0;
  return p;
}

// A rod r 10 along x (x 0..60, axis on z = 0) standing free. Its
// cylinder is dual: the upper half faces the cavity, the lower half the
// core, both free. Its ends lie along d, free both ways, and go with the
// cavity (the rule of parting_sides), so the parting line runs along both
// silhouette lines (z = 0, y = +-10) and down the lower halves of the end
// circles: one closed loop of 2 x 60 + 2 pi 10 = 182.83 mm, not planar (a
// designer would cut across the ends: docs/design/parting-line.md).
MoldPart horizontal_rod() {
  MoldPart p;
  p.name = "mold_horizontal_rod";
  p.description = "free horizontal rod: silhouettes joined to the end rims";
  p.shape = cylinder({0, 0, 0}, kX, kZ, 10, 60);
  p.direction = kZ;
  p.parting = {1, 0, 120 + 20 * M_PI};
  p.side_cores = 0;
  return p;
}

// A free sphere r 20: one dual face split at its equator, the only parting
// line: one closed planar loop of 2 pi 20 = 125.66 mm across d. Traced over
// the mesh, its chords run inside the circle (0.5 % shorter at most).
MoldPart free_sphere() {
  MoldPart p;
  p.name = "mold_free_sphere";
  p.description = "free sphere: its silhouette is one planar loop";
  p.shape = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 20).Solid();
  p.direction = kZ;
  p.parting = {1, 1, 40 * M_PI, 5e-3};
  p.side_cores = 0;
  return p;
}

// A 60 x 40 x 40 box with a blind hole r 8, 20 deep, along -x from the
// x = 60 wall at (y 20, z 20): an external undercut that a slider pulls
// out along +x (stroke 20 mm).
MoldPart side_hole() {
  MoldPart p;
  p.name = "mold_side_hole";
  p.description = "blind side hole: slider along +x";
  p.shape =
      cut(box({0, 0, 0}, {60, 40, 40}), cylinder({40, 20, 20}, kX, kZ, 8, 30));
  p.direction = kZ;
  p.actions = {{{40, 20, 20}, "slider", kX}};
  p.side_cores = 1;
  return p;
}

// An 80 x 60 x 40 box hollowed from below (walls and roof 5 thick: the core
// forms the inside) with a catch rib on the inner x = 5 wall: x 5..8, y
// 20..40, z 15..18. Going up off the core the rib's top meets core steel
// above it: an internal undercut on the core side. No straight line frees
// the rib's top (up: the roof; across: the other walls), but a lifter
// standing beside the wall, moving away from it (+x) by the rib's 3 mm
// while the part ejects, releases it.
MoldPart lifter_rib() {
  MoldPart p;
  p.name = "mold_lifter_rib";
  p.description = "catch rib inside a box hollowed from below: lifter +x";
  p.shape =
      fuse(cut(box({0, 0, 0}, {80, 60, 40}), box({5, 5, -1}, {75, 55, 35})),
           box({4, 20, 15}, {8, 40, 18}));
  p.direction = kZ;
  p.actions = {{{6.5, 30, 18}, "lifter", kX}};
  return p;
}

// A box with a recess 10 x 10 and 0.02 mm deep in its x = max wall (a
// texture step, a logo): its side core would travel 0.02 mm, less than the
// default bump-off of 0.05 mm, so the part strips off it. At two sizes: a
// 60 x 40 x 30 box and a 300 x 200 x 20 plate (the depth is absolute, not
// a share of the part).
MoldPart bump_off_recess(const char* name, const Vec3& size, double zmid) {
  MoldPart p;
  p.name = name;
  p.description = "0.02 mm recess in a side wall: bump_off";
  const double ymid = size.y / 2;
  p.shape = cut(box({0, 0, 0}, size), box({size.x - 0.02, ymid - 5, zmid - 5},
                                          {size.x + 1, ymid + 5, zmid + 5}));
  p.direction = kZ;
  p.actions = {{{size.x - 0.02, ymid, zmid}, "bump_off", kX}};
  p.side_cores = 1;
  return p;
}
MoldPart bump_off_box() {
  return bump_off_recess("mold_bump_off_box", {60, 40, 30}, 15);
}
MoldPart bump_off_plate() {
  return bump_off_recess("mold_bump_off_plate", {300, 200, 20}, 10);
}

// A 60 x 60 x 40 box with a vertical blind hole r 8 from the top (a core
// pin of the cavity forms it) and an internal groove r 12, z 20..25,
// around it: every straight line out of the groove meets the part, and a
// lifter cannot reach it either (no pull across d frees the whole ring).
MoldPart internal_groove() {
  MoldPart p;
  p.name = "mold_internal_groove";
  p.description = "internal groove around a core pin: no side action";
  p.shape = cut(
      cut(box({0, 0, 0}, {60, 60, 40}), cylinder({30, 30, 10}, kZ, kX, 8, 31)),
      cylinder({30, 30, 20}, kZ, kX, 12, 5));
  p.direction = kZ;
  p.actions = {{{30, 42, 22.5}, "none", {}}};
  return p;
}

// An 80 x 60 x 30 box with three blind pockets 10 deep from its top (12 x
// 12 at x 10, 34, 58; y 24) and a blind hole r 5, 20 deep, from its x = 80
// wall (y 30, z 15). Along z the core and cavity form the pockets, and the
// hole needs one slider (cost 1). Along x the three pockets each need a
// slider (cost 3), along y the pockets and the hole (4). The pockets move
// the principal axes of inertia off the box's; along any direction tilted
// off z the pockets' walls lean over and become undercuts. A designer
// picks z.
MoldPart auto_pockets_holes() {
  MoldPart p;
  p.name = "mold_auto_pockets_holes";
  p.description = "box with top pockets and a side hole: auto picks z";
  TopoDS_Shape s = box({0, 0, 0}, {80, 60, 30});
  for (double x : {10.0, 34.0, 58.0})
    s = cut(s, box({x, 24, 20}, {x + 12, 36, 31}));
  p.shape = cut(s, cylinder({60, 30, 15}, kX, kZ, 5, 21));
  p.direction = kZ;
  p.actions = {{{60, 30, 15}, "slider", kX}};
  p.side_cores = 1;
  p.auto_axis = kZ;
  return p;
}

struct Entry {
  const char* name;
  MoldPart (*build)();
};
constexpr Entry kParts[] = {
    {"mold_box_no_draft", box_no_draft},
    {"mold_box_draft_2deg", box_draft_2deg},
    {"mold_dovetail_slot", dovetail_slot},
    {"mold_horizontal_boss", horizontal_boss},
    {"mold_stepped_parting", stepped_parting},
    {"mold_horizontal_rod", horizontal_rod},
    {"mold_free_sphere", free_sphere},
    {"mold_side_hole", side_hole},
    {"mold_lifter_rib", lifter_rib},
    {"mold_bump_off_box", bump_off_box},
    {"mold_bump_off_plate", bump_off_plate},
    {"mold_internal_groove", internal_groove},
    {"mold_auto_pockets_holes", auto_pockets_holes},
};

}  // namespace

std::vector<std::string> mold_part_names() {
  std::vector<std::string> out;
  for (const Entry& e : kParts) out.emplace_back(e.name);
  return out;
}

MoldPart build_mold_part(const std::string& name) {
  for (const Entry& e : kParts)
    if (name == e.name) return e.build();
  throw std::invalid_argument("no mold part named " + name);
}

}  // namespace demold::datasets
