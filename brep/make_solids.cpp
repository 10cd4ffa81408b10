// Collecting the solids of a file's shape. Files that hold only shells or
// faces (IGES above all) get a second chance: closed shells become solids as
// they are, and the other faces are sewn; only closed shells are kept, since
// accessibility needs an inside and an outside.
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "brep/prepare.hpp"

namespace demold {
namespace {

/// A solid bounded by the closed `shell`, oriented so that its faces' normals
/// point outwards. Null when OCCT cannot make one.
TopoDS_Shape solid_from_closed_shell(const TopoDS_Shell& shell) {
  BRepBuilderAPI_MakeSolid maker(shell);
  if (!maker.IsDone()) return {};
  TopoDS_Solid solid = maker.Solid();
  // MakeSolid keeps the shell's orientation, which may be inside out.
  BRepLib::OrientClosedSolid(solid);
  return solid;
}

/// Sewing tolerance: a small fraction of the size of what is sewn, so that
/// parts in metres and in millimetres both sew (1e-4 of the diagonal).
double sewing_tolerance(const TopoDS_Shape& shape) {
  Bnd_Box box;
  BRepBndLib::Add(shape, box, false);
  if (box.IsVoid()) return 1e-6;
  const double diagonal = std::sqrt(box.SquareExtent());
  return std::max(1e-6, 1e-4 * diagonal);
}

}  // namespace

std::vector<TopoDS_Shape> make_solids(const TopoDS_Shape& shape,
                                      std::vector<std::string>& warnings) {
  std::vector<TopoDS_Shape> solids;
  if (shape.IsNull())
    throw Error(ErrorKind::kNoSolid, "the file holds no shape");

  TopTools_IndexedMapOfShape solid_map;
  TopExp::MapShapes(shape, TopAbs_SOLID, solid_map);
  for (int i = 1; i <= solid_map.Extent(); ++i) solids.push_back(solid_map(i));
  if (!solids.empty()) return solids;

  // No solid: closed shells become solids directly; open shells and free
  // faces are sewn together.
  int closed_shells = 0, open_shells = 0, free_faces = 0;
  BRepBuilderAPI_Sewing sewing(sewing_tolerance(shape));
  bool anything_to_sew = false;
  try {
    TopTools_IndexedMapOfShape shell_map;
    TopExp::MapShapes(shape, TopAbs_SHELL, shell_map);
    for (int i = 1; i <= shell_map.Extent(); ++i) {
      const TopoDS_Shell& shell = TopoDS::Shell(shell_map(i));
      if (BRep_Tool::IsClosed(shell)) {
        TopoDS_Shape solid = solid_from_closed_shell(shell);
        if (!solid.IsNull()) {
          solids.push_back(solid);
          ++closed_shells;
          continue;
        }
      }
      ++open_shells;
      sewing.Add(shell);
      anything_to_sew = true;
    }
    // Faces outside any shell.
    for (TopExp_Explorer it(shape, TopAbs_FACE, TopAbs_SHELL); it.More();
         it.Next()) {
      sewing.Add(it.Current());
      ++free_faces;
      anything_to_sew = true;
    }
  } catch (const Standard_Failure& failure) {
    warnings.push_back(std::string("turning shells into solids failed: ") +
                       failure.GetMessageString());
  }
  if (closed_shells > 0)
    warnings.push_back("no solid in the file: made " +
                       std::to_string(closed_shells) +
                       " solid(s) from closed shells");

  if (anything_to_sew) {
    int sewn_solids = 0, still_open = 0;
    try {
      sewing.Perform();
      const TopoDS_Shape sewn = sewing.SewedShape();
      TopTools_IndexedMapOfShape sewn_shells;
      if (!sewn.IsNull()) TopExp::MapShapes(sewn, TopAbs_SHELL, sewn_shells);
      for (int i = 1; i <= sewn_shells.Extent(); ++i) {
        const TopoDS_Shell& shell = TopoDS::Shell(sewn_shells(i));
        TopoDS_Shape solid;
        if (BRep_Tool::IsClosed(shell)) solid = solid_from_closed_shell(shell);
        if (solid.IsNull()) {
          ++still_open;
        } else {
          solids.push_back(solid);
          ++sewn_solids;
        }
      }
    } catch (const Standard_Failure& failure) {
      warnings.push_back(std::string("sewing failed: ") +
                         failure.GetMessageString());
    }
    warnings.push_back("sewed " + std::to_string(open_shells) +
                       " open shell(s) and " + std::to_string(free_faces) +
                       " free face(s): " + std::to_string(sewn_solids) +
                       " closed shell(s) made solids, " +
                       std::to_string(still_open) + " open shell(s) ignored");
  }

  if (solids.empty())
    throw Error(ErrorKind::kNoSolid,
                "no solid in the file, and its " + std::to_string(open_shells) +
                    " open shell(s) and " + std::to_string(free_faces) +
                    " free face(s) do not sew into a closed one");
  return solids;
}

}  // namespace demold
