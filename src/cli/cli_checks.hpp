// Checks of the command line that the CLI makes before any work: numbers
// that must be finite and in range, and output paths that must be writable.
// Tests: tests/cli/test_cli.cpp (CliOptions.*, CliOutputs.*).
#pragma once

#include <CLI/CLI.hpp>
#include <limits>
#include <string>

namespace demold {

/// A number that is finite and within [lo, hi] (lo excluded when
/// `lo_open`): NaN, inf and out-of-range values are refused with a message
/// such as "must be a number > 0, not 'nan'". hi = infinity: no upper bound.
CLI::Validator finite_number(
    double lo, double hi = std::numeric_limits<double>::infinity(),
    bool lo_open = false);

/// Names the first word of the command line that `app` does not know, an
/// unknown subcommand or a long option its subcommand lacks, with the
/// closest known one: "unknown option '--direciton' of 'analyze' (did you
/// mean '--direction'?)". Empty when every word is known. CLI11 alone would
/// first report a missing required option ("--direction is required").
std::string unknown_word(CLI::App& app, int argc, const char* const* argv);

/// Throws Error(kBadOption) unless `path` can be written: "-" (standard
/// output) always can; otherwise its folder must exist and be writable, and
/// the path must not be a folder, nor a file that cannot be written.
/// @param path the output path as given
/// @param what what is written there, for the message ("JSON report")
void check_output_path(const std::string& path, const std::string& what);

/// Writes `text` and a newline to `path` ("-": standard output) and checks
/// that it reached the file; throws Error(kWriteFailed) when it did not (a
/// full disk, a closed pipe).
void write_text_output(const std::string& path, const std::string& text,
                       const std::string& what);

/// Throws Error(kWriteFailed) when standard output could not be written.
void check_stdout();

}  // namespace demold
