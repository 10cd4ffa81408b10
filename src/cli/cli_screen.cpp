#include "cli_screen.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli_checks.hpp"
#include "demold/error.hpp"
#include "demold/visual.hpp"

namespace demold {

void add_screen_commands(CLI::App& app, ScreenCommands& c) {
  ScreenParams& p = c.params;
  c.screen = app.add_subcommand(
      "screen", "analyze every part of folders or manifests into a database");
  c.screen
      ->add_option("inputs", p.inputs,
                   "folders (searched recursively) or manifest files")
      ->required();
  c.screen
      ->add_option("-d,--direction", p.direction,
                   "default parting direction (x,y,z, +z, ... or auto)")
      ->capture_default_str();
  c.screen->add_option("--mode", p.mode, "analysis mode of every part")
      ->check(CLI::IsMember({"fast", "hybrid", "exact", "compare"}))
      ->capture_default_str();
  c.screen->add_option("-o,--out", p.out, "SQLite results database")
      ->capture_default_str();
  c.screen
      ->add_option("-j,--jobs", p.jobs,
                   "worker processes (default: the core count)")
      ->check(finite_number(0));
  c.screen
      ->add_option("--timeout", p.timeout_s,
                   "seconds per part before its worker is stopped (0: none)")
      ->check(finite_number(0))
      ->capture_default_str();
  c.screen
      ->add_option("--max-memory", p.max_memory_mb,
                   "address-space limit per worker, MB (0: none)")
      ->check(finite_number(0));
  c.screen->add_flag("--force", p.force, "redo parts already in the database");
  c.screen->add_flag("--exec-workers", c.exec_workers)->group("");
  c.screen->add_option(
      "--scratch", c.scratch_text,
      "node-local folder for the working database, published to --out as "
      "snapshots (default under Slurm: $TMPDIR; 'none': write --out "
      "directly)");
  c.screen
      ->add_option("--snapshot-every", p.snapshot_every,
                   "parts between two snapshots of the scratch database")
      ->check(finite_number(1))
      ->capture_default_str();
  c.screen->add_option("--shard", c.shard_text,
                       "I/N: this node's share (default from SLURM_ARRAY_*)");
  c.screen
      ->add_option("--export", p.export_format,
                   "also write the part table as OUT.csv or OUT.jsonl")
      ->check(CLI::IsMember({"csv", "jsonl"}));
  c.screen->add_flag("--thumbnails", p.thumbnails,
                     "store a picture of each part (for report --html)");
  c.screen->add_option("--analyze-arg", p.analyze_args,
                       "extra option for every analyze run (repeatable)");

  c.merge = app.add_subcommand("merge", "combine shard databases");
  c.merge->add_option("out", c.merge_out, "database to write")->required();
  c.merge->add_option("inputs", c.merge_inputs, "shard databases")->required();

  c.report = app.add_subcommand("report", "summarise a results database");
  c.report->add_option("db", c.report_db, "results database")->required();
  c.report->add_option("--html", c.report_html,
                       "also write a browsable HTML report to this folder");
  c.report
      ->add_option("--top", c.report_params.top,
                   "solids in each ranked list and in the list of faces "
                   "where fast and exact differ")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  c.report
      ->add_option("--sort", c.report_params.sort,
                   "order of the ranked solids, largest first")
      ->check(CLI::IsMember({"side_cores", "undercut_share", "time"}))
      ->capture_default_str();
}

namespace {

// --scratch as given, else $TMPDIR inside a Slurm job: its output folder is
// usually on a network filesystem, where SQLite's WAL is unsafe.
std::string scratch_folder(const std::string& option) {
  if (option == "none") return "";
  if (!option.empty()) return option;
  if (!std::getenv("SLURM_JOB_ID")) return "";
  const char* tmpdir = std::getenv("TMPDIR");
  return tmpdir && *tmpdir ? tmpdir : "/tmp";
}

}  // namespace

// One unit per count: files of the catalogue, runs (a file in one mode),
// and warnings and hints on stderr.
void print_screen_summary(std::ostream& out, const ScreenParams& p,
                          const ScreenSummary& s) {
  if (s.total == 0)
    std::cerr << "demold: warning: no STEP, IGES or BREP file in the inputs "
                 "(of this shard)"
              << std::endl;
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.1f", s.wall_s);
  out << "screened " << s.total << (s.total == 1 ? " file" : " files")
      << " (shard " << p.shard.index << "/" << p.shard.count
      << "; runs: " << s.ok << " ok, " << s.failed << " failed, " << s.skipped
      << " already done";
  if (s.taken > 0) out << ", " << s.taken << " taken by another screener";
  if (s.interrupted) out << ", " << s.not_run << " not run (interrupted)";
  out << ") in " << seconds << " s -> " << p.out << std::endl;
  if (s.pictures_added + s.pictures_failed > 0)
    out << "--thumbnails: pictures added for " << s.pictures_added
        << (s.pictures_added == 1 ? " run" : " runs") << " already done"
        << (s.pictures_failed ? ", " + std::to_string(s.pictures_failed) +
                                    " failed (warnings above)"
                              : std::string())
        << std::endl;
  if (!p.export_format.empty() && !s.interrupted)
    out << "exported the part table to " << p.out << "." << p.export_format
        << std::endl;
  if (s.skipped > 0 && s.ok + s.failed + s.pictures_added == 0 && !p.force)
    std::cerr << "demold: hint: every run was already in " << p.out
              << "; --force redoes them" << std::endl;
}

int run_screen_commands(ScreenCommands& c, const std::string& self_exe) {
  if (c.screen->parsed()) {
    ScreenParams& p = c.params;
    p.shard = c.shard_text.empty() ? shard_from_environment()
                                   : parse_shard(c.shard_text);
    p.self_exe = self_exe;
    p.scratch = scratch_folder(c.scratch_text);
    check_output_path(p.out, "results database");
    if (!p.export_format.empty())
      check_output_path(p.out + "." + p.export_format, "export");
    p.progress_tty = isatty(STDERR_FILENO);
    const ScreenSummary s = screen_catalogue(p);
    print_screen_summary(std::cout, p, s);
    return s.interrupted ? 130 : 0;
  }
  if (c.merge->parsed()) {
    const int added = merge_databases(c.merge_out, c.merge_inputs);
    std::cout << "merged " << c.merge_inputs.size() << " databases into "
              << c.merge_out << ": " << added << " part rows added"
              << std::endl;
    return 0;
  }
  if (c.report->parsed()) {
    std::cout << screening_report(c.report_db, c.report_params);
    if (!c.report_html.empty())
      std::cout << "\nHTML report: "
                << write_html_report(c.report_db, c.report_html) << " parts -> "
                << c.report_html << "/index.html" << std::endl;
    return 0;
  }
  return -1;
}

}  // namespace demold
