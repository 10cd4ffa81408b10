// Writing labelled parts to disk: STEP geometry, the expected-classes JSON
// and the catalogue line, as produced by demold-datasets.
#pragma once

#include <TopoDS_Shape.hxx>
#include <string>

#include "labelled_parts.hpp"

namespace demold::datasets {

/// Removes OCCT's console printers from the default messenger so that STEP
/// writing and reading do not chatter on stdout. Idempotent.
void silence_occt_messages();

/// Writes `shape` as a STEP AP214 file in millimetres.
/// Throws std::runtime_error when OCCT cannot transfer or write it.
void write_step(const TopoDS_Shape& shape, const std::string& path);

/// Writes `shape` as an OCCT BREP file. Throws std::runtime_error.
void write_brep(const TopoDS_Shape& shape, const std::string& path);

/// Writes `shape` as an IGES 5.3 file (BRep mode, millimetres). Throws
/// std::runtime_error.
void write_iges(const TopoDS_Shape& shape, const std::string& path);
/// Tessellates `shape` (BRepMesh, linear deflection `relative_deflection`
/// of its diagonal, angular deflection `angular_deg`) and writes it as a
/// binary (or ASCII) STL with OCCT's StlAPI: the mesh inputs' tests and
/// benchmark. Returns the triangle count. Throws std::runtime_error.
size_t write_stl(const TopoDS_Shape& shape, const std::string& path,
                 double relative_deflection, double angular_deg = 20.0,
                 bool ascii = false);

/// The NAME.expected.json document (pretty-printed, keys in a fixed order):
///   {"name", "description", "direction": [x, y, z], "faces": [{"name",
///    "probe": [x, y, z], "normal": [x, y, z], "orientation", "access",
///    "inaccessible_type": 1 | 2 | null, "boundary": "..." | null,
///    "element", "regions": [{"orientation", "access"}]}]}
/// A key whose value is "don't check" is omitted (see ExpectedFace).
std::string expected_json(const LabelledPart& part);

/// "x,y,z" with the shortest decimal form that reads back exactly.
std::string format_direction(const Vec3& d);

}  // namespace demold::datasets
