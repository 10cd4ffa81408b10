#include "mutate.hpp"

#include "demold/file_format.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace demold::fuzz {
namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

size_t pick(std::mt19937_64& rng, size_t n) {
  return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng);
}

// Lines that hold entities (STEP "#N = ..."), or any non-empty line.
std::vector<size_t> entity_lines(const std::vector<std::string>& lines,
                                 const std::string& format) {
  std::vector<size_t> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (format == "step" ? (!lines[i].empty() && lines[i][0] == '#')
                         : !lines[i].empty())
      out.push_back(i);
  }
  return out;
}

struct Token {
  size_t begin, end;
};

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)); }

// Number tokens of `text`: integers when `integers`, else reals (digits
// with a '.'), never the digits of a STEP reference (#12) or of a name.
std::vector<Token> numbers(const std::string& text, bool integers) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < text.size()) {
    if (!is_digit(text[i])) {
      ++i;
      continue;
    }
    const bool glued =
        i > 0 && (text[i - 1] == '#' ||
                  std::isalpha(static_cast<unsigned char>(text[i - 1])) ||
                  text[i - 1] == '_');
    size_t b = i > 0 && text[i - 1] == '-' ? i - 1 : i;
    size_t e = i;
    while (e < text.size() && is_digit(text[e])) ++e;
    bool real = false;
    if (e < text.size() && text[e] == '.') {
      real = true;
      ++e;
      while (e < text.size() && is_digit(text[e])) ++e;
      if (e < text.size() && (text[e] == 'E' || text[e] == 'e')) {
        size_t x = e + 1;
        if (x < text.size() && (text[x] == '-' || text[x] == '+')) ++x;
        if (x < text.size() && is_digit(text[x])) {
          e = x;
          while (e < text.size() && is_digit(text[e])) ++e;
        }
      }
    }
    if (!glued && real != integers) {
      if (integers) b = i;
      out.push_back({b, e});
    }
    i = e;
  }
  return out;
}

std::string replace_token(const std::string& text, const Token& t,
                          const std::string& with) {
  return text.substr(0, t.begin) + with + text.substr(t.end);
}

std::string delete_line(const std::string& text, const std::string& format,
                        std::mt19937_64& rng) {
  std::vector<std::string> lines = split_lines(text);
  const std::vector<size_t> candidates = entity_lines(lines, format);
  if (candidates.empty()) return text;
  lines.erase(lines.begin() +
              static_cast<long>(candidates[pick(rng, candidates.size())]));
  return join_lines(lines);
}

std::string self_reference(const std::string& text, const std::string& format,
                           std::mt19937_64& rng) {
  if (format != "step") {
    // IGES and BREP refer by index: point an index at its own record.
    std::vector<std::string> lines = split_lines(text);
    if (lines.empty()) return text;
    const size_t i = pick(rng, lines.size());
    const std::vector<Token> ints = numbers(lines[i], true);
    if (ints.empty()) return text;
    lines[i] = replace_token(lines[i], ints[pick(rng, ints.size())],
                             std::to_string(i + 1));
    return join_lines(lines);
  }
  // "#N = ...": the entity's own id, or "" for other lines.
  const auto own_id = [](const std::string& line) -> std::string {
    if (line.empty() || line[0] != '#') return "";
    size_t e = 1;
    while (e < line.size() && is_digit(line[e])) ++e;
    size_t eq = e;
    while (eq < line.size() && line[eq] == ' ') ++eq;
    return e > 1 && eq < line.size() && line[eq] == '=' ? line.substr(0, e)
                                                        : "";
  };
  std::vector<std::string> lines = split_lines(text);
  std::vector<size_t> with_refs;
  for (size_t i = 0; i < lines.size(); ++i)
    if (!own_id(lines[i]).empty() && lines[i].find('#', 1) != std::string::npos)
      with_refs.push_back(i);
  if (with_refs.empty()) return text;
  std::string& line = lines[with_refs[pick(rng, with_refs.size())]];
  const std::string own = own_id(line);
  const size_t ref = line.find('#', 1);
  size_t end = ref + 1;
  while (end < line.size() && is_digit(line[end])) ++end;
  line = line.substr(0, ref) + own + line.substr(end);
  return join_lines(lines);
}

std::string reference_for_number(const std::string& text,
                                 std::mt19937_64& rng) {
  const std::vector<Token> reals = numbers(text, false);
  if (reals.empty()) return text;
  return replace_token(text, reals[pick(rng, reals.size())],
                       "#" + std::to_string(1 + pick(rng, 50)));
}

std::string deep_nesting(const std::string& text, const std::string& format,
                         std::mt19937_64& rng) {
  const std::string nest =
      std::string(200000, '(') + "1" + std::string(200000, ')');
  std::vector<std::string> lines = split_lines(text);
  if (lines.empty()) return nest;
  const std::vector<size_t> candidates = entity_lines(lines, format);
  const size_t i = candidates.empty()
                       ? pick(rng, lines.size())
                       : candidates[pick(rng, candidates.size())];
  const size_t open = lines[i].find('(');
  if (open == std::string::npos)
    lines[i] += nest;
  else
    lines[i].insert(open + 1, nest + ",");
  return join_lines(lines);
}

