// Exact checks under hard budgets (include/demold/hybrid.hpp,
// run_exact_checks). OCCT's booleans poll the user break only between their
// stages, so a deadline inside the exact path is a wish, not a limit: on
// occt/Bottom.brep one cut ran 28 s on a 4 s face budget, and a splitter 17 s
// on a 1 s share. The checks therefore run in a forked child that sends each
// result down a pipe as soon as it has it; the parent watches the clock and
// kills the child once a face overruns by more than the margin. The next
// face goes to a fresh child, forked again from the parent (its caches of
// silhouette pieces and sweeps start empty). A child that crashes in OCCT
// costs its face, which keeps the rays' result.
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

#include "demold/error.hpp"
#include "demold/hybrid.hpp"

namespace demold {
namespace {

using Clock = std::chrono::steady_clock;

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

// One message: its length, the job's index, the result.
std::string encode(uint32_t job, const ExactFaceResult& r) {
  Writer w;
  w.put<uint32_t>(0);  // length, filled in below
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

bool decode(const char* p, size_t n, uint32_t& job, ExactFaceResult& r) {
  Reader in(p, n);
  in.get<uint32_t>();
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

// The child: checks jobs[first..] in order, one message per face.
[[noreturn]] void child_main(int fd, const PartData& part, const Vec3& d,
                             const ExactParams& params,
                             const std::vector<ExactJob>& jobs, size_t first,
                             pid_t parent) {
  // Dies with the parent (its watchdog ends the process with _Exit).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  try {
    ExactAnalyzer analyzer(part, d, params);
    for (size_t i = first; i < jobs.size(); ++i) {
      const ExactFaceResult r =
          analyzer.face(jobs[i].id, jobs[i].occluder_hint, jobs[i].rays_type);
      if (!write_all(fd, encode(static_cast<uint32_t>(i), r))) _exit(1);
    }
  } catch (const std::bad_alloc&) {
    _exit(static_cast<int>(ExitCode::kOutOfMemory));
  } catch (...) {
    _exit(static_cast<int>(ExitCode::kInternal));
  }
  _exit(0);
}

std::string death_of(int status) {
  if (WIFSIGNALED(status))
    return std::string("the exact worker died of signal ") +
           std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  if (WIFEXITED(status) &&
      WEXITSTATUS(status) == static_cast<int>(ExitCode::kOutOfMemory))
    return "the exact worker ran out of memory";
  return "the exact worker exited with code " +
         std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

void run_in_process(const PartData& part, const Vec3& d,
                    const ExactParams& params,
                    const std::vector<ExactJob>& jobs, size_t first,
                    std::vector<ExactFaceResult>& out) {
  ExactAnalyzer analyzer(part, d, params);
  for (size_t i = first; i < jobs.size(); ++i)
    out[i] =
        analyzer.face(jobs[i].id, jobs[i].occluder_hint, jobs[i].rays_type);
}

}  // namespace

std::vector<ExactFaceResult> run_exact_checks(const PartData& part,
                                              const Vec3& direction,
                                              const ExactParams& params,
                                              const std::vector<ExactJob>& jobs,
                                              ExactRunStats* stats) {
  std::vector<ExactFaceResult> out(jobs.size());
  for (size_t i = 0; i < jobs.size(); ++i) out[i].id = jobs[i].id;
  ExactRunStats local;
  ExactRunStats& st = stats ? *stats : local;
  if (jobs.empty()) return out;
  const bool face_bound = params.face_timeout_s > 0;
  const bool part_bound = params.part_timeout_s > 0;
  if (!params.isolate || (!face_bound && !part_bound)) {
    run_in_process(part, direction, params, jobs, 0, out);
    return out;
  }
  auto margin = [&](double budget) {
    return budget * params.overrun_fraction + params.overrun_s;
  };
  const Clock::time_point start = Clock::now();
  const Clock::time_point part_end =
      part_bound
          ? after(start, params.part_timeout_s + margin(params.part_timeout_s))
          : Clock::time_point::max();
  const double face_limit =
      face_bound ? params.face_timeout_s + margin(params.face_timeout_s) : 0;
  const pid_t self = getpid();
  size_t next = 0;
  while (next < jobs.size()) {
    ExactParams child_params = params;
    if (part_bound) {
      const double left =
          params.part_timeout_s - seconds_between(start, Clock::now());
      if (left <= 0) {
        for (; next < jobs.size(); ++next) out[next].timed_out = true;
        break;
      }
      child_params.part_timeout_s = left;
    }
    int fds[2];
    if (pipe(fds) != 0) {
      run_in_process(part, direction, child_params, jobs, next, out);
      return out;
    }
    std::fflush(nullptr);  // nothing buffered is written twice
    const pid_t pid = fork();
    if (pid < 0) {
      close(fds[0]);
      close(fds[1]);
      run_in_process(part, direction, child_params, jobs, next, out);
      return out;
    }
    if (pid == 0) {
      close(fds[0]);
      child_main(fds[1], part, direction, child_params, jobs, next, self);
    }
    close(fds[1]);
    ++st.children;
    std::string buffer;
    Clock::time_point face_start = Clock::now();
    for (;;) {
      const Clock::time_point deadline =
          face_bound ? std::min(part_end, after(face_start, face_limit))
                     : part_end;
      const double wait_s = seconds_between(Clock::now(), deadline);
      pollfd p{fds[0], POLLIN, 0};
      const int ready =
          wait_s <= 0 ? 0 : poll(&p, 1, static_cast<int>(wait_s * 1000.0) + 1);
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {
        if (Clock::now() < deadline) continue;
        // Past the hard budget: the face keeps the rays' result.
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        out[next].timed_out = true;
        out[next].error = "killed past the hard budget";
        out[next].ms = 1000.0 * seconds_between(face_start, Clock::now());
        ++st.killed;
        ++next;
        break;
      }
      char chunk[65536];
      const ssize_t n = read(fds[0], chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        int status = 0;
        waitpid(pid, &status, 0);
        if (next < jobs.size()) {
          out[next].failed = true;
          out[next].error = death_of(status);
          out[next].ms = 1000.0 * seconds_between(face_start, Clock::now());
          ++st.crashed;
          ++next;
        }
        break;
      }
      buffer.append(chunk, static_cast<size_t>(n));
      size_t used = 0;
      while (buffer.size() - used >= sizeof(uint32_t)) {
        uint32_t length = 0;
        std::memcpy(&length, buffer.data() + used, sizeof length);
        if (length < 2 * sizeof(uint32_t)) {  // cannot be: drop the rest
          used = buffer.size();
          break;
        }
        if (buffer.size() - used < length) break;
        uint32_t job = 0;
        ExactFaceResult r;
        if (decode(buffer.data() + used, length, job, r) && job < jobs.size()) {
          out[job] = std::move(r);
          next = job + 1;
        }
        used += length;
        face_start = Clock::now();
      }
      buffer.erase(0, used);
    }
    close(fds[0]);
  }
  return out;
}

}  // namespace demold
