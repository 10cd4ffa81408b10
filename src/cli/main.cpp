// The demold command line.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <new>
#include <thread>

#include "cli_checks.hpp"
#include "cli_reference.hpp"
#include "cli_render.hpp"
#include "cli_screen.hpp"
#include "demold/analyze.hpp"
#include "demold/compare.hpp"
#include "demold/error.hpp"
#include "exit_codes.hpp"
#include "demold/stage.hpp"
#include "parse_direction.hpp"
#include "stopwatch.hpp"
#include "supervisor.hpp"

namespace {

using demold::Error;
using demold::ExitCode;

int fail(ExitCode code, const std::string& message) {
  std::cerr << "demold: error: " << demold::exit_code_name(code) << ": "
            << message << std::endl;
  return static_cast<int>(code);
}

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// Limits of one run, shared by analyze and compare.
struct RunLimits {
  double timeout_s = 0, max_memory_mb = 0;
  double read_timeout_s = demold::SupervisorParams{}.read_timeout_s;
};

void add_limit_options(CLI::App* cmd, RunLimits& limits) {
  cmd->add_option("--read-timeout", limits.read_timeout_s,
                  "give up reading, healing and checking the file after "
                  "this many seconds (exit code 7; 0: no limit)")
      ->check(demold::finite_number(0))
      ->capture_default_str();
  cmd->add_option("--timeout", limits.timeout_s,
                  "give up after this many seconds (exit code 7)")
      ->check(demold::finite_number(0));
  cmd->add_option("--max-memory", limits.max_memory_mb,
                  "cap the address space at this many MB (exit code 8 when "
                  "it runs out)")
      ->check(demold::finite_number(0));
}

// The exact path (issue 3): modes and time budgets, shared by compare.
void add_exact_options(CLI::App* cmd, demold::AnalyzeParams& params) {
  cmd->add_option("--exact-timeout", params.exact.face_timeout_s,
                  "time budget of one face's exact check, seconds (0: "
                  "none); a face that runs out keeps the rays' result")
      ->check(demold::finite_number(0))
      ->capture_default_str();
  cmd->add_option("--exact-part-timeout", params.exact.part_timeout_s,
                  "time budget of all exact checks of one solid, seconds")
      ->check(demold::finite_number(0))
      ->capture_default_str();
  cmd->add_flag_callback(
      "--exact-in-process", [&params] { params.exact_worker.isolate = false; },
      "run the exact checks in this process (for a debugger): budgets are "
      "then only polled by OCCT, which can overrun them");
  cmd->add_flag_callback(
      "--no-lines", [&params] { params.exact.confirm_by_lines = false; },
      "hybrid: send every ambiguous face to the sweeps, also those whose "
      "doubtful samples exact lines would confirm");
}

// `demold analyze`'s options (the render outputs are added later, after the
// other subcommands, as before).
struct AnalyzeCommand {
  CLI::App* cmd = nullptr;
  std::string part_path, direction_text, json_path;
  std::string mode = "hybrid";  // the command line's default (issue 3)
  bool quiet = false, no_heal = false, no_features = false;
  CLI::Option* mode_option = nullptr;
  demold::RenderOutputs outputs;
};

void add_analyze_command(CLI::App& app, AnalyzeCommand& a,
                         demold::AnalyzeParams& params, RunLimits& limits) {
  a.cmd =
      app.add_subcommand("analyze", "classify every face of a part along ±d");
  CLI::App* analyze = a.cmd;
  analyze
      ->add_option("part", a.part_path,
                   "STEP, IGES or BREP file, or a mesh: STL, OBJ, PLY or OFF "
                   "(fast mode only)")
      ->required();
  analyze
      ->add_option("-d,--direction", a.direction_text,
                   "parting direction: x,y,z or +x, -y, z ..., or auto (the "
                   "candidate with the fewest side cores, then the least "
                   "undercut area)")
      ->required();
  analyze->add_option("--json", a.json_path,
                      "write the JSON report to FILE ('-' for stdout)");
  analyze
      ->add_option("--deflection", params.load.relative_deflection,
                   "tessellation deflection relative to the part's diagonal")
      ->check(demold::finite_number(0, kNoLimit, true))
      ->capture_default_str();
  analyze
      ->add_option("--samples", params.load.samples_per_solid,
                   "interior ray samples per solid, spread by area")
      ->check(demold::finite_number(0, kNoLimit, true))
      ->capture_default_str();
  analyze
      ->add_option("--band", params.access.perpendicular_band_deg,
                   "half-width of the perpendicular band, degrees")
      ->check(demold::finite_number(0, 45))
      ->capture_default_str();
  analyze
      ->add_option("--min-draft", params.draft.min_draft_deg,
                   "least draft a face needs against the half that forms it, "
                   "degrees (below it: requires_draft)")
      ->check(CLI::Range(0.0, 89.0))
      ->capture_default_str();
  analyze
      ->add_option("--bump-off", params.features.bump_off_mm,
                   "an undercut whose side core travels at most this far, mm, "
                   "is stripped off (side action bump_off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  analyze->add_flag("--allow-invalid", params.load.allow_invalid,
                    "analyze solids that fail the validity check");
  analyze->add_flag("--no-heal", a.no_heal, "skip ShapeFix healing");
  add_limit_options(analyze, limits);
  analyze->add_flag("-q,--quiet", a.quiet, "print no table");
  analyze->add_flag("--no-features", a.no_features,
                    "classify faces only, without mold feature recognition");
  a.mode_option =
      analyze
          ->add_option("--mode", a.mode,
                       "fast (rays), exact (OCCT sweeps and booleans on every "
                       "face) or hybrid (exact on the faces rays mark "
                       "ambiguous); a mesh has no B-rep: fast, its default, "
                       "is its only mode")
          ->check(CLI::IsMember({"fast", "exact", "hybrid"}))
          ->capture_default_str();
  demold::add_patch_angle_option(analyze, params);
  add_exact_options(analyze, params);
}

// `demold compare`'s options.
struct CompareCommand {
  CLI::App* cmd = nullptr;
  std::string path, direction, json;
  bool quiet = false;
  demold::NaiveBaseline naive;
  demold::HybridBudgets hybrid_budgets;
};

void add_compare_command(CLI::App& app, CompareCommand& c,
                         demold::AnalyzeParams& params, RunLimits& limits) {
  c.cmd = app.add_subcommand(
      "compare", "fast, hybrid and exact on every face, and where they differ");
  CLI::App* compare = c.cmd;
  compare
      ->add_option("part", c.path,
                   "STEP, IGES or BREP file (not a mesh: it has no exact path)")
      ->required();
  compare
      ->add_option("-d,--direction", c.direction,
                   "parting direction: x,y,z or +x, -y, z ...")
      ->required();
  compare->add_option("--json", c.json,
                      "write the comparison as JSON to FILE ('-' for stdout)");
  compare
      ->add_option("--deflection", params.load.relative_deflection,
                   "tessellation deflection relative to the part's diagonal")
      ->check(demold::finite_number(0, kNoLimit, true));
  compare
      ->add_option("--samples", params.load.samples_per_solid,
                   "interior ray samples per solid, spread by area")
      ->check(demold::finite_number(0, kNoLimit, true));
  compare->add_flag("--allow-invalid", params.load.allow_invalid,
                    "analyze solids that fail the validity check");
  add_limit_options(compare, limits);
  compare->add_flag("-q,--quiet", c.quiet, "print no table");
  // Benchmark only: also time the naive per-face prism-and-boolean, on
  // every face or on an even sample of them, under the exact run's budgets
  // or its own (NaiveBaseline).
  compare->add_flag("--exact-naive", c.naive.run)->group("");
  compare->add_option("--naive-sample", c.naive.sample)
      ->check(demold::finite_number(0))
      ->group("");
  compare->add_option("--naive-timeout", c.naive.face_timeout_s)
      ->check(demold::finite_number(0))
      ->group("");
  compare->add_option("--naive-part-timeout", c.naive.part_timeout_s)
      ->check(demold::finite_number(0))
      ->group("");
  add_exact_options(compare, params);
  compare
      ->add_option("--hybrid-timeout", c.hybrid_budgets.face_timeout_s,
                   "the hybrid run's budget of one face's exact check, "
                   "seconds (default: --exact-timeout's)")
      ->check(demold::finite_number(0));
  compare
      ->add_option("--hybrid-part-timeout", c.hybrid_budgets.part_timeout_s,
                   "the hybrid run's budget of one solid's exact checks, "
                   "seconds (default: --exact-part-timeout's)")
      ->check(demold::finite_number(0));
}

// Runs `body`, turning what it throws into an error line and exit code.
int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    return fail(demold::exit_code_of(e.kind()), e.what());
  } catch (const std::bad_alloc&) {
    return fail(ExitCode::kOutOfMemory, "out of memory");
  } catch (const std::exception& e) {
    return fail(ExitCode::kInternal, e.what());
  }
}

