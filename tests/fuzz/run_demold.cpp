#include "run_demold.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

namespace demold::fuzz {

RunResult run_demold(const std::string& exe,
                     const std::vector<std::string>& args,
                     const std::string& json_path, double kill_after_s) {
  RunResult r;
  char err_name[] = "/tmp/demold-fuzz-err-XXXXXX";
  const int err_fd = mkstemp(err_name);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_RDWR);
    dup2(null, 0);
    dup2(null, 1);
    dup2(err_fd, 2);
    std::vector<std::string> words{exe};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(err_fd);
  int status = 0;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    if (!r.killed_by_backstop && elapsed > kill_after_s) {
      kill(pid, SIGKILL);
      r.killed_by_backstop = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  {
    std::ifstream err(err_name);
    for (std::string line; std::getline(err, line);)
      if (!line.empty()) r.last_error_line = line;
  }
  std::remove(err_name);
  if (!json_path.empty() && r.exit_code == 0) {
    std::ifstream in(json_path);
    try {
      nlohmann::json j;
      in >> j;
      r.json_valid = j.contains("solids") && j["solids"].is_array();
    } catch (const std::exception&) {
      r.json_valid = false;
    }
  }
  return r;
}

std::string verdict(const RunResult& r, double limit_s) {
  if (r.killed_by_backstop || r.wall_s > limit_s + 5) return "BAD:overrun";
  if (r.signal != 0) return "BAD:signal";
  if (r.exit_code == 0) return r.json_valid ? "ok" : "BAD:json";
  if (r.exit_code == 1) return "BAD:internal";
  if (r.exit_code < 2 || r.exit_code > 10) return "BAD:message";
  if (r.last_error_line.rfind("demold: error: ", 0) != 0) return "BAD:message";
  return "error";
}

}  // namespace demold::fuzz
