// demold-fuzz: mutates parts (seeded, reproducible) and runs `demold analyze`
// on each mutant, counting how the runs ended. The benchmark behind
// scripts/fuzz.sh; the fast subset is test_fuzz.
//
//   demold-fuzz --demold EXE --out TSV [--count N] [--seed S] [--jobs J]
//               [--timeout SEC] [--read-timeout SEC] [--max-bytes B]
//               [--keep DIR] INPUT...
//
// INPUTs are parts or folders (searched for .step/.stp/.iges/.igs/.brep).
// Mutant i mutates input (i / 10) mod n by mutation i mod 10 (and, one time
// in four, by a second one), with a generator seeded by S and i. One TSV row
// per mutant; the summary on stdout. Exit 0 when no run died by a signal,
// ended in an internal error, overran its limit or wrote bad JSON.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "mutate.hpp"
#include "run_demold.hpp"

namespace fs = std::filesystem;
using namespace demold::fuzz;

namespace {

struct Options {
  std::string demold, out, keep;
  int count = 2000, jobs = 2;
  uint64_t seed = 1;
  double timeout_s = 30, read_timeout_s = 10;
  uintmax_t max_bytes = 4u << 20;
  std::vector<std::string> inputs;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> collect(const Options& o) {
  std::vector<fs::path> files;
  const auto take = [&](const fs::path& p) {
    std::error_code ec;
    if (!format_of(p.string()).empty() && fs::is_regular_file(p, ec) &&
        fs::file_size(p, ec) <= o.max_bytes)
      files.push_back(p);
  };
  for (const std::string& in : o.inputs) {
    if (fs::is_directory(in)) {
      for (const auto& e : fs::recursive_directory_iterator(in)) take(e.path());
    } else {
      take(in);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      return i + 1 < argc ? argv[++i] : "";
    };
    if (a == "--demold")
      o.demold = value();
    else if (a == "--out")
      o.out = value();
    else if (a == "--keep")
      o.keep = value();
    else if (a == "--count")
      o.count = std::stoi(value());
    else if (a == "--jobs")
      o.jobs = std::max(1, std::stoi(value()));
    else if (a == "--seed")
      o.seed = std::stoull(value());
    else if (a == "--timeout")
      o.timeout_s = std::stod(value());
    else if (a == "--read-timeout")
      o.read_timeout_s = std::stod(value());
    else if (a == "--max-bytes")
      o.max_bytes = std::stoull(value());
    else if (!a.empty() && a[0] == '-')
      return false;
    else
      o.inputs.push_back(a);
  }
  return !o.demold.empty() && !o.out.empty() && !o.inputs.empty();
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::cerr << "usage: demold-fuzz --demold EXE --out TSV [--count N] "
                 "[--seed S] [--jobs J] [--timeout SEC] [--read-timeout SEC] "
                 "[--max-bytes B] [--keep DIR] INPUT...\n";
    return 2;
  }
  const std::vector<fs::path> files = collect(o);
  if (files.empty()) {
    std::cerr << "demold-fuzz: no STEP, IGES or BREP input\n";
    return 2;
  }
  std::vector<std::string> texts;
  for (const fs::path& f : files) texts.push_back(slurp(f));
  const fs::path work =
      fs::temp_directory_path() / ("demold-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(work);
  if (!o.keep.empty()) fs::create_directories(o.keep);

  std::ofstream tsv(o.out);
  tsv << "mutant\tinput\tformat\tmutation\texit_code\tsignal\twall_s\tverdict"
         "\terror\n";
  std::mutex lock;
  std::map<std::string, int> by_verdict, by_code;
  std::atomic<int> next{0};
  const auto worker = [&] {
    for (int i = next++; i < o.count; i = next++) {
      const size_t n = files.size();
      const size_t input = (static_cast<size_t>(i) / 10) % n;
      const std::string format = format_of(files[input].string());
      const Mutation m = all_mutations()[static_cast<size_t>(i) % 10];
      std::mt19937_64 rng(o.seed * 1000003u + static_cast<uint64_t>(i));
      std::string text = mutate(texts[input], format, m, rng);
      std::string name = mutation_name(m);
      if (rng() % 4 == 0) {
        const Mutation second = all_mutations()[rng() % 10];
        text = mutate(text, format, second, rng);
        name += std::string("+") + mutation_name(second);
      }
      const fs::path mutant =
          work / ("m" + std::to_string(i) + files[input].extension().string());
      const fs::path json = work / ("m" + std::to_string(i) + ".json");
      std::ofstream(mutant, std::ios::binary) << text;
      char timeout[32], read_timeout[32];
      std::snprintf(timeout, sizeof timeout, "%g", o.timeout_s);
      std::snprintf(read_timeout, sizeof read_timeout, "%g", o.read_timeout_s);
      const RunResult r =
          run_demold(o.demold,
                     {"analyze", mutant.string(), "-d", "+z", "--mode", "fast",
                      "--json", json.string(), "-q", "--timeout", timeout,
                      "--read-timeout", read_timeout},
                     json.string(), o.timeout_s + 30);
      const std::string v = verdict(r, o.timeout_s);
      std::error_code ec;
      if (v.rfind("BAD", 0) == 0 && !o.keep.empty())
        fs::copy_file(mutant, fs::path(o.keep) / mutant.filename(),
                      fs::copy_options::overwrite_existing, ec);
      fs::remove(mutant, ec);
      fs::remove(json, ec);
      std::lock_guard<std::mutex> guard(lock);
      ++by_verdict[v];
      ++by_code[r.signal ? "signal " + std::to_string(r.signal)
                         : "exit " + std::to_string(r.exit_code)];
      std::string error = r.last_error_line;
      std::replace(error.begin(), error.end(), '\t', ' ');
      tsv << i << '\t' << files[input].string() << '\t' << format << '\t'
          << name << '\t' << r.exit_code << '\t' << r.signal << '\t' << r.wall_s
          << '\t' << v << '\t' << error.substr(0, 200) << '\n';
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < o.jobs; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  fs::remove_all(work);

  int bad = 0;
  std::cout << "demold-fuzz: " << o.count << " mutants of " << files.size()
            << " parts (seed " << o.seed << ")\n";
  for (const auto& [v, n] : by_verdict) {
    std::cout << "  " << v << "\t" << n << "\n";
    if (v.rfind("BAD", 0) == 0) bad += n;
  }
  std::cout << "by exit:\n";
  for (const auto& [c, n] : by_code)
    std::cout << "  " << c << "\t" << n << "\n";
  return bad == 0 ? 0 : 1;
}
