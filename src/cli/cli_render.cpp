#include "cli_render.hpp"

#include <limits>

#include "cli_checks.hpp"
#include "parse_direction.hpp"
#include "demold/error.hpp"
#include "demold/stage.hpp"
#include "demold/visual.hpp"

namespace demold {

void add_render_outputs(CLI::App* cmd, RenderOutputs& o, bool render_command) {
  if (render_command)
    cmd->add_option("-o,--out", o.png, "PNG file to write")->required();
  else
    cmd->add_option("--png", o.png,
                    "also render the classified part to this PNG file");
  cmd->add_option("--gltf", o.gltf,
                  "write the tessellation with per-face classes as binary "
                  "glTF (.glb)");
  cmd->add_option(
         "--views", o.views,
         "views side by side: iso, iso-, +d, -d (comma separated); draft "
         "colours them by draft class")
      ->capture_default_str();
  cmd->add_option("--mesh-out", o.mesh_out,
                  "write the tessellation (a mesh input: its patches) as .ply "
                  "or .om with face properties face_id, element, access, "
                  "orientation, feature_id");
  cmd->add_option("--size", o.size, "image size WxH in pixels")
      ->capture_default_str();
}

void check_render_outputs(const RenderOutputs& o, bool render_command) {
  if (!o.png.empty() || render_command) {
    PictureOptions opts;
    opts.views = parse_views(o.views);
    parse_size(o.size, opts.width, opts.height);
  }
  check_output_path(o.png, "PNG picture");
  check_output_path(o.gltf, "glTF model");
  check_output_path(o.mesh_out, "tagged mesh");
}

void write_render_outputs(const AnalysisReport& report,
                          const RenderOutputs& o) {
  if (!o.png.empty()) {
    PictureOptions opts;
    opts.views = parse_views(o.views);
    parse_size(o.size, opts.width, opts.height);
    const Image image = render_report(report, opts);
    if (!write_png(image, o.png))
      throw Error(ErrorKind::kWriteFailed,
                  "cannot write PNG to '" + o.png + "'");
  }
  if (!o.gltf.empty()) write_glb(report, o.gltf);
  if (!o.mesh_out.empty()) write_mesh_out(report, o.mesh_out);
}

void add_render_command(CLI::App& app, RenderCommand& c,
                        AnalyzeParams& params) {
  c.cmd = app.add_subcommand(
      "render",
      "picture of the part coloured by mold element (CPU, no display)");
  c.cmd
      ->add_option("part", c.part,
                   "STEP, IGES or BREP file, or a mesh (STL, OBJ, PLY, OFF: "
                   "fast mode)")
      ->required();
  c.cmd
      ->add_option("-d,--direction", c.direction,
                   "parting direction: x,y,z or +x, -y, z ...")
      ->required();
  add_render_outputs(c.cmd, c.out, true);
  c.cmd
      ->add_option("--deflection", params.load.relative_deflection,
                   "tessellation deflection relative to the part's diagonal")
      ->check(finite_number(0, std::numeric_limits<double>::infinity(), true));
  c.cmd
      ->add_option("--samples", params.load.samples_per_solid,
                   "interior ray samples per solid, spread by area")
      ->check(finite_number(0, std::numeric_limits<double>::infinity(), true));
  c.cmd->add_flag("--allow-invalid", params.load.allow_invalid,
                  "analyze solids that fail the validity check");
  add_patch_angle_option(c.cmd, params);
}

void add_patch_angle_option(CLI::App* cmd, AnalyzeParams& params) {
  cmd->add_option("--patch-angle", params.mesh.patch_angle_deg,
                  "mesh inputs: neighbouring triangles within this dihedral "
                  "angle (degrees) lie in one face")
      ->check(finite_number(0, 90))
      ->capture_default_str();
}

int run_render_command(const RenderCommand& c, const AnalyzeParams& params) {
  if (!c.cmd || !c.cmd->parsed()) return -1;
  const Vec3 d = parse_direction(c.direction);
  AnalyzeParams run = params;
  if (is_mesh_path(c.part)) run.mode = Mode::kFast;  // the only mode for a mesh
  const AnalysisReport report = analyze_file(c.part, d, run);
  enter_stage(Stage::kWrite);
  write_render_outputs(report, c.out);
  if (report.solids.empty())
    throw Error(ErrorKind::kInvalidShape, "no solid could be analyzed");
  return 0;
}

}  // namespace demold
