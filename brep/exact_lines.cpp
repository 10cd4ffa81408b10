// Exact lines from doubtful samples (include/demold/exact.hpp,
// exact_line_verdicts). A ray's verdict is only as good as the facets it
// meets: within a few deflections of its start, along a facet it grazes, or
// from inside a neighbour's chordal band, the tessellation decides it. The
// same line cast against the exact surfaces does not depend on the mesh,
// and costs a fraction of a millisecond where a face's sweeps and booleans
// cost tens to thousands.
#include <Standard_Failure.hxx>
#include <stdexcept>

#include "brep/prepare.hpp"
#include "demold/exact.hpp"
#include "line_caster.hpp"

namespace demold {
namespace {

// kFree, kBlocked or kUnsure for one direction.
LineVerdict verdict_of(LineMeets m) {
  switch (m) {
    case LineMeets::kNothing:
      return LineVerdict::kFree;
    case LineMeets::kCrossing:
      return LineVerdict::kBlocked;
    case LineMeets::kTouch:
      break;
  }
  return LineVerdict::kUnsure;
}

}  // namespace

struct ExactLines::Impl {
  Impl(const PartData& part, const LineParams& params)
      : caster(brep_shape(part), params.start_relative * part.size(),
               10 * part.size()),
        perpendicular_offset(params.perpendicular_offset_relative *
                             part.size()) {}
  LineCaster caster;
  double perpendicular_offset;
};

ExactLines::ExactLines(const PartData& part, const LineParams& params) {
  if (!part.solid)
    throw std::invalid_argument("exact lines need the part's B-rep solid");
  impl_ = std::make_unique<Impl>(part, params);
}

ExactLines::~ExactLines() = default;

LineVerdict ExactLines::verdict(const DoubtfulSample& s) {
  if (!s.exact_point) return LineVerdict::kUnsure;
  const Vec3 origin =
      s.both_ways ? s.point + s.normal * impl_->perpendicular_offset : s.point;
  // As the exact path's offset body, a perpendicular face's lines ignore
  // the face itself (taken as ruled along d).
  const FaceId skip = s.both_ways ? s.face : 0;
  try {
    const LineVerdict a =
        verdict_of(impl_->caster.cast(origin, s.direction, s.hit[0], skip));
    if (!s.both_ways || a == LineVerdict::kFree) return a;
    const LineVerdict b = verdict_of(
        impl_->caster.cast(origin, s.direction * -1.0, s.hit[1], skip));
    if (b == LineVerdict::kFree) return b;
    return a == LineVerdict::kBlocked && b == LineVerdict::kBlocked
               ? LineVerdict::kBlocked
               : LineVerdict::kUnsure;
  } catch (const Standard_Failure&) {
    return LineVerdict::kUnsure;
  }
}

std::vector<LineVerdict> exact_line_verdicts(
    const PartData& part, const std::vector<DoubtfulSample>& samples,
    const LineParams& params) {
  std::vector<LineVerdict> out;
  if (samples.empty()) return out;
  ExactLines lines(part, params);
  for (const DoubtfulSample& s : samples) out.push_back(lines.verdict(s));
  return out;
}

}  // namespace demold
