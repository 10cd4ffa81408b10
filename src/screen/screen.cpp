// demold screen: every part of a catalogue in its own worker process (a
// crash, hang or memory blow-up costs that part alone), results written to
// SQLite one part per transaction (a kill -9 loses at most the parts in
// flight), parts already done skipped (resume).
#include "demold/screen.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "address_space.hpp"
#include "demold/brep.hpp"
#include "demold/error.hpp"
#include "demold/exit_code.hpp"
#include "results_db.hpp"
#include "results_images.hpp"

namespace demold {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile sig_atomic_t g_stop = 0;
void on_stop_signal(int) { g_stop = 1; }

struct Job {
  CatalogueEntry entry;
  std::string mode;     ///< fast, hybrid or exact (compare: one job each)
  uintmax_t bytes = 0;  ///< file size, for the order of the queue
  std::string hash, options_key, direction;
  /// Done before, without its picture: the worker only renders it
  /// (--thumbnails on an existing database).
  bool picture_only = false;
};

struct Running {
  Job job;
  Clock::time_point start;
  std::string json_path, err_path;
};

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string options_key(const std::string& direction, const std::string& mode,
                        const ScreenParams& p) {
  std::string key = "direction=" + direction + ";mode=" + mode + ";args=";
  for (const std::string& a : p.analyze_args) key += a + " ";
  // Short and stable: FNV-1a of the description, in hex.
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : key) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

PartOutcome outcome_of(const Job& job) {
  PartOutcome o;
  o.path = job.entry.path;
  o.hash = job.hash;
  o.options_key = job.options_key;
  o.direction = job.direction;
  o.mode = job.mode;
  return o;
}

pid_t spawn(const ScreenParams& p, const Running& r) {
  std::vector<std::string> args = {
      p.self_exe,      "analyze", r.job.entry.path, "--direction",
      r.job.direction, "--json",  r.json_path,      "-q"};
  // Always explicit: analyze's own default (hybrid) is not screen's.
  args.push_back("--mode");
  args.push_back(r.job.mode);
  if (p.timeout_s > 0) {
    args.push_back("--timeout");
    args.push_back(std::to_string(p.timeout_s));
  }
  for (const std::string& a : p.analyze_args) args.push_back(a);
  if (p.thumbnails)
    args.insert(args.end(), {"--png", r.json_path + ".png", "--size", "960x360",
                             "--gltf", r.json_path + ".glb"});
  const pid_t screener = getpid();
  const pid_t pid = fork();
  if (pid > 0) setpgid(pid, pid);  // both sides, so no kill can race it
  if (pid != 0) return pid;
  // Child: its own process group (a Ctrl-C reaches the screener, which
  // stops the workers itself), dies with the screener (even by kill -9),
  // bounded memory, no stdout.
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != screener) _exit(static_cast<int>(ExitCode::kInternal));
  cap_address_space(p.max_memory_mb);
  FILE* devnull = std::fopen("/dev/null", "w");
  if (devnull) dup2(fileno(devnull), STDOUT_FILENO);
  FILE* err = std::fopen(r.err_path.c_str(), "w");
  if (err) dup2(fileno(err), STDERR_FILENO);
  if (p.run_worker) {
    // The screener's handlers stop the screen; a worker dies on them.
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    const int code = p.run_worker(args);
    std::fflush(nullptr);
    _exit(code);  // none of the screener's destructors or atexit handlers
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(p.self_exe.c_str(), argv.data());
  std::fprintf(stderr, "demold: error: internal_error: cannot run %s: %s\n",
               p.self_exe.c_str(), std::strerror(errno));
  _exit(static_cast<int>(ExitCode::kInternal));
}

// True when `pid` runs a demold process (a screener whose folder is in use).
bool is_live_demold(pid_t pid) {
  if (kill(pid, 0) != 0 && errno == ESRCH) return false;
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name.rfind("demold", 0) == 0;
}

// Removes the work folders (demold-screen-PID) of screeners that died
// without cleaning up (kill -9, a node's crash).
void remove_dead_screeners_folders(const fs::path& tmp_root) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(tmp_root, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "demold-screen-";
    if (name.rfind(prefix, 0) != 0 || !entry.is_directory(ec)) continue;
    char* end = nullptr;
    const long pid = std::strtol(name.c_str() + prefix.size(), &end, 10);
    if (*end != '\0' || pid <= 0) continue;
    if (!is_live_demold(static_cast<pid_t>(pid)))
      fs::remove_all(entry.path(), ec);
  }
}

