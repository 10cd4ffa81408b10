// Internal API of the brep layer, with OCCT types: the stages that load_part
// chains, exposed for datasets/ (which builds shapes procedurally and prepares
// them without a file) and for the brep tests. Nothing under include/ may
// include this header. Users need ${OpenCASCADE_INCLUDE_DIR} on their include
// path; they include it as "brep/prepare.hpp".
#pragma once

#include <TopoDS_Shape.hxx>
#include <cstdint>
#include <string>
#include <vector>

#include "demold/brep.hpp"
#include "demold/part.hpp"

namespace demold {

/// The B-rep solid behind a PartData (declared opaque in part.hpp).
struct BrepSolid {
  TopoDS_Shape shape;  ///< the solid, as tessellated; MapShapes order = ids
};

/// The OCCT solid of `part`; throws std::invalid_argument when it has none
/// (procedural test data).
const TopoDS_Shape& brep_shape(const PartData& part);

/// Removes every printer of Message::DefaultMessenger(), so that OCCT (the
/// STEP and IGES readers above all) prints nothing on stdout. Idempotent.
/// Not thread-safe: call it before any other OCCT work.
void silence_occt_messages();

/// "step" (.step, .stp), "iges" (.iges, .igs) or "brep" (.brep, .brp), by the
/// extension of `path` in any case. Throws Error(kUnreadableFile) for any
/// other extension.
std::string format_of_path(const std::string& path);

/// Reads the whole file `path` of the given `format` (see format_of_path) as
/// one shape, lengths in millimetres. Reader remarks worth knowing go to
/// `warnings`. Throws Error(kUnreadableFile) when the file is missing, empty,
/// unreadable or cannot be parsed, Error(kNoSolid) when it parses but no
/// shape can be transferred from it.
TopoDS_Shape read_shape(const std::string& path, const std::string& format,
                        std::vector<std::string>& warnings);

/// The solids of `shape` in file order (TopExp::MapShapes order). When it has
/// none, closed shells are turned into solids and the remaining faces sewn;
/// only closed shells become solids. What sewing did goes to `warnings`.
/// Throws Error(kNoSolid) when no solid can be made.
std::vector<TopoDS_Shape> make_solids(const TopoDS_Shape& shape,
                                      std::vector<std::string>& warnings);

/// Outcome of healing and checking one solid.
struct HealedSolid {
  TopoDS_Shape shape;   ///< the solid to analyze (healed if healing ran)
  bool valid = true;    ///< passed BRepCheck_Analyzer after healing
  std::string problem;  ///< first defect BRepCheck found, when not valid
  std::vector<std::string> warnings;  ///< what healing changed
};

/// Checks `solid` with BRepCheck_Analyzer; if it fails and `heal` is set, runs
/// ShapeFix_Shape and checks the result again.
/// Never throws for bad geometry: OCCT failures make the solid invalid.
HealedSolid heal_solid(const TopoDS_Shape& solid, bool heal);

/// A solid of a file that passed (or was allowed past) the validity check.
struct FileSolid {
  TopoDS_Shape shape;
  int32_t solid_index = 0;            ///< 1-based, in file order
  std::vector<std::string> warnings;  ///< healing remarks for this solid
};

/// Reads `path`, makes its solids and heals/checks each one: the first half
/// of load_part. Sets `info.format`, adds file-level warnings (and each
/// solid's healing warnings prefixed "solid N: ") to `info.warnings`, rejected
/// solids to `info.solid_errors`, and the read and heal times to
/// `info.timings`. Throws Error(kUnreadableFile), Error(kNoSolid) or, when
/// every solid is rejected, Error(kInvalidShape).
std::vector<FileSolid> read_solids(const std::string& path,
                                   const LoadParams& params, LoadResult& info);

/// Tessellates one solid and computes what the analysis needs: the tagged
/// mesh, per-face data with exact areas and normals, interior and outer-wire
/// samples, and the face graph with edge convexity. Face, edge and vertex ids
/// follow TopExp::MapShapes order on `solid`. Any existing triangulation of
/// `solid` is replaced. A face that fails to mesh is still listed, without
/// triangles or samples, and named in `PartData::warnings`.
/// `solid_index` is copied to PartData::solid_index. When `timings` is not
/// null the tessellate, sample and graph times are added to it.
/// Throws Error(kInvalidShape) when `solid` is null or has no face.
PartData prepare_solid(const TopoDS_Shape& solid, int32_t solid_index,
                       const LoadParams& params, LoadTimings* timings);

}  // namespace demold
