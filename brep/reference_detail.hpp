// Private to the reference (brep/reference_*.cpp) and its tests: the points
// it samples on a face and the lines it casts. Written on OCCT alone; nothing
// here is shared with the rays or the exact path.
#pragma once

#include <BRepAdaptor_Surface.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <Bnd_Box.hxx>
#include <IntCurvesFace_Intersector.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>
#include <memory>
#include <vector>

#include "demold/reference.hpp"

namespace demold::reference_detail {

/// A point of a face with its outward unit normal and the area it stands
/// for (|Du x Dv| times its UV cell).
struct SamplePoint {
  gp_Pnt point;
  gp_Dir normal;
  double weight = 0;
};

struct FaceSamples {
  std::vector<SamplePoint> points;
  double area = 0;          ///< exact, mm^2
  double size = 0;          ///< square root of the area, mm
  double tolerance = 0;     ///< largest edge/vertex tolerance around it
  double margin = 0;        ///< every point is this far from the edges
  double start_offset = 0;  ///< lines start this far out along the normal
};

/// Largest tolerance of the edges of `face` and of the faces sharing an
/// edge with it. `edge_faces` maps every edge of the solid to its
/// faces (TopExp::MapShapesAndAncestors).
double local_tolerance(
    const TopoDS_Face& face,
    const TopTools_IndexedDataMapOfShapeListOfShape& edge_faces);

/// Dense jittered-grid points in the face's UV box, proportioned to its 3D
/// extents, kept when the face's classifier puts them IN and they are at
/// least the margin from every edge of the face (ReferenceParams) and
/// margin_tolerances times its tolerance from each vertex. The grid
/// is refined while fewer than a quarter of the aim survive. Deterministic:
/// the jitter is seeded by `seed`.
/// `aim`: the points wanted (samples_per_face when 0).
FaceSamples sample_face(const TopoDS_Face& face, unsigned seed,
                        double tolerance, const ReferenceParams& params,
                        int aim = 0);

/// Distance from `p` to the nearest edge of `face`, by polylines whose chord
/// error is under `chord` mm (tests use it to check sample_face).
double distance_to_edges(const TopoDS_Face& face, const gp_Pnt& p,
                         double chord);

/// Exact line/B-rep intersection against every face of a solid, with a box
/// per face to skip the faces a line misses.
class SolidLines {
 public:
  /// @param solid the solid whose faces block lines
  /// @param tolerance handed to IntCurvesFace_Intersector
  SolidLines(const TopoDS_Shape& solid, double tolerance);
  /// Whether the half-line from `start` along unit `dir` enters the solid
  /// (meets a face whose outward normal faces it) farther than `ignore`
  /// from `start`.
  /// A point within the band of its line slides along its own face: hits on
  /// face `own` (1-based, 0: none) where the face is within `sin_slide` of
  /// the line (|n.dir| <= sin_slide) do not block (a dish 0.4 um deep on a
  /// wall along d; test ReferenceLines.PerpendicularFaceSlidesAlongItself).
  /// Where its normal turns out of the band (a recess's rounded end) its
  /// own face still blocks.
  bool blocked(const gp_Pnt& start, const gp_Dir& dir, double ignore,
               int own = 0, double sin_slide = 0) {
    return cast(start, dir, ignore, false, nullptr, nullptr, own, sin_slide);
  }
  /// The same, and the nearest such hit: its face id (1-based) and its
  /// distance from `start` (for tracing lines by hand).
  bool nearest_hit(const gp_Pnt& start, const gp_Dir& dir, double ignore,
                   int& face, double& distance, int own = 0,
                   double sin_slide = 0) {
    return cast(start, dir, ignore, true, &face, &distance, own, sin_slide);
  }
  long lines() const { return lines_; }

 private:
  bool cast(const gp_Pnt& start, const gp_Dir& dir, double ignore, bool nearest,
            int* face, double* distance, int own, double sin_slide);
  TopTools_IndexedMapOfShape faces_;
  std::vector<Bnd_Box> boxes_;  ///< enlarged by the edges' tolerance
  std::vector<double> edge_tolerances_;
  std::vector<int> order_;  ///< face indices, analytic surfaces first
  // Per face, built on first use: the intersector on the untrimmed
  // surface and the face's own classifier of its hits (OCCT's restricted
  // intersector builds a new classifier for every line).
  std::vector<std::unique_ptr<IntCurvesFace_Intersector>> intersectors_;
  std::vector<std::unique_ptr<BRepTopAdaptor_FClass2d>> classifiers_;
  std::vector<std::unique_ptr<BRepAdaptor_Surface>> surfaces_;
  std::vector<char> flips_;  ///< outward normal is -(Du x Dv)
  /// Whether the line enters the material at (u, v) of face i; `facing`
  /// gets n.dir there.
  bool enters(int i, double u, double v, const gp_Dir& dir,
              double* facing) const;
  bool stays_in_band(int i, const gp_Pnt& start, const gp_Dir& dir, double t,
                     double sin_slide) const;
  double tolerance_;
  double reach_;  ///< longer than any chord of the solid
  long lines_ = 0;
  /// Slides along its own face followed by the line being cast.
  int slides_ = 0;
  static constexpr int kMaxSlides = 64;
};

}  // namespace demold::reference_detail