class Progress {
 public:
  Progress(int total, bool tty)
      : total_(total), tty_(tty), start_(Clock::now()) {}
  void update(int done, int failed, bool force = false) {
    const double elapsed =
        std::chrono::duration<double>(Clock::now() - start_).count();
    if (!tty_ && !force && elapsed - last_ < 10.0) return;
    last_ = elapsed;
    const double eta = done > 0 ? elapsed / done * (total_ - done) : 0;
    char line[160];
    if (tty_) {
      const int width = 30;
      const int filled = total_ ? width * done / total_ : width;
      std::string bar(static_cast<size_t>(filled), '#');
      bar.resize(width, ' ');
      std::snprintf(line, sizeof line,
                    "\r[%s] %d/%d parts, %d failed, ETA %.0f s   ", bar.c_str(),
                    done, total_, failed, eta);
      std::fputs(line, stderr);
      if (done == total_) std::fputc('\n', stderr);
    } else {
      std::snprintf(line, sizeof line,
                    "demold screen: %d/%d parts, %d failed, %.0f s elapsed, "
                    "ETA %.0f s\n",
                    done, total_, failed, elapsed, eta);
      std::fputs(line, stderr);
    }
    std::fflush(stderr);
  }

 private:
  int total_;
  bool tty_;
  Clock::time_point start_;
  double last_ = -1e9;
};

// The picture of a part done before (a picture-only job): stored for its
// rows of any run; a worker that failed leaves them without one and says so.
void record_picture(SqliteDb& db, const Running& r, int status,
                    ScreenSummary& summary) {
  const std::string png = r.json_path + ".png";
  std::error_code ec;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
      fs::file_size(png, ec) > 0) {
    record_part_image(db, 0, outcome_of(r.job), png, r.json_path + ".glb");
    ++summary.pictures_added;
  } else {
    ++summary.pictures_failed;
    std::fprintf(stderr, "demold: warning: no picture of %s: %s\n",
                 r.job.entry.path.c_str(),
                 WIFEXITED(status) ? last_line(r.err_path).c_str()
                                   : "the worker was killed");
  }
  fs::remove(r.json_path, ec);
  fs::remove(png, ec);
  fs::remove(r.json_path + ".glb", ec);
  fs::remove(r.err_path, ec);
}

}  // namespace