int run_compare(const CompareCommand& c, const demold::AnalyzeParams& params) {
  const demold::Vec3 d = demold::parse_direction(c.direction);
  const demold::CompareReport report =
      demold::compare_file(c.path, d, params, c.naive, c.hybrid_budgets);
  demold::enter_stage(demold::Stage::kWrite);
  const bool json_to_stdout = c.json == "-";
  if (!c.quiet && !json_to_stdout) demold::print_compare(std::cout, report);
  if (!c.json.empty())
    demold::write_text_output(c.json, demold::compare_json(report),
                              "JSON comparison");
  demold::check_stdout();
  return 0;
}

/// @param process_start when this process started (timings_ms.startup runs
/// from it to the analysis).
int run_analyze(const AnalyzeCommand& a, demold::AnalyzeParams& params,
                std::chrono::steady_clock::time_point process_start) {
  // "auto": analyze_file ranks candidate directions after loading.
  params.auto_direction = a.direction_text == "auto";
  const demold::Vec3 d = params.auto_direction
                             ? demold::Vec3{0, 0, 1}
                             : demold::parse_direction(a.direction_text);
  // Testing aid: the screening tests need workers that are still busy
  // when they kill them or the screener.
  if (const char* delay = std::getenv("DEMOLD_TEST_DELAY_S"))
    std::this_thread::sleep_for(
        std::chrono::duration<double>(std::atof(delay)));
  const double startup_ms = demold::ms_since(process_start);
  // Never freed: the process ends after writing it, and freeing the B-rep
  // solids and meshes it holds is work nobody waits for.
  demold::AnalysisReport& report =
      *new demold::AnalysisReport(demold::analyze_file(a.part_path, d, params));
  report.timings.startup = startup_ms;
  demold::enter_stage(demold::Stage::kWrite);
  const bool json_to_stdout = a.json_path == "-";
  demold::print_report_warnings(std::cerr, report);
  if (!a.quiet && !json_to_stdout)
    demold::print_report_table(std::cout, report);
  if (!a.json_path.empty())
    demold::write_text_output(a.json_path, demold::report_json(report),
                              "JSON report");
  demold::write_render_outputs(report, a.outputs);
  demold::check_stdout();
  if (report.solids.empty())
    return fail(ExitCode::kInvalidShape, "no solid could be analyzed");
  return 0;
}

}  // namespace

