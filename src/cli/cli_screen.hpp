// The catalogue commands of the CLI: screen, merge, report.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "demold/screen.hpp"

namespace demold {

struct ScreenCommands {
  CLI::App* screen = nullptr;
  CLI::App* merge = nullptr;
  CLI::App* report = nullptr;
  ScreenParams params;
  std::string shard_text;
  std::string scratch_text;  ///< --scratch DIR|none
  std::string merge_out;
  std::vector<std::string> merge_inputs;
  std::string report_db;
  std::string report_html;  ///< --html DIR
  ReportParams report_params;
  /// --exec-workers (hidden): every worker execs the executable, as before
  /// ScreenParams::run_worker, for measuring what the fork saves.
  bool exec_workers = false;
};

/// Registers the subcommands on `app`; `c` must outlive parsing.
void add_screen_commands(CLI::App& app, ScreenCommands& c);

/// Runs whichever of them was parsed: its exit code, or -1 if none was.
int run_screen_commands(ScreenCommands& c, const std::string& self_exe);

}  // namespace demold
