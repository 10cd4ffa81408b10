#include "cli_checks.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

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

// Edit distance between two words (insertions, deletions, substitutions).
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                         diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'X'?)" for the closest of `known`, when it is close.
std::string closest(const std::string& word,
                    const std::vector<std::string>& known) {
  std::string best;
  size_t best_distance = std::string::npos;
  for (const std::string& k : known) {
    const size_t d = edit_distance(word, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  const size_t allowed = std::max<size_t>(2, word.size() / 3);
  return best_distance <= allowed ? " (did you mean '" + best + "'?)" : "";
}

}  // namespace

std::string unknown_word(CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  const std::string name = argv[1];
  std::vector<std::string> commands;
  CLI::App* command = nullptr;
  for (CLI::App* sub : app.get_subcommands({})) {
    commands.push_back(sub->get_name());
    if (sub->get_name() == name) command = sub;
  }
  if (!command)
    return "unknown command '" + name + "'" + closest(name, commands);
  std::vector<std::string> options;
  for (const CLI::Option* o : command->get_options())
    for (const std::string& l : o->get_lnames()) options.push_back("--" + l);
  for (int i = 2; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;  // the rest are positionals
    if (word.size() < 3 || word.compare(0, 2, "--") != 0) continue;
    const std::string option = word.substr(0, word.find('='));
    if (std::find(options.begin(), options.end(), option) == options.end())
      return "unknown option '" + option + "' of '" + name + "'" +
             closest(option, options);
  }
  return "";
}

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
    throw Error(ErrorKind::kBadParameter,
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
    throw Error(ErrorKind::kWriteFailed,
                "cannot write the " + what + " to '" + path + "'");
}

void check_stdout() {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
    throw Error(ErrorKind::kWriteFailed, "cannot write to standard output");
}

}  // namespace demold
