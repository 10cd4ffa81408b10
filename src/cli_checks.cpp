#include "cli_checks.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "demold/error.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

std::string range_text(double lo, double hi, bool lo_open) {
  if (std::isinf(hi))
    return std::string(lo_open ? "> " : ">= ") + number_text(lo);
  if (lo_open) return "> " + number_text(lo) + " and <= " + number_text(hi);
  return "from " + number_text(lo) + " to " + number_text(hi);
}

}  // namespace

CLI::Validator finite_number(double lo, double hi, bool lo_open) {
  const std::string range = range_text(lo, hi, lo_open);
  return CLI::Validator(
      [lo, hi, lo_open, range](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        const bool parsed = end != text.c_str() && *end == '\0';
        if (!parsed || !std::isfinite(v) || errno == ERANGE)
          return "must be a finite number " + range + ", not '" + text + "'";
        if (v < lo || (lo_open && v == lo) || v > hi)
          return "must be a number " + range + ", not " + text;
        return std::string();
      },
      "NUMBER " + range);
}

void check_output_path(const std::string& path, const std::string& what) {
  if (path.empty() || path == "-") return;
  const auto fail = [&](const std::string& why) {
    throw Error(ExitCode::kBadOption,
                "cannot write the " + what + " to '" + path + "': " + why);
  };
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) fail("it is a folder");
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::exists(folder, ec)) fail("no folder '" + folder.string() + "'");
  if (!fs::is_directory(folder, ec))
    fail("'" + folder.string() + "' is not a folder");
  if (fs::exists(p, ec)) {
    if (access(path.c_str(), W_OK) != 0) fail(std::strerror(errno));
  } else if (access(folder.c_str(), W_OK | X_OK) != 0) {
    fail(std::strerror(errno));
  }
}

void write_text_output(const std::string& path, const std::string& text,
                       const std::string& what) {
  if (path == "-") {
    std::cout << text << std::endl;
    check_stdout();
    return;
  }
  std::ofstream out(path);
  out << text << "\n";
  out.close();
  if (!out)
    throw Error(ExitCode::kWriteFailed,
                "cannot write the " + what + " to '" + path + "'");
}

void check_stdout() {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
    throw Error(ExitCode::kWriteFailed, "cannot write to standard output");
}

}  // namespace demold