std::string truncate(const std::string& text, std::mt19937_64& rng) {
  if (pick(rng, 2) == 0) {
    std::vector<std::string> lines = split_lines(text);
    lines.resize(lines.size() > 40 ? lines.size() - 40 : lines.size() / 2);
    return join_lines(lines);
  }
  const size_t keep = text.size() / 10 + pick(rng, text.size() * 85 / 100 + 1);
  return text.substr(0, keep);
}

std::string bad_count(const std::string& text, std::mt19937_64& rng) {
  static const char* kValues[] = {"999999999", "-1", "0", "2147483647"};
  std::string out = text;
  const int edits = 1 + static_cast<int>(pick(rng, 3));
  for (int k = 0; k < edits; ++k) {
    const std::vector<Token> ints = numbers(out, true);
    if (ints.empty()) break;
    out =
        replace_token(out, ints[pick(rng, ints.size())], kValues[pick(rng, 4)]);
  }
  return out;
}

std::string nan_number(const std::string& text, std::mt19937_64& rng) {
  static const char* kValues[] = {"NaN",   "nan",    "inf",   "-inf",
                                  "1e308", "-1e308", "1.E308"};
  std::string out = text;
  const int edits = 1 + static_cast<int>(pick(rng, 8));
  for (int k = 0; k < edits; ++k) {
    const std::vector<Token> reals = numbers(out, false);
    if (reals.empty()) break;
    out = replace_token(out, reals[pick(rng, reals.size())],
                        kValues[pick(rng, 7)]);
  }
  return out;
}

std::string garbage(const std::string& text, std::mt19937_64& rng) {
  std::string out = text;
  if (out.empty()) out = "x";
  const size_t at = pick(rng, out.size());
  const size_t n = std::min(out.size() - at, 1 + pick(rng, 4096));
  for (size_t i = 0; i < n; ++i) out[at + i] = static_cast<char>(rng());
  return out;
}

std::string swap_lines(const std::string& text, std::mt19937_64& rng) {
  std::vector<std::string> lines = split_lines(text);
  if (lines.size() < 2) return text;
  std::swap(lines[pick(rng, lines.size())], lines[pick(rng, lines.size())]);
  return join_lines(lines);
}

std::string bit_flips(const std::string& text, std::mt19937_64& rng) {
  std::string out = text;
  if (out.empty()) return out;
  const int flips = 1 + static_cast<int>(pick(rng, 16));
  for (int k = 0; k < flips; ++k)
    out[pick(rng, out.size())] ^= static_cast<char>(1u << pick(rng, 8));
  return out;
}

}  // namespace

const std::vector<Mutation>& all_mutations() {
  static const std::vector<Mutation> all = {
      Mutation::kDeleteLine,         Mutation::kSelfReference,
      Mutation::kReferenceForNumber, Mutation::kDeepNesting,
      Mutation::kTruncate,           Mutation::kBadCount,
      Mutation::kNanNumber,          Mutation::kGarbage,
      Mutation::kSwapLines,          Mutation::kBitFlips};
  return all;
}

const char* mutation_name(Mutation m) {
  switch (m) {
    case Mutation::kDeleteLine:
      return "delete_line";
    case Mutation::kSelfReference:
      return "self_reference";
    case Mutation::kReferenceForNumber:
      return "reference_for_number";
    case Mutation::kDeepNesting:
      return "deep_nesting";
    case Mutation::kTruncate:
      return "truncate";
    case Mutation::kBadCount:
      return "bad_count";
    case Mutation::kNanNumber:
      return "nan_number";
    case Mutation::kGarbage:
      return "garbage";
    case Mutation::kSwapLines:
      return "swap_lines";
    case Mutation::kBitFlips:
      return "bit_flips";
  }
  return "unknown";
}

std::string mutate(const std::string& text, const std::string& format,
                   Mutation m, std::mt19937_64& rng) {
  switch (m) {
    case Mutation::kDeleteLine:
      return delete_line(text, format, rng);
    case Mutation::kSelfReference:
      return self_reference(text, format, rng);
    case Mutation::kReferenceForNumber:
      return reference_for_number(text, rng);
    case Mutation::kDeepNesting:
      return deep_nesting(text, format, rng);
    case Mutation::kTruncate:
      return truncate(text, rng);
    case Mutation::kBadCount:
      return bad_count(text, rng);
    case Mutation::kNanNumber:
      return nan_number(text, rng);
    case Mutation::kGarbage:
      return garbage(text, rng);
    case Mutation::kSwapLines:
      return swap_lines(text, rng);
    case Mutation::kBitFlips:
      return bit_flips(text, rng);
  }
  return text;
}

std::string format_of(const std::string& path) {
  const FileFormat format = file_format_of(path);
  return is_brep_format(format) ? file_format_name(format) : "";
}

}  // namespace demold::fuzz
