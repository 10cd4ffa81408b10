// The picture and glTF outputs of the CLI: `demold render` and the
// `--png`/`--gltf` options of `demold analyze`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "demold/analyze.hpp"

namespace demold {

struct RenderOutputs {
  std::string png, gltf;
  std::string mesh_out;  ///< --mesh-out: tagged mesh (.ply, .om)
  std::string views = "iso,+d,-d";
  std::string size = "1440x540";
};

/// Adds --png (or, for `render`, --out), --gltf, --mesh-out, --views and
/// --size.
void add_render_outputs(CLI::App* cmd, RenderOutputs& o, bool render_command);

/// Throws Error(kBadOption) for bad views or sizes (when a picture is asked
/// for) and for output paths that cannot be written: checked before the work.
void check_render_outputs(const RenderOutputs& o, bool render_command);

/// Writes the outputs asked for; throws Error(kBadOption) for bad views or
/// sizes, Error(kWriteFailed) for a file that could not be written.
void write_render_outputs(const AnalysisReport& report, const RenderOutputs& o);

struct RenderCommand {
  CLI::App* cmd = nullptr;
  std::string part, direction;
  RenderOutputs out;
};

/// Registers `demold render` (analysis options shared with `analyze`
/// through `params`).
void add_render_command(CLI::App& app, RenderCommand& c, AnalyzeParams& params);

/// Adds --patch-angle (MeshParams::patch_angle_deg), for mesh inputs.
void add_patch_angle_option(CLI::App* cmd, AnalyzeParams& params);

/// Runs it when parsed: its exit code, or -1 when it was not parsed.
int run_render_command(const RenderCommand& c, const AnalyzeParams& params);

}  // namespace demold
