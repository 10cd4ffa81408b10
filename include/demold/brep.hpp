// The brep layer's public API: everything that touches OCCT hides behind it.
#pragma once

#include <string>
#include <vector>

#include "demold/error.hpp"
#include "demold/part.hpp"

namespace demold {

/// How a file is read and each of its solids prepared.
struct LoadParams {
  /// Linear deflection of the tessellation as a fraction of the solid's
  /// bounding-box diagonal. Default 1e-3 (0.1 mm on a 100 mm part).
  double relative_deflection = 1e-3;
  /// Angular deflection of the tessellation, degrees. Default 20.
  double angular_deflection_deg = 20.0;
  /// Interior ray samples per solid, spread over the faces by area.
  int samples_per_solid = 20000;
  /// Fewest interior samples on any face, however small. Default 12.
  int min_samples_per_face = 12;
  /// Most interior samples on any face. Default 4000.
  int max_samples_per_face = 4000;
  /// Samples along the outer wire per face: spacing is the face's outer
  /// wire length divided by this, at least `min_wire_samples`.
  int wire_samples_per_face = 32;
  int min_wire_samples = 8;
  /// Wire samples are moved this far into the face, as a fraction of the
  /// solid's diagonal (capped by the size of the triangle they sit in), so
  /// that their rays do not run along the neighbouring face. Default 1e-4.
  double wire_inset_relative = 1e-4;
  /// Each wire sample has a twin this far into the face (same fraction;
  /// capped at three quarters of its triangle; none where that is under
  /// three wire insets): a shadow along the wire that reaches the twin is
  /// wider than a hundred of the exact path's slivers (1e-5 of the
  /// diagonal), a real strip, not a contact along the edge. Default 1e-3.
  double strip_inset_relative = 1e-3;
  /// Dihedral angles within this many degrees of 180 make a tangent edge.
  double tangent_angle_deg = 1.0;
  /// Run ShapeFix on every solid. Default true.
  bool heal = true;
  /// Analyze solids that still fail BRepCheck after healing (with a
  /// warning) instead of rejecting them.
  bool allow_invalid = false;
};

/// Wall-clock times of the stages of loading, milliseconds.
struct LoadTimings {
  double read = 0;        ///< file parse and transfer
  double heal = 0;        ///< ShapeFix, sewing, validity check
  double tessellate = 0;  ///< BRepMesh
  double sample = 0;      ///< face data, samples with exact normals
  double graph = 0;       ///< adjacency graph with edge convexity
};

/// A solid of the file that could not be prepared.
struct SolidError {
  int32_t solid_index = 0;
  ErrorKind kind = ErrorKind::kInvalidShape;
  std::string message;
};

/// Every solid of one file.
struct LoadResult {
  std::string format;  ///< "step", "iges" or "brep"
  std::vector<PartData> solids;
  std::vector<SolidError> solid_errors;  ///< solids that were rejected
  /// File-level warnings, then every solid's own warnings prefixed
  /// "solid N: " (the same ones PartData::warnings holds unprefixed).
  std::vector<std::string> warnings;
  LoadTimings timings;
};

/// Reads a STEP (.step/.stp), IGES (.iges/.igs) or OCCT BREP (.brep) file,
/// chosen by extension (any case), heals it, turns shells into solids where
/// it can, and prepares every solid (tessellation, samples, face graph).
/// Lengths are converted to millimetres.
/// Throws demold::Error: kUnreadableFile, kNoSolid, kInvalidShape (when no
/// solid of the file is valid).
LoadResult load_part(const std::string& path, const LoadParams& params = {});

/// Initialises what every first read of a process sets up (OCCT's message
/// printers silenced, the STEP and IGES controllers and their units), so
/// that processes forked afterwards read their first file as fast as later
/// ones. Reading gives the same shapes with or without it.
void warm_up_readers();

}  // namespace demold
