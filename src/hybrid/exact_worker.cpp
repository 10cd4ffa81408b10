// Exact checks under hard budgets (include/demold/exact_worker.hpp,
// run_exact_checks). OCCT's booleans poll the user break only between their
// stages, so a deadline inside the exact path is a wish, not a limit: one
// cut or splitter can run many times its face's budget
// (tests/hybrid/test_exact_worker.cpp pins such a face). The checks
// therefore run in a forked child that sends each
// result down a pipe as soon as it has it; the parent watches the clock and
// kills the child once a face overruns by more than the margin. The next
// face goes to a fresh child, forked again from the parent (its caches of
// silhouette pieces and sweeps start empty). A child that crashes in OCCT
// costs its face, which keeps the rays' result.
#include "demold/exact_worker.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

namespace demold {
namespace {

using Clock = std::chrono::steady_clock;

// How an exact worker process ends when it does not finish its jobs (its
// parent tells the two apart in its message; the values are the CLI's).
constexpr int kWorkerFailed = 1;
constexpr int kWorkerOutOfMemory = 8;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

Clock::time_point after(Clock::time_point t, double seconds) {
  return t + std::chrono::duration_cast<Clock::duration>(
                 std::chrono::duration<double>(seconds));
}

// The results cross the pipe as plain bytes: both ends are this binary.
class Writer {
 public:
  template <class T>
  void put(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void put_string(const std::string& s) {
    put<uint32_t>(static_cast<uint32_t>(s.size()));
    out_.append(s);
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const char* p, size_t n) : p_(p), end_(p + n) {}
  template <class T>
  T get() {
    T v{};
    if (static_cast<size_t>(end_ - p_) < sizeof v) {
      ok_ = false;
      return v;
    }
    std::memcpy(&v, p_, sizeof v);
    p_ += sizeof v;
    return v;
  }
  std::string get_string() {
    const uint32_t n = get<uint32_t>();
    if (!ok_ || static_cast<size_t>(end_ - p_) < n) {
      ok_ = false;
      return {};
    }
    std::string s(p_, n);
    p_ += n;
    return s;
  }
  bool ok() const { return ok_; }

 private:
  const char* p_;
  const char* end_;
  bool ok_ = true;
};

void put_region(Writer& w, const RegionAccess& r) {
  w.put(r.orientation);
  w.put(r.area);
  w.put<uint32_t>(static_cast<uint32_t>(r.triangles.size()));
  for (uint32_t t : r.triangles) w.put(t);
  w.put(r.access);
  w.put(r.boundary);
  w.put(r.accessible_fraction);
  w.put(r.free_plus_fraction);
  w.put(r.free_minus_fraction);
  w.put(r.element);
  w.put(r.samples);
  w.put(r.wire_samples);
}

RegionAccess get_region(Reader& in) {
  RegionAccess r;
  r.orientation = in.get<Orientation>();
  r.area = in.get<double>();
  const uint32_t n = in.get<uint32_t>();
  for (uint32_t i = 0; i < n && in.ok(); ++i)
    r.triangles.push_back(in.get<uint32_t>());
  r.access = in.get<Access>();
  r.boundary = in.get<Boundary>();
  r.accessible_fraction = in.get<double>();
  r.free_plus_fraction = in.get<double>();
  r.free_minus_fraction = in.get<double>();
  r.element = in.get<Element>();
  r.samples = in.get<int>();
  r.wire_samples = in.get<int>();
  return r;
}

// One message: its length, the task's and the job's index, the result.
std::string encode(uint32_t task, uint32_t job, const ExactFaceResult& r) {
  Writer w;
  w.put<uint32_t>(0);  // length, filled in below
  w.put(task);
  w.put(job);
  w.put(r.id);
  w.put(r.orientation);
  w.put(r.access);
  w.put(r.inaccessible_type);
  w.put(r.boundary);
  w.put(r.accessible_fraction);
  w.put(r.element);
  w.put<uint32_t>(static_cast<uint32_t>(r.regions.size()));
  for (const RegionAccess& g : r.regions) put_region(w, g);
  w.put<uint8_t>(r.timed_out);
  w.put<uint8_t>(r.type_timed_out);
  w.put<uint8_t>(r.type_failed);
  w.put<uint8_t>(r.type_from_rays);
  w.put<uint8_t>(r.failed);
  w.put_string(r.error);
  w.put(r.ms);
  std::string& s = w.bytes();
  const uint32_t n = static_cast<uint32_t>(s.size());
  std::memcpy(s.data(), &n, sizeof n);
  return s;
}

bool decode(const char* p, size_t n, uint32_t& task, uint32_t& job,
            ExactFaceResult& r) {
  Reader in(p, n);
  in.get<uint32_t>();
  task = in.get<uint32_t>();
  job = in.get<uint32_t>();
  r.id = in.get<FaceId>();
  r.orientation = in.get<Orientation>();
  r.access = in.get<Access>();
  r.inaccessible_type = in.get<int>();
  r.boundary = in.get<Boundary>();
  r.accessible_fraction = in.get<double>();
  r.element = in.get<Element>();
  const uint32_t regions = in.get<uint32_t>();
  for (uint32_t i = 0; i < regions && in.ok(); ++i)
    r.regions.push_back(get_region(in));
  r.timed_out = in.get<uint8_t>() != 0;
  r.type_timed_out = in.get<uint8_t>() != 0;
  r.type_failed = in.get<uint8_t>() != 0;
  r.type_from_rays = in.get<uint8_t>() != 0;
  r.failed = in.get<uint8_t>() != 0;
  r.error = in.get_string();
  r.ms = in.get<double>();
  return in.ok();
}

bool write_all(int fd, const std::string& s) {
  size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// Whether a task's checks need a worker: under a budget, isolated.
bool needs_worker(const ExactParams& p, const WorkerParams& worker) {
  return worker.isolate && (p.face_timeout_s > 0 || p.part_timeout_s > 0);
}

// A position in the tasks' jobs: task t, job j.
struct Cursor {
  size_t t = 0, j = 0;
};

// The first position at or after `c` that holds a job.
Cursor settle(const std::vector<ExactTask>& tasks, Cursor c) {
  while (c.t < tasks.size() && c.j >= tasks[c.t].jobs.size()) {
    ++c.t;
    c.j = 0;
  }
  return c;
}

// The child: checks every job from `from` on, task by task, one message per
// face. `first_params` are the first task's (its part budget may be what is
// left of it); each later task starts with its own budgets.
[[noreturn]] void child_main(int fd, const std::vector<ExactTask>& tasks,
                             Cursor from, const ExactParams& first_params,
                             const WorkerParams& worker, pid_t parent) {
  // Dies with the parent (its watchdog ends the process with _Exit).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  try {
    for (Cursor c = from; c.t < tasks.size(); c = settle(tasks, {c.t + 1, 0})) {
      const ExactTask& task = tasks[c.t];
      if (!needs_worker(task.params, worker)) break;  // the parent runs it
      ExactAnalyzer analyzer(*task.part, task.direction,
                             c.t == from.t ? first_params : task.params);
      for (size_t i = c.j; i < task.jobs.size(); ++i) {
        const ExactJob& job = task.jobs[i];
        const ExactFaceResult r =
            analyzer.face(job.id, job.occluder_hint, job.rays_type);
        if (!write_all(fd, encode(static_cast<uint32_t>(c.t),
                                  static_cast<uint32_t>(i), r)))
          _exit(1);
      }
    }
  } catch (const std::bad_alloc&) {
    _exit(kWorkerOutOfMemory);
  } catch (...) {
    _exit(kWorkerFailed);
  }
  _exit(0);
}

std::string death_of(int status) {
  if (WIFSIGNALED(status))
    return std::string("the exact worker died of signal ") +
           std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status) && WEXITSTATUS(status) == kWorkerOutOfMemory)
    return "the exact worker ran out of memory";
  return "the exact worker exited with code " +
         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

void run_in_process(const ExactTask& task, const ExactParams& params,
                    size_t first, std::vector<ExactFaceResult>& out) {
  ExactAnalyzer analyzer(*task.part, task.direction, params);
  for (size_t i = first; i < task.jobs.size(); ++i)
    out[i] = analyzer.face(task.jobs[i].id, task.jobs[i].occluder_hint,
                           task.jobs[i].rays_type);
}

}  // namespace

std::vector<ExactFaceResult> run_exact_checks(const PartData& part,
                                              const Vec3& direction,
                                              const ExactParams& params,
                                              const std::vector<ExactJob>& jobs,
                                              ExactRunStats* stats,
                                              const WorkerParams& worker) {
  std::vector<ExactTask> tasks(1);
  tasks[0].part = &part;
  tasks[0].direction = direction;
  tasks[0].params = params;
  tasks[0].jobs = jobs;
  std::vector<ExactRunStats> task_stats;
  std::vector<ExactFaceResult> out =
      std::move(run_exact_tasks(tasks, &task_stats, nullptr, worker)[0]);
  if (stats) *stats = task_stats[0];
  return out;
}

std::vector<std::vector<ExactFaceResult>> run_exact_tasks(
    const std::vector<ExactTask>& tasks, std::vector<ExactRunStats>* task_stats,
    std::vector<double>* task_ms, const WorkerParams& worker) {
  std::vector<std::vector<ExactFaceResult>> out(tasks.size());
  for (size_t t = 0; t < tasks.size(); ++t) {
    out[t].resize(tasks[t].jobs.size());
    for (size_t i = 0; i < tasks[t].jobs.size(); ++i)
      out[t][i].id = tasks[t].jobs[i].id;
  }
  if (task_ms) task_ms->assign(tasks.size(), 0.0);
  std::vector<ExactRunStats> local;
  std::vector<ExactRunStats>& st = task_stats ? *task_stats : local;
  st.assign(tasks.size(), ExactRunStats{});
  auto margin = [&worker](double budget) {
    return budget * worker.overrun_fraction + worker.overrun_s;
  };
  const pid_t self = getpid();
  Cursor next = settle(tasks, {});
  // When the current task started (its part budget runs from then on), and
  // which task that is.
  Clock::time_point task_start = Clock::now();
  size_t started = tasks.size();
  auto account = [&](size_t t, Clock::time_point now) {
    if (task_ms) (*task_ms)[t] += 1000.0 * seconds_between(task_start, now);
  };
  // The rest of the current task, here: it needs no worker, or none could
  // be started. Then on to the next task.
  auto finish_here = [&](const ExactParams& params) {
    const auto t0 = Clock::now();
    run_in_process(tasks[next.t], params, next.j, out[next.t]);
    if (task_ms)
      (*task_ms)[next.t] += 1000.0 * seconds_between(t0, Clock::now());
    next = settle(tasks, {next.t + 1, 0});
  };
  // Moves `next` past job `at` (its result in, or given up): when that was
  // its task's last, the task's time is counted and the next task's clock
  // starts.
  auto step_past = [&](Cursor at, Clock::time_point now) {
    const Cursor following = settle(tasks, {at.t, at.j + 1});
    if (following.t != at.t) {
      account(at.t, now);
      task_start = now;
      started = following.t;
    }
    next = following;
  };
  while (next.t < tasks.size()) {
    const ExactTask& task = tasks[next.t];
    const ExactParams& params = task.params;
    if (started != next.t) {
      started = next.t;
      task_start = Clock::now();
    }
    if (!needs_worker(params, worker)) {
      finish_here(params);
      continue;
    }
    ExactParams first_params = params;
    if (params.part_timeout_s > 0) {
      const double left =
          params.part_timeout_s - seconds_between(task_start, Clock::now());
      if (left <= 0) {
        for (size_t i = next.j; i < task.jobs.size(); ++i)
          out[next.t][i].timed_out = true;
        account(next.t, Clock::now());
        next = settle(tasks, {next.t + 1, 0});
        continue;
      }
      first_params.part_timeout_s = left;
    }
    int fds[2];
    if (pipe(fds) != 0) {
      finish_here(first_params);
      continue;
    }
    std::fflush(nullptr);  // nothing buffered is written twice
    const pid_t pid = fork();
    if (pid < 0) {
      close(fds[0]);
      close(fds[1]);
      finish_here(first_params);
      continue;
    }
    if (pid == 0) {
      close(fds[0]);
      child_main(fds[1], tasks, next, first_params, worker, self);
    }
    close(fds[1]);
    ++st[next.t].children;
    std::string buffer;
    Clock::time_point face_start = Clock::now();
    // The worker goes on through the tasks until one that needs none.
    for (;;) {
      const ExactParams& p = tasks[next.t].params;
      const bool face_bound = p.face_timeout_s > 0;
      // Past the part's budget every face left times out (its deadline is
      // the part's at most): the child is killed overrun_s after it, not
      // after a margin in proportion (test_exact_worker.cpp,
      // KillsAtThePartBudgetPlusTheFixedOverrun).
      const Clock::time_point part_end =
          p.part_timeout_s > 0
              ? after(task_start, p.part_timeout_s + worker.overrun_s)
              : Clock::time_point::max();
      const Clock::time_point deadline =
          face_bound ? std::min(part_end,
                                after(face_start, p.face_timeout_s +
                                                      margin(p.face_timeout_s)))
                     : part_end;
      const double wait_s = seconds_between(Clock::now(), deadline);
      pollfd pf{fds[0], POLLIN, 0};
      const int ready =
          wait_s <= 0 ? 0 : poll(&pf, 1, static_cast<int>(wait_s * 1000.0) + 1);
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {
        if (Clock::now() < deadline) continue;
        // Past the hard budget: the face keeps the rays' result.
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        const Clock::time_point now = Clock::now();
        ExactFaceResult& r = out[next.t][next.j];
        r.timed_out = true;
        r.error = "killed past the hard budget";
        r.ms = 1000.0 * seconds_between(face_start, now);
        ++st[next.t].killed;
        step_past(next, now);
        break;
      }
      char chunk[65536];
      const ssize_t n = read(fds[0], chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        int status = 0;
        waitpid(pid, &status, 0);
        const Clock::time_point now = Clock::now();
        if (next.t < tasks.size()) {
          ExactFaceResult& r = out[next.t][next.j];
          r.failed = true;
          r.error = death_of(status);
          r.ms = 1000.0 * seconds_between(face_start, now);
          ++st[next.t].crashed;
          step_past(next, now);
        }
        break;
      }
      buffer.append(chunk, static_cast<size_t>(n));
      size_t used = 0;
      bool done = false;
      while (buffer.size() - used >= sizeof(uint32_t)) {
        uint32_t length = 0;
        std::memcpy(&length, buffer.data() + used, sizeof length);
        if (length < 3 * sizeof(uint32_t)) {  // cannot be: drop the rest
          used = buffer.size();
          break;
        }
        if (buffer.size() - used < length) break;
        uint32_t t = 0, job = 0;
        ExactFaceResult r;
        used += length;
        if (!decode(buffer.data() + used - length, length, t, job, r) ||
            t < next.t || t >= tasks.size() || job >= tasks[t].jobs.size())
          continue;
        const Clock::time_point now = Clock::now();
        out[t][job] = std::move(r);
        step_past({t, job}, now);
        face_start = now;
        if (next.t < tasks.size() &&
            !needs_worker(tasks[next.t].params, worker)) {
          // The worker stops at a task that needs none; this one runs here.
          done = true;
          break;
        }
      }
      buffer.erase(0, used);
      if (done || next.t >= tasks.size()) {
        // The worker has no more to do, and ends.
        waitpid(pid, nullptr, 0);
        break;
      }
    }
    close(fds[0]);
  }
  return out;
}

}  // namespace demold
