// A brute-force reference classifier, independent of demold's pipeline,
// used only to check the hand-derived expectations of the labelled parts:
// it samples each face densely, shoots exact rays (OCCT line/face
// intersection) along +/-d and applies the contract's definitions literally.
#pragma once

#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "demold/geometry.hpp"

namespace demold::datasets::testing {

/// What the oracle concludes about one face.
struct OracleFace {
  std::string orientation;
  std::string access;
  std::string element;        ///< "" when no element rule applies (mixed)
  std::string boundary;       ///< "" = null
  int inaccessible_type = 0;  ///< 0 = null
  std::map<std::string, std::string> regions;  ///< dual faces only
  int samples = 0;                             ///< interior samples used
  int wire_samples = 0;  ///< outer-wire samples used (boundary only)
};

class Oracle {
 public:
  /// `solid` must be one closed solid; `direction` unit.
  Oracle(const TopoDS_Shape& solid, const Vec3& direction);
  ~Oracle();

  /// Face ids as in TopExp::MapShapes(solid, TopAbs_FACE): 1..face_count().
  int face_count() const;
  const TopoDS_Face& face(int id) const;

  /// Classifies face `id`. `spacing` is the sample spacing, mm.
  OracleFace classify(int id, double spacing) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace demold::datasets::testing