ScreenSummary screen_catalogue(const ScreenParams& p) {
  const auto start = Clock::now();
  ScreenSummary summary;
  std::vector<CatalogueEntry> all = collect_catalogue(p.inputs);
  std::vector<CatalogueEntry> entries;
  for (CatalogueEntry& e : all)
    if (in_shard(e.path, p.shard)) entries.push_back(std::move(e));
  summary.total = static_cast<int>(entries.size());

  // On a cluster the output folder is a network filesystem, where SQLite's
  // WAL is unsafe: the shard then works on node-local scratch and publishes
  // snapshots (results_db.hpp, WorkDatabase).
  WorkDatabase work(p.out, p.scratch, p.snapshot_every);
  SqliteDb& db = work.db();
  create_results_schema(db);
  nlohmann::json options = {
      {"direction", p.direction},       {"mode", p.mode},
      {"timeout_s", p.timeout_s},       {"max_memory_mb", p.max_memory_mb},
      {"analyze_args", p.analyze_args}, {"inputs", p.inputs}};
  const std::string shard =
      std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count);
  const int64_t run_id = begin_run(db, options, shard, "screen");

  std::vector<Job> queue;
  // compare: every part twice, fast and exact, as two rows that `demold
  // report` sets side by side face by face.
  const std::vector<std::string> modes =
      p.mode == "compare" ? std::vector<std::string>{"fast", "exact"}
                          : std::vector<std::string>{p.mode};
  for (const CatalogueEntry& e : entries)
    for (const std::string& mode : modes) {
      Job job;
      job.entry = e;
      job.mode = mode;
      job.direction = e.direction.empty() ? p.direction : e.direction;
      job.hash = content_hash(e.path);
      std::error_code size_error;
      job.bytes = fs::is_regular_file(e.path, size_error)
                      ? fs::file_size(e.path, size_error)
                      : 0;
      if (job.hash.empty()) job.hash = "unreadable";
      job.options_key = options_key(job.direction, job.mode, p);
      if (!p.force && part_done(db, e.path, job.hash, job.options_key)) {
        ++summary.skipped;
        job.picture_only =
            p.thumbnails &&
            part_lacks_image(db, e.path, job.hash, job.options_key);
        if (job.picture_only) queue.push_back(std::move(job));
        continue;
      }
      if (p.force) forget_part(db, e.path, job.options_key);
      queue.push_back(std::move(job));
    }
  // Largest files first: the long parts start early and the short ones
  // fill in, so that no worker is left alone with one big part at the end.
  std::stable_sort(queue.begin(), queue.end(), [](const Job& a, const Job& b) {
    return a.bytes > b.bytes;
  });

  // Once here rather than in every worker (ScreenParams::run_worker).
  if (p.run_worker && !queue.empty()) warm_up_readers();
  remove_dead_screeners_folders(fs::temp_directory_path());
  const fs::path tmp =
      fs::temp_directory_path() / ("demold-screen-" + std::to_string(getpid()));
  fs::create_directories(tmp);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  g_stop = 0;

  const int jobs =
      p.jobs > 0 ? p.jobs : std::max(1u, std::thread::hardware_concurrency());
  Progress progress(static_cast<int>(queue.size()), p.progress_tty);
  std::map<pid_t, Running> running;
  size_t next = 0;
  int done = 0;
  // The worker enforces --timeout itself; this is the backstop for a worker
  // that hangs where its watchdog cannot help.
  const double kill_after = p.timeout_s > 0 ? p.timeout_s + 10 : 0;
  // A claim outlives its worker's backstop; without a timeout it lasts
  // until its screener is seen dead (same host) or a week has passed.
  const double lease_s = kill_after > 0 ? kill_after + 60 : 7 * 86400.0;
  while (true) {
    while (!g_stop && running.size() < static_cast<size_t>(jobs) &&
           next < queue.size()) {
      const Job& job = queue[next];
      const ClaimResult claim =
          job.picture_only ? ClaimResult::kClaimed
                           : claim_part(db, run_id, job.entry.path, job.hash,
                                        job.options_key, lease_s);
      if (claim != ClaimResult::kClaimed) {
        // Another screener of this database did it, or is doing it.
        ++(claim == ClaimResult::kDone ? summary.skipped : summary.taken);
        ++next;
        ++done;
        continue;
      }
      Running r;
      r.job = queue[next];
      r.start = Clock::now();
      r.json_path = (tmp / (std::to_string(next) + ".json")).string();
      r.err_path = (tmp / (std::to_string(next) + ".err")).string();
      ++next;
      const pid_t pid = spawn(p, r);
      if (pid < 0) {
        PartOutcome o = outcome_of(r.job);
        o.exit_code = static_cast<int>(ExitCode::kInternal);
        o.error = std::string("cannot start a worker: ") + std::strerror(errno);
        record_part(db, run_id, o, nullptr);
        ++summary.failed;
        ++done;
        continue;
      }
      running.emplace(pid, std::move(r));
    }
    if (running.empty()) break;
    if (g_stop) {
      for (const auto& [pid, r] : running) kill(-pid, SIGKILL);
    }
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    if (pid <= 0) {
      if (kill_after > 0) {
        for (const auto& [rp, r] : running)
          if (std::chrono::duration<double>(Clock::now() - r.start).count() >
              kill_after)
            kill(-rp, SIGKILL);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Running r = std::move(it->second);
    running.erase(it);
    if (g_stop) {
      ++summary.not_run;
      continue;
    }
    if (r.job.picture_only) {
      record_picture(db, r, status, summary);
      ++done;
      progress.update(done, summary.failed,
                      done == static_cast<int>(queue.size()));
      work.part_recorded();
      continue;
    }
    PartOutcome o = outcome_of(r.job);
    o.wall_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - r.start)
            .count();
    o.peak_rss_mb = usage.ru_maxrss / 1024.0;
    nlohmann::json report;
    bool have_report = false;
    if (WIFEXITED(status)) {
      o.exit_code = WEXITSTATUS(status);
      if (o.exit_code == 0) {
        std::ifstream in(r.json_path);
        try {
          in >> report;
          have_report = true;
        } catch (const std::exception& e) {
          o.exit_code = static_cast<int>(ExitCode::kInternal);
          o.error = std::string("unreadable worker report: ") + e.what();
        }
      } else {
        o.error = last_line(r.err_path);
        // "demold: error: NAME: message": the code already says NAME.
        const std::string prefix =
            std::string("demold: error: ") +
            exit_code_name(static_cast<ExitCode>(o.exit_code)) + ": ";
        if (o.error.rfind(prefix, 0) == 0)
          o.error = o.error.substr(prefix.size());
        if (o.error.empty())
          o.error = "worker exited with " + std::to_string(o.exit_code);
      }
    } else {
      const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      const bool timed_out = kill_after > 0 && o.wall_ms / 1000.0 >= kill_after;
      o.exit_code =
          timed_out ? static_cast<int>(ExitCode::kTimeout) : 128 + sig;
      o.error = timed_out
                    ? "timeout: worker killed after " +
                          std::to_string(static_cast<int>(kill_after)) + " s"
                    : std::string("crashed: worker killed by signal ") +
                          std::to_string(sig) + " (" + strsignal(sig) + ")";
    }
    record_part(db, run_id, o, have_report ? &report : nullptr);
    if (p.thumbnails && have_report)
      record_part_image(db, run_id, o, r.json_path + ".png",
                        r.json_path + ".glb");
    if (have_report)
      ++summary.ok;
    else
      ++summary.failed;
    ++done;
    std::error_code ec;
    fs::remove(r.json_path, ec);
    fs::remove(r.json_path + ".png", ec);
    fs::remove(r.json_path + ".glb", ec);
    fs::remove(r.err_path, ec);
    progress.update(done, summary.failed,
                    done == static_cast<int>(queue.size()));
    work.part_recorded();
  }
  summary.interrupted = g_stop != 0;
  summary.not_run += static_cast<int>(queue.size() - next);
  if (summary.interrupted)
    release_claims(db, run_id);
  else
    end_run(db, run_id);
  work.finish();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (!p.export_format.empty())
    export_parts(p.out, p.export_format, p.out + "." + p.export_format);
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

}  // namespace demold
