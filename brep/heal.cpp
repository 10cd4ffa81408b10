// Healing one solid with ShapeFix_Shape and checking it with
// BRepCheck_Analyzer. The analysis relies on closed, consistently oriented
// faces; a solid that is still invalid after healing is reported with the
// first defect the checker found, so the user knows what to repair.
#include <BRepCheck.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepCheck_ListOfStatus.hxx>
#include <BRepCheck_Result.hxx>
#include <ShapeExtend_Status.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <sstream>
#include <string>

#include "brep/prepare.hpp"
#include "demold/stage.hpp"

namespace demold {
namespace {

int count_sub_shapes(const TopoDS_Shape& shape, TopAbs_ShapeEnum type) {
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, type, map);
  return map.Extent();
}

/// Readable name of a BRepCheck status ("Self Intersecting Wire", ...).
std::string status_name(BRepCheck_Status status) {
  std::ostringstream out;
  BRepCheck::Print(status, out);
  std::string name = out.str();
  while (!name.empty() && (name.back() == '\n' || name.back() == ' '))
    name.pop_back();
  return name;
}

/// First defect recorded for `sub` (on itself or in the context of one of
/// its ancestors), or "" when there is none.
std::string first_defect(const BRepCheck_Analyzer& analyzer,
                         const TopoDS_Shape& sub) {
  const Handle(BRepCheck_Result)& result = analyzer.Result(sub);
  if (result.IsNull()) return {};
  for (BRepCheck_ListOfStatus::Iterator it(result->Status()); it.More();
       it.Next())
    if (it.Value() != BRepCheck_NoError) return status_name(it.Value());
  for (result->InitContextIterator(); result->MoreShapeInContext();
       result->NextShapeInContext())
    for (BRepCheck_ListOfStatus::Iterator it(result->StatusOnShape());
         it.More(); it.Next())
      if (it.Value() != BRepCheck_NoError) return status_name(it.Value());
  return {};
}

/// "face 12: Self Intersecting Wire": the first defective sub-shape, faces
/// first since they are what the user sees in reports.
std::string describe_defect(const BRepCheck_Analyzer& analyzer,
                            const TopoDS_Shape& solid) {
  static const std::pair<TopAbs_ShapeEnum, const char*> kTypes[] = {
      {TopAbs_FACE, "face"},   {TopAbs_EDGE, "edge"},
      {TopAbs_WIRE, "wire"},   {TopAbs_VERTEX, "vertex"},
      {TopAbs_SHELL, "shell"}, {TopAbs_SOLID, "solid"}};
  try {
    for (const auto& [type, name] : kTypes) {
      TopTools_IndexedMapOfShape map;
      TopExp::MapShapes(solid, type, map);
      for (int i = 1; i <= map.Extent(); ++i) {
        const std::string defect = first_defect(analyzer, map(i));
        if (defect.empty()) continue;
        // Sub-shapes are numbered like face ids; the solid is just "solid".
        if (type == TopAbs_SOLID) return defect + " on the solid";
        return std::string(name) + " " + std::to_string(i) + ": " + defect;
      }
    }
  } catch (const Standard_Failure&) {
    // Only the description failed; the verdict stands.
  }
  return "BRepCheck_Analyzer reports it invalid";
}

}  // namespace

namespace {

/// BRepCheck_Analyzer's verdict on `shape`, with the first defect.
void check_solid(HealedSolid& out) {
  enter_stage(Stage::kCheck);
  try {
    BRepCheck_Analyzer analyzer(out.shape, true, false);
    out.valid = analyzer.IsValid();
    out.problem = out.valid ? "" : describe_defect(analyzer, out.shape);
  } catch (const Standard_Failure& failure) {
    out.valid = false;
    out.problem =
        std::string("the validity check failed: ") + failure.GetMessageString();
  }
}

/// ShapeFix_Shape on `solid`; what it did goes to out.warnings.
void fix_solid(const TopoDS_Shape& solid, HealedSolid& out) {
  enter_stage(Stage::kHeal);
  try {
    Handle(ShapeFix_Shape) fixer = new ShapeFix_Shape(solid);
    fixer->Perform();
    if (!fixer->Status(ShapeExtend_DONE)) return;
    TopoDS_Shape fixed = fixer->Shape();
    // ShapeFix may wrap its result; keep the solid inside.
    if (!fixed.IsNull() && fixed.ShapeType() != TopAbs_SOLID) {
      TopExp_Explorer it(fixed, TopAbs_SOLID);
      if (it.More()) {
        fixed = it.Current();
        it.Next();
        if (it.More())
          out.warnings.push_back(
              "ShapeFix split the solid; only the first part is kept");
      } else {
        fixed.Nullify();
      }
    }
    if (fixed.IsNull()) {
      out.warnings.push_back(
          "ShapeFix returned no solid; the solid is used as read");
      return;
    }
    out.warnings.push_back(
        "ShapeFix healed the solid (faces " +
        std::to_string(count_sub_shapes(solid, TopAbs_FACE)) + " -> " +
        std::to_string(count_sub_shapes(fixed, TopAbs_FACE)) + ")");
    out.shape = fixed;
  } catch (const Standard_Failure& failure) {
    out.warnings.push_back(std::string("ShapeFix failed (") +
                           failure.GetMessageString() +
                           "); the solid is used as read");
    out.shape = solid;
  }
}

}  // namespace

HealedSolid heal_solid(const TopoDS_Shape& solid, bool heal) {
  // Check first: most solids of real files are valid, and ShapeFix costs
  // about twice the check. Only a solid that
  // fails is healed, then checked again.
  HealedSolid out;
  out.shape = solid;
  check_solid(out);
  if (out.valid || !heal) return out;
  const std::string before = out.problem;
  fix_solid(solid, out);
  if (out.shape.IsSame(solid)) return out;  // nothing was changed
  check_solid(out);
  if (out.valid) out.warnings.push_back("it had failed the check: " + before);
  return out;
}

}  // namespace demold
