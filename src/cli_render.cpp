#include "cli_render.hpp"

#include "demold/error.hpp"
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
  cmd->add_option("--size", o.size, "image size WxH in pixels")
      ->capture_default_str();
}

void write_render_outputs(const AnalysisReport& report,
                          const RenderOutputs& o) {
  if (!o.png.empty()) {
    PictureOptions opts;
    opts.views = parse_views(o.views);
    parse_size(o.size, opts.width, opts.height);
    const Image image = render_report(report, opts);
    if (!write_png(image, o.png))
      throw Error(ExitCode::kBadOption, "cannot write PNG to '" + o.png + "'");
  }
  if (!o.gltf.empty()) write_glb(report, o.gltf);
}

void add_render_command(CLI::App& app, RenderCommand& c,
                        AnalyzeParams& params) {
  c.cmd = app.add_subcommand(
      "render",
      "picture of the part coloured by mold element (CPU, no display)");
  c.cmd->add_option("part", c.part, "STEP, IGES or BREP file")->required();
  c.cmd
      ->add_option("-d,--direction", c.direction,
                   "parting direction: x,y,z or +x, -y, z ...")
      ->required();
  add_render_outputs(c.cmd, c.out, true);
  c.cmd
      ->add_option("--deflection", params.load.relative_deflection,
                   "tessellation deflection relative to the part's diagonal")
      ->check(CLI::PositiveNumber);
  c.cmd
      ->add_option("--samples", params.load.samples_per_solid,
                   "interior ray samples per solid, spread by area")
      ->check(CLI::PositiveNumber);
  c.cmd->add_flag("--allow-invalid", params.load.allow_invalid,
                  "analyze solids that fail the validity check");
}

int run_render_command(const RenderCommand& c, const AnalyzeParams& params) {
  if (!c.cmd || !c.cmd->parsed()) return -1;
  // Check the outputs' options before the analysis.
  PictureOptions opts;
  opts.views = parse_views(c.out.views);
  parse_size(c.out.size, opts.width, opts.height);
  const Vec3 d = parse_direction(c.direction);
  const AnalysisReport report = analyze_file(c.part, d, params);
  write_render_outputs(report, c.out);
  if (report.solids.empty())
    throw Error(ExitCode::kInvalidShape, "no solid could be analyzed");
  return 0;
}

}  // namespace demold
