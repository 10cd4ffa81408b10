// `demold reference`: the independent reference of issue 31 on the command
// line (docs/design/reference.md).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "demold/reference.hpp"

namespace demold {

struct ReferenceCommand {
  CLI::App* cmd = nullptr;
  std::string part, direction, json;
  /// Analysis reports whose verified releases are checked too.
  std::vector<std::string> releases;
  ReferenceParams params;
  std::string trace;  ///< "FACE" or "SOLID:FACE"
  double timeout_s = 0;
  bool quiet = false;
};

/// Registers `demold reference PART -d D [--json FILE|-]
/// [--samples-per-face N] [--releases REPORT.json ...] [--timeout SEC]`.
void add_reference_command(CLI::App& app, ReferenceCommand& c);

/// Runs it (the caller has armed the timeout): exit code 0, or throws
/// demold::Error.
int run_reference_command(const ReferenceCommand& c);

}  // namespace demold