// The whole command line; a screener's forked workers run it too
// (ScreenParams::run_worker).
int run_cli(int argc, char** argv) {
  const auto process_start =
      std::chrono::steady_clock::now() -
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double, std::milli>(
              demold::ms_since_process_start()));
  CLI::App app{
      "demold: which faces of a part the core and cavity of a two-piece mold "
      "can form along a parting direction, and which need side cores."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "demold 0.1.0");

  demold::AnalyzeParams params;
  RunLimits limits;
  AnalyzeCommand analyze;
  add_analyze_command(app, analyze, params, limits);
  CompareCommand compare;
  add_compare_command(app, compare, params, limits);
  demold::ScreenCommands catalogue_commands;
  demold::add_screen_commands(app, catalogue_commands);
  // Pictures and glTF (issue 6): `render`, and analyze --png/--gltf.
  demold::add_render_outputs(analyze.cmd, analyze.outputs, false);
  demold::RenderCommand render_command;
  demold::add_render_command(app, render_command, params);
  demold::ReferenceCommand reference_command;
  demold::add_reference_command(app, reference_command);

  const std::string unknown = demold::unknown_word(app, argc, argv);
  if (!unknown.empty()) return fail(ExitCode::kBadOption, unknown);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(ExitCode::kBadOption, e.what());
  }
  params.load.heal = !analyze.no_heal;
  // A mesh has fast mode only: without --mode it is what the user expects.
  if (*analyze.cmd && analyze.mode_option->count() == 0 &&
      demold::is_mesh_path(analyze.part_path))
    analyze.mode = "fast";
  params.mode = demold::parse_mode(analyze.mode);  // CLI11 checked the name
  params.recognize_features = !analyze.no_features;

  // Commands that read no part: screen (its workers are analyze runs),
  // merge, report.
  if (!catalogue_commands.exec_workers)
    catalogue_commands.params.run_worker = [](std::vector<std::string> args) {
      std::vector<char*> worker_argv;
      for (std::string& a : args) worker_argv.push_back(a.data());
      worker_argv.push_back(nullptr);
      return run_cli(static_cast<int>(args.size()), worker_argv.data());
    };
  {
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    const std::string self_exe = n > 0 ? std::string(self, n) : argv[0];
    const int code = guarded([&] {
      return demold::run_screen_commands(catalogue_commands, self_exe);
    });
    if (code >= 0) return code;
  }

  // Commands that read a part run in a supervised child (supervisor.hpp):
  // no input file can kill this process. Their outputs are checked first.
  demold::SupervisorParams supervision;
  supervision.read_timeout_s = limits.read_timeout_s;
  supervision.timeout_s = limits.timeout_s;
  supervision.max_memory_mb = limits.max_memory_mb;
  supervision.in_process = std::getenv("DEMOLD_UNSUPERVISED") != nullptr;
  // Checks the outputs here, before any work, then runs `body` supervised.
  const auto supervised = [&](const std::string& input,
                              const std::function<void()>& check_outputs,
                              const std::function<int()>& body) {
    const int checked = guarded([&] {
      check_outputs();
      return 0;
    });
    if (checked != 0) return checked;
    supervision.input = input;
    supervision.reader = demold::reader_name(input);
    return demold::run_supervised(supervision, [&] { return guarded(body); });
  };

  if (*reference_command.cmd) {
    supervision.timeout_s = reference_command.timeout_s;
    return supervised(
        reference_command.part,
        [&] {
          demold::check_output_path(reference_command.json, "JSON reference");
        },
        [&] { return demold::run_reference_command(reference_command); });
  }
  if (render_command.cmd->parsed())
    return supervised(
        render_command.part,
        [&] { demold::check_render_outputs(render_command.out, true); },
        [&] { return demold::run_render_command(render_command, params); });
  if (*compare.cmd)
    return supervised(
        compare.path,
        [&] { demold::check_output_path(compare.json, "JSON comparison"); },
        [&] { return run_compare(compare, params); });
  return supervised(
      analyze.part_path,
      [&] {
        demold::check_output_path(analyze.json_path, "JSON report");
        demold::check_render_outputs(analyze.outputs, false);
      },
      [&] { return run_analyze(analyze, params, process_start); });
}

int main(int argc, char** argv) { return run_cli(argc, argv); }
