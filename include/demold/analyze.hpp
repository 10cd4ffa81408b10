// demold's top-level API: analyze one file along one parting direction.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "demold/accessibility.hpp"
#include "demold/auto_direction.hpp"
#include "demold/brep.hpp"
#include "demold/draft.hpp"
#include "demold/features.hpp"
#include "demold/hybrid.hpp"
#include "demold/mesh.hpp"
#include "demold/mode.hpp"
#include "demold/parting_line.hpp"
#include "demold/rays.hpp"
#include "demold/summary.hpp"

namespace demold {

struct AnalyzeParams {
  LoadParams load;
  /// How a mesh input (.stl, .obj, .ply, .off) becomes faces.
  MeshParams mesh;
  SceneParams scene;
  AccessParams access;
  /// Fast (rays only), exact (the exact path on every face) or hybrid (the
  /// exact path on the faces the rays mark ambiguous). The library
  /// defaults to fast (tests, benchmarks and batch screening rely on its
  /// speed); the `demold analyze` command line defaults to hybrid (fast for
  /// a mesh). A mesh has no B-rep for the exact path: fast only.
  Mode mode = Mode::kFast;
  ExactParams exact;
  /// The exact worker's hard budgets (--exact-in-process: no worker).
  WorkerParams exact_worker;
  /// Ignore the direction given to analyze_file and choose one
  /// (`--direction auto`, auto_direction.hpp).
  bool auto_direction = false;
  /// Mold feature recognition after the classification (features.hpp).
  bool recognize_features = true;
  FeatureParams features;
  /// Draft per face (`--min-draft`, draft.hpp).
  DraftParams draft;
  /// The parting line (parting_line.hpp).
  PartingParams parting;
};

/// Wall-clock milliseconds of each stage, summed over solids.
struct StageTimings {
  double read = 0, heal = 0, tessellate = 0, sample = 0, graph = 0;
  double direction = 0;  ///< ranking the candidates of --direction auto
  double bvh = 0, rays = 0, classify = 0, exact = 0;
  /// The summary, draft, parting line and feature recognition (release
  /// search and verification included).
  double features = 0;
  /// A file: from the start of analyze_file to its end. A solid: the sum of
  /// its own stages (bvh to features; reading is the file's).
  double total = 0;
  /// Before the analysis, outside `total`: from the start of the process
  /// (loading the libraries, parsing the command line, forking the
  /// supervised child) to analyze_file's start; set by the CLI, 0 elsewhere
  /// and per solid. Resolution: the kernel's clock tick (usually 10 ms).
  double startup = 0;
};

struct SolidReport {
  PartData part;
  AccessResult access;
  SolidSummary summary;
  /// Mold features (empty when AnalyzeParams::recognize_features is off).
  FeatureResult features;
  DraftResult draft;         ///< the draft of every face (draft.hpp)
  PartingLine parting_line;  ///< parting_line.hpp
  StageTimings timings;      ///< this solid's bvh, rays, classify, exact
  ExactStats exact;          ///< what the exact path did (hybrid, exact modes)
};

/// The one count of side cores a solid needs, printed and stored
/// everywhere: its side-core features when features were recognized, else
/// its connected groups of side-core faces (SolidSummary::side_core_groups).
int side_core_count(const SolidReport& solid);

struct AnalysisReport {
  std::string input;
  std::string format;
  Vec3 direction;
  Mode mode = Mode::kFast;
  AnalyzeParams params;
  std::vector<SolidReport> solids;
  std::vector<SolidError> solid_errors;
  std::vector<std::string> warnings;
  StageTimings timings;
  AutoDirection auto_direction;  ///< the ranking, when chosen automatically
};

/// Reads `path` (a B-rep file through load_part, a mesh through load_mesh)
/// and classifies every face of every solid along `direction` (unit).
/// Throws demold::Error for bad input; Error(kBadOption) for a mesh in a
/// mode other than fast.
AnalysisReport analyze_file(const std::string& path, const Vec3& direction,
                            const AnalyzeParams& params = {});

/// Classifies an already prepared solid (tests, datasets, benchmarks).
SolidReport analyze_solid(PartData part, const Vec3& direction,
                          const AnalyzeParams& params = {});

/// The JSON report ("demold.report/1", README "JSON report").
std::string report_json(const AnalysisReport& report, int indent = 2);
/// The report's warnings, one "demold: warning: ..." line each (stderr: a
/// table or JSON on stdout stays clean).
void print_report_warnings(std::ostream& err, const AnalysisReport& report);
/// The readable table and summary printed by `demold analyze`.
void print_report_table(std::ostream& out, const AnalysisReport& report);

}  // namespace demold
