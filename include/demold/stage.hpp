// The stage a process is in, published for a supervising process: when OCCT
// crashes or hangs on a malformed file, the supervisor (src/cli/supervisor.hpp)
// names the stage it happened in ("in the STEP reader").
#pragma once

#include <atomic>
#include <cstdint>

namespace demold {

/// The stages of one analysis, in pipeline order.
enum class Stage : int32_t {
  kStart = 0,   ///< command line parsed, nothing read yet
  kRead,        ///< the file's reader (STEP, IGES, BREP) and its transfer
  kHeal,        ///< collecting solids, sewing, ShapeFix
  kCheck,       ///< BRepCheck_Analyzer
  kTessellate,  ///< BRepMesh
  kSample,      ///< face data and samples with exact normals
  kGraph,       ///< face adjacency graph
  kClassify,    ///< BVH, rays, classification (and direction ranking)
  kExact,       ///< the exact path (sweeps, exact lines)
  kFeatures,    ///< feature recognition and release search
  kWrite,       ///< reports, pictures and glTF
};

/// Words for a message: "in the validity check (BRepCheck)", ...; the read
/// stage says "in the file reader" (the supervisor names the format).
inline const char* stage_phrase(Stage stage) {
  switch (stage) {
    case Stage::kStart:
      return "before reading";
    case Stage::kRead:
      return "in the file reader";
    case Stage::kHeal:
      return "while healing (ShapeFix, sewing)";
    case Stage::kCheck:
      return "in the validity check (BRepCheck)";
    case Stage::kTessellate:
      return "while meshing (BRepMesh)";
    case Stage::kSample:
      return "while sampling faces";
    case Stage::kGraph:
      return "while building the face graph";
    case Stage::kClassify:
      return "while classifying";
    case Stage::kExact:
      return "in the exact path";
    case Stage::kFeatures:
      return "in feature recognition";
    case Stage::kWrite:
      return "while writing the outputs";
  }
  return "in an unknown stage";
}

/// Short names: "start", "read", "heal", "check", "tessellate", "sample",
/// "graph", "classify", "exact", "features", "write".
inline const char* stage_key(Stage stage) {
  static const char* const kKeys[] = {
      "start", "read",     "heal",  "check",    "tessellate", "sample",
      "graph", "classify", "exact", "features", "write"};
  const auto i = static_cast<int32_t>(stage);
  return i >= 0 && i <= static_cast<int32_t>(Stage::kWrite) ? kKeys[i] : "?";
}

/// True for the stages that parse and check untrusted input, which
/// `--read-timeout` bounds.
inline bool is_reading_stage(Stage stage) {
  return stage == Stage::kStart || stage == Stage::kRead ||
         stage == Stage::kHeal || stage == Stage::kCheck;
}

/// Where enter_stage publishes: memory shared with the supervisor, or
/// nowhere (null, the default: then enter_stage costs one load).
inline std::atomic<int32_t>*& stage_slot() {
  static std::atomic<int32_t>* slot = nullptr;
  return slot;
}

/// Called by enter_stage after publishing, when set (the supervisor's
/// fault injection for its tests).
using StageHook = void (*)(Stage);
inline StageHook& stage_hook() {
  static StageHook hook = nullptr;
  return hook;
}

/// Marks the start of `stage`. Lock-free.
inline void enter_stage(Stage stage) {
  if (std::atomic<int32_t>* slot = stage_slot())
    slot->store(static_cast<int32_t>(stage), std::memory_order_relaxed);
  if (StageHook hook = stage_hook()) hook(stage);
}

}  // namespace demold
