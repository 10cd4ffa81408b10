#include "cli_reference.hpp"

#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "cli_checks.hpp"
#include "parse_direction.hpp"
#include "demold/analyze.hpp"
#include "demold/error.hpp"

namespace demold {

void add_reference_command(CLI::App& app, ReferenceCommand& c) {
  c.cmd = app.add_subcommand(
      "reference",
      "judge every face by exact lines from dense points of its B-rep (the "
      "independent reference the modes are scored against)");
  c.cmd->add_option("part", c.part, "STEP, IGES or BREP file")->required();
  c.cmd
      ->add_option("-d,--direction", c.direction,
                   "parting direction: x,y,z or +x, -y, z ...")
      ->required();
  c.cmd->add_option("--json", c.json,
                    "write the reference as JSON to FILE ('-' for stdout)");
  c.cmd
      ->add_option("--samples-per-solid", c.params.samples_per_solid,
                   "points spread over each solid by area")
      ->check(finite_number(0))
      ->capture_default_str();
  c.cmd
      ->add_option("--samples-per-face", c.params.samples_per_face,
                   "fewest points aimed at on any face")
      ->check(finite_number(0, std::numeric_limits<double>::infinity(), true))
      ->capture_default_str();
  c.cmd
      ->add_option("--band", c.params.perpendicular_band_deg,
                   "half-width of the perpendicular band, degrees")
      ->check(finite_number(0, 45))
      ->capture_default_str();
  c.cmd->add_option("--releases", c.releases,
                    "analysis report(s) (JSON) whose verified releases are "
                    "checked by lines along them");
  c.cmd
      ->add_option("--timeout", c.timeout_s,
                   "give up after this many seconds (exit code 7)")
      ->check(finite_number(0));
  c.cmd->add_option("--trace", c.trace,
                    "print every line of one face (FACE or SOLID:FACE): its "
                    "point, normal, direction and nearest hit");
  c.cmd->add_flag("-q,--quiet", c.quiet, "print no table");
}

int run_reference_command(const ReferenceCommand& c) {
  const Vec3 d = parse_direction(c.direction);
  ReferenceParams params = c.params;
  if (!c.trace.empty()) {
    const size_t colon = c.trace.find(':');
    try {
      params.trace_solid =
          colon == std::string::npos ? 1 : std::stoi(c.trace.substr(0, colon));
      params.trace_face = std::stoi(
          colon == std::string::npos ? c.trace : c.trace.substr(colon + 1));
    } catch (const std::exception&) {
      throw Error(
          ErrorKind::kBadParameter,
          "--trace: expected FACE or SOLID:FACE, got '" + c.trace + "'");
    }
  }
  std::vector<ReleaseQuery> queries;
  for (const std::string& path : c.releases) {
    std::ifstream in(path);
    if (!in)
      throw Error(ErrorKind::kBadParameter, "cannot read report '" + path + "'");
    std::stringstream text;
    text << in.rdbuf();
    for (ReleaseQuery& q : verified_releases(text.str()))
      queries.push_back(std::move(q));
  }
  const ReferenceResult result = reference_file(c.part, d, queries, params);
  const bool json_to_stdout = c.json == "-";
  if (!c.quiet && !json_to_stdout) print_reference_table(std::cout, result);
  if (!c.json.empty())
    write_text_output(c.json, reference_json(result), "JSON reference");
  check_stdout();
  if (result.solids.empty())
    throw Error(ErrorKind::kInvalidShape, "no solid could be judged");
  return 0;
}

}  // namespace demold
