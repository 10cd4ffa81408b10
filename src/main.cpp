// The demold command line.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <new>
#include <thread>

#include "address_space.hpp"
#include "cli_reference.hpp"
#include "cli_render.hpp"
#include "cli_screen.hpp"
#include "demold/analyze.hpp"
#include "demold/compare.hpp"
#include "demold/error.hpp"
#include "heap_pages.hpp"

namespace {

using demold::Error;
using demold::ExitCode;

int fail(ExitCode code, const std::string& message) {
  std::cerr << "demold: error: " << demold::exit_code_name(code) << ": "
            << message << std::endl;
  return static_cast<int>(code);
}

// Ends the process with kTimeout when the budget runs out. OCCT readers and
// meshers cannot be interrupted from outside, so a clean exit is the only
// reliable stop; batch runs use worker processes for the same reason.
class Watchdog {
 public:
  explicit Watchdog(double seconds) {
    if (seconds <= 0) return;
    thread_ = std::thread([this, seconds] {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!cv_.wait_for(lock, std::chrono::duration<double>(seconds),
                        [this] { return done_; })) {
        std::fprintf(stderr,
                     "demold: error: timeout: analysis exceeded %.3g s\n",
                     seconds);
        std::fflush(stderr);
        std::_Exit(static_cast<int>(ExitCode::kTimeout));
      }
    });
  }
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "demold: which faces of a part the core and cavity of a two-piece mold "
      "can form along a parting direction, and which need side cores."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "demold 0.1.0");

  demold::AnalyzeParams params;
  std::string part_path, direction_text, json_path;
  double timeout_s = 0, max_memory_mb = 0;
  bool quiet = false, no_heal = false;
  CLI::App* analyze =
      app.add_subcommand("analyze", "classify every face of a part along ±d");
  analyze->add_option("part", part_path, "STEP, IGES or BREP file")->required();
  analyze
      ->add_option("-d,--direction", direction_text,
                   "parting direction: x,y,z or +x, -y, z ..., or auto (the "
                   "candidate with the fewest side cores, then the least "
                   "undercut area)")
      ->required();
  analyze->add_option("--json", json_path,
                      "write the JSON report to FILE ('-' for stdout)");
  analyze
      ->add_option("--deflection", params.load.relative_deflection,
                   "tessellation deflection relative to the part's diagonal")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  analyze
      ->add_option("--samples", params.load.samples_per_solid,
                   "interior ray samples per solid, spread by area")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  analyze
      ->add_option("--band", params.access.perpendicular_band_deg,
                   "half-width of the perpendicular band, degrees")
      ->check(CLI::Range(0.0, 45.0))
      ->capture_default_str();
  analyze->add_flag("--allow-invalid", params.load.allow_invalid,
                    "analyze solids that fail the validity check");
  analyze->add_flag("--no-heal", no_heal, "skip ShapeFix healing");
  // Limits of one run, shared by compare.
  auto add_limit_options = [&timeout_s, &max_memory_mb](CLI::App* cmd) {
    cmd->add_option("--timeout", timeout_s,
                    "give up after this many seconds (exit code 7)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--max-memory", max_memory_mb,
                    "cap the address space at this many MB (exit code 8 when "
                    "it runs out)")
        ->check(CLI::NonNegativeNumber);
  };
  add_limit_options(analyze);
  analyze->add_flag("-q,--quiet", quiet, "print no table");
  bool no_features = false;
  analyze->add_flag("--no-features", no_features,
                    "classify faces only, without mold feature recognition");
  // The exact path (issue 3): modes and time budgets, shared by compare.
  auto add_exact_options = [&params](CLI::App* cmd) {
    cmd->add_option("--exact-timeout", params.exact.face_timeout_s,
                    "time budget of one face's exact check, seconds (0: "
                    "none); a face that runs out keeps the rays' result")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--exact-part-timeout", params.exact.part_timeout_s,
                    "time budget of all exact checks of one solid, seconds")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_flag_callback(
        "--exact-in-process", [&params] { params.exact.isolate = false; },
        "run the exact checks in this process (for a debugger): budgets are "
        "then only polled by OCCT, which can overrun them");
    cmd->add_flag_callback(
        "--no-lines", [&params] { params.exact.confirm_by_lines = false; },
        "hybrid: send every ambiguous face to the sweeps, also those whose "
        "doubtful samples exact lines would confirm");
  };
  params.mode = "hybrid";  // the command line's default (issue 3)
  analyze
      ->add_option("--mode", params.mode,
                   "fast (rays), exact (OCCT sweeps and booleans on every "
                   "face) or hybrid (exact on the faces rays mark ambiguous)")
      ->check(CLI::IsMember({"fast", "exact", "hybrid"}))
      ->capture_default_str();
  add_exact_options(analyze);

  std::string compare_path, compare_direction, compare_json;
  bool compare_quiet = false;
  demold::NaiveBaseline compare_naive;
  CLI::App* compare = app.add_subcommand(
      "compare", "fast, hybrid and exact on every face, and where they differ");
  compare->add_option("part", compare_path, "STEP, IGES or BREP file")
      ->required();
  compare
      ->add_option("-d,--direction", compare_direction,
                   "parting direction: x,y,z or +x, -y, z ...")
      ->required();
  compare->add_option("--json", compare_json,
                      "write the comparison as JSON to FILE ('-' for stdout)");
  compare
      ->add_option("--deflection", params.load.relative_deflection,
                   "tessellation deflection relative to the part's diagonal")
      ->check(CLI::PositiveNumber);
  compare
      ->add_option("--samples", params.load.samples_per_solid,
                   "interior ray samples per solid, spread by area")
      ->check(CLI::PositiveNumber);
  compare->add_flag("--allow-invalid", params.load.allow_invalid,
                    "analyze solids that fail the validity check");
  add_limit_options(compare);
  compare->add_flag("-q,--quiet", compare_quiet, "print no table");
  // Benchmark only: also time the naive per-face prism-and-boolean, on
  // every face or on an even sample of them, under the exact run's budgets
  // or its own (NaiveBaseline).
  compare->add_flag("--exact-naive", compare_naive.run)->group("");
  compare->add_option("--naive-sample", compare_naive.sample)
      ->check(CLI::NonNegativeNumber)
      ->group("");
  compare->add_option("--naive-timeout", compare_naive.face_timeout_s)
      ->check(CLI::NonNegativeNumber)
      ->group("");
  compare->add_option("--naive-part-timeout", compare_naive.part_timeout_s)
      ->check(CLI::NonNegativeNumber)
      ->group("");
  add_exact_options(compare);
  demold::HybridBudgets hybrid_budgets;
  compare
      ->add_option("--hybrid-timeout", hybrid_budgets.face_timeout_s,
                   "the hybrid run's budget of one face's exact check, "
                   "seconds (default: --exact-timeout's)")
      ->check(CLI::NonNegativeNumber);
  compare
      ->add_option("--hybrid-part-timeout", hybrid_budgets.part_timeout_s,
                   "the hybrid run's budget of one solid's exact checks, "
                   "seconds (default: --exact-part-timeout's)")
      ->check(CLI::NonNegativeNumber);

  demold::ScreenCommands catalogue_commands;
  demold::add_screen_commands(app, catalogue_commands);
  // Pictures and glTF (issue 6): `render`, and analyze --png/--gltf.
  demold::RenderOutputs analyze_outputs;
  demold::add_render_outputs(analyze, analyze_outputs, false);
  demold::RenderCommand render_command;
  demold::add_render_command(app, render_command, params);
  demold::ReferenceCommand reference_command;
  demold::add_reference_command(app, reference_command);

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
  params.load.heal = !no_heal;
  params.recognize_features = !no_features;
  demold::cap_address_space(max_memory_mb);
  // After the cap, which sizes the reservation; before any part is read.
  demold::back_heap_with_huge_pages();

  try {
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    const std::string self_exe = n > 0 ? std::string(self, n) : argv[0];
    const int code = demold::run_screen_commands(catalogue_commands, self_exe);
    if (code >= 0) return code;
    const int rendered = demold::run_render_command(render_command, params);
    if (rendered >= 0) return rendered;
  } catch (const Error& e) {
    return fail(e.code(), e.what());
  } catch (const std::bad_alloc&) {
    return fail(ExitCode::kOutOfMemory, "out of memory");
  } catch (const std::exception& e) {
    return fail(ExitCode::kInternal, e.what());
  }

  if (*reference_command.cmd) {
    try {
      Watchdog watchdog(reference_command.timeout_s);
      return demold::run_reference_command(reference_command);
    } catch (const Error& e) {
      return fail(e.code(), e.what());
    } catch (const std::bad_alloc&) {
      return fail(ExitCode::kOutOfMemory, "out of memory");
    } catch (const std::exception& e) {
      return fail(ExitCode::kInternal, e.what());
    }
  }

  if (*compare) {
    try {
      Watchdog watchdog(timeout_s);
      const demold::Vec3 d = demold::parse_direction(compare_direction);
      const demold::CompareReport report = demold::compare_file(
          compare_path, d, params, compare_naive, hybrid_budgets);
      const bool json_to_stdout = compare_json == "-";
      if (!compare_quiet && !json_to_stdout)
        demold::print_compare(std::cout, report);
      if (!compare_json.empty()) {
        const std::string text = demold::compare_json(report);
        if (json_to_stdout) {
          std::cout << text << std::endl;
        } else {
          std::ofstream out(compare_json);
          out << text << "\n";
          if (!out)
            return fail(ExitCode::kBadOption,
                        "cannot write JSON to '" + compare_json + "'");
        }
      }
      return 0;
    } catch (const Error& e) {
      return fail(e.code(), e.what());
    } catch (const std::bad_alloc&) {
      return fail(ExitCode::kOutOfMemory, "out of memory");
    } catch (const std::exception& e) {
      return fail(ExitCode::kInternal, e.what());
    }
  }

  try {
    Watchdog watchdog(timeout_s);
    // "auto": analyze_file ranks candidate directions after loading.
    params.auto_direction = direction_text == "auto";
    const demold::Vec3 d = params.auto_direction
                               ? demold::Vec3{0, 0, 1}
                               : demold::parse_direction(direction_text);
    // Testing aid: the screening tests need workers that are still busy
    // when they kill them or the screener.
    if (const char* delay = std::getenv("DEMOLD_TEST_DELAY_S"))
      std::this_thread::sleep_for(
          std::chrono::duration<double>(std::atof(delay)));
    const demold::AnalysisReport report =
        demold::analyze_file(part_path, d, params);
    const bool json_to_stdout = json_path == "-";
    if (!quiet && !json_to_stdout)
      demold::print_report_table(std::cout, report);
    if (!json_path.empty()) {
      const std::string text = demold::report_json(report);
      if (json_to_stdout) {
        std::cout << text << std::endl;
      } else {
        std::ofstream out(json_path);
        out << text << "\n";
        if (!out)
          return fail(ExitCode::kBadOption,
                      "cannot write JSON report to '" + json_path + "'");
      }
    }
    demold::write_render_outputs(report, analyze_outputs);
    if (report.solids.empty())
      return fail(ExitCode::kInvalidShape, "no solid could be analyzed");
    return 0;
  } catch (const Error& e) {
    return fail(e.code(), e.what());
  } catch (const std::bad_alloc&) {
    return fail(ExitCode::kOutOfMemory, "out of memory");
  } catch (const std::exception& e) {
    return fail(ExitCode::kInternal, e.what());
  }
}
