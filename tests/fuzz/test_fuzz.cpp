// Malformed files through `demold analyze`: every crash class of OCCT's
// readers as a mutant made here, and a seeded sample of every mutation of
// every format. No run may die by a signal, end in an internal error,
// overrun its limit or write bad JSON (run_demold.hpp, verdict).
#include <gtest/gtest.h>

#include <regex>

#include "mutate.hpp"
#include "parts_fixture.hpp"
#include "run_demold.hpp"

namespace demold::fuzz {
namespace {

constexpr double kTimeoutS = 30;

std::string run_verdict(const std::filesystem::path& part,
                        RunResult* out = nullptr) {
  const std::string json = part.string() + ".json";
  const RunResult r = run_demold(
      DEMOLD_EXE,
      {"analyze", part.string(), "-d", "+z", "--mode", "fast", "--json", json,
       "-q", "--timeout", "30", "--read-timeout", "5"},
      json, kTimeoutS + 30);
  std::filesystem::remove(json);
  if (out) *out = r;
  return verdict(r, kTimeoutS);
}

std::string step_text() {
  return read_file(test_parts() / "box_top_pocket.step");
}

// The first line of `text` that contains `what`, removed.
std::string without_first_line_with(const std::string& text,
                                    const std::string& what) {
  const size_t at = text.find(what);
  if (at == std::string::npos) return text;
  const size_t begin = text.rfind('\n', at) + 1;
  const size_t end = text.find('\n', at);
  return text.substr(0, begin) + text.substr(end + 1);
}

TEST(Fuzz, EachCrashClassOfOcctsReadersEndsCleanly) {
  const std::string step = step_text();
  std::vector<std::pair<std::string, std::string>> mutants;
  // A reference to a missing entity.
  mutants.push_back(
      {"dangling.step", without_first_line_with(step, "CARTESIAN_POINT")});
  // An entity that refers to itself (FACE_BOUND).
  {
    const std::regex bound(R"((#([0-9]+) = FACE_BOUND\('',)#[0-9]+)");
    mutants.push_back(
        {"self_bound.step",
         std::regex_replace(step, bound, "$1#$2",
                            std::regex_constants::format_first_only)});
  }
  // A DIRECTION given as a reference.
  {
    const std::regex dir(R"(DIRECTION\('',\([^)]*\)\))");
    mutants.push_back(
        {"direction_ref.step",
         std::regex_replace(step, dir, "DIRECTION('',#12)",
                            std::regex_constants::format_first_only)});
  }
  // 200 000 nested parentheses.
  mutants.push_back(
      {"nested.step",
       std::regex_replace(step, std::regex("DATA;"),
                          "DATA;\n#999998 = B(" + std::string(200000, '(') +
                              "1" + std::string(200000, ')') + ");",
                          std::regex_constants::format_first_only)});
  // Numbers replaced by NaN and 1e308.
  mutants.push_back(
      {"nan.step", std::regex_replace(step, std::regex(R"(\b1\.\B)"), "NaN")});
  mutants.push_back(
      {"huge.step",
       std::regex_replace(step, std::regex(R"(\b0\.\B)"), "1E308")});
  // A valid IGES file without its last 40 lines.
  {
    const std::string iges = read_file(test_parts() / "box_top_pocket.igs");
    size_t cut = iges.size();
    for (int i = 0; i < 41 && cut != std::string::npos && cut > 0; ++i)
      cut = iges.rfind('\n', cut - 1);
    mutants.push_back({"cut.igs", iges.substr(0, cut + 1)});
  }
  // BREP files with wrong counts, and truncated.
  {
    const std::string brep = read_file(test_parts() / "box_top_pocket.brep");
    mutants.push_back(
        {"counts.brep", std::regex_replace(brep, std::regex(R"(Curves [0-9]+)"),
                                           "Curves 999999999")});
    mutants.push_back({"cut.brep", brep.substr(0, brep.size() / 2)});
  }
  // Binary garbage.
  {
    std::mt19937_64 rng(3);
    std::string noise(20000, '\0');
    for (char& c : noise) c = static_cast<char>(rng());
    mutants.push_back({"noise.step", noise});
  }
  for (const auto& [name, text] : mutants) {
    ASSERT_NE(text, step) << name << ": the mutation changed nothing";
    RunResult r;
    const std::string v = run_verdict(write_mutant(name, text), &r);
    EXPECT_TRUE(v == "ok" || v == "error")
        << name << ": " << v << " (exit " << r.exit_code << ", signal "
        << r.signal << ", " << r.wall_s << " s): " << r.last_error_line;
  }
}

TEST(Fuzz, SeededMutantsOfEveryFormatEndCleanly) {
  int runs = 0;
  for (const std::string ext : {"step", "brep", "igs"}) {
    const std::string text =
        read_file(test_parts() / ("box_blind_side_hole." + ext));
    ASSERT_FALSE(text.empty()) << ext;
    for (Mutation m : all_mutations()) {
      std::mt19937_64 rng(7 + static_cast<uint64_t>(m));
      const std::string mutant = mutate(text, format_of("x." + ext), m, rng);
      const std::string name =
          std::string("seeded_") + mutation_name(m) + "." + ext;
      RunResult r;
      const std::string v = run_verdict(write_mutant(name, mutant), &r);
      EXPECT_TRUE(v == "ok" || v == "error")
          << name << ": " << v << " (exit " << r.exit_code << ", signal "
          << r.signal << ", " << r.wall_s << " s): " << r.last_error_line;
      ++runs;
    }
  }
  EXPECT_EQ(runs, 30);
}

TEST(Fuzz, TruncatedOrMiscountedBrepFailsAtOnce) {
  const std::string brep = read_file(test_parts() / "box_top_pocket.brep");
  std::vector<std::pair<std::string, std::string>> mutants = {
      {"miscounted.brep",
       std::regex_replace(brep, std::regex(R"(Curves [0-9]+)"),
                          "Curves 999999999")},
      {"no_root.brep", brep.substr(0, brep.rfind('+'))}};
  for (int percent : {10, 30, 50, 70, 90, 99})
    mutants.push_back({"cut" + std::to_string(percent) + ".brep",
                       brep.substr(0, brep.size() * percent / 100)});
  for (const auto& [name, text] : mutants) {
    RunResult r;
    run_verdict(write_mutant(name, text), &r);
    EXPECT_EQ(r.exit_code, 3) << name << ": " << r.last_error_line;
    EXPECT_NE(r.last_error_line.find("not a valid BREP file"),
              std::string::npos)
        << name << ": " << r.last_error_line;
    EXPECT_LT(r.wall_s, 4.0) << name;
  }
  // The whole file still reads.
  RunResult whole;
  EXPECT_EQ(run_verdict(test_parts() / "box_top_pocket.brep", &whole), "ok")
      << whole.last_error_line;
}

TEST(Fuzz, MutationsAreReproducibleAndChangeTheFile) {
  const std::string text = step_text();
  for (Mutation m : all_mutations()) {
    std::mt19937_64 a(11), b(11);
    const std::string first = mutate(text, "step", m, a);
    EXPECT_EQ(first, mutate(text, "step", m, b)) << mutation_name(m);
    EXPECT_NE(first, text) << mutation_name(m);
  }
}

}  // namespace
}  // namespace demold::fuzz
