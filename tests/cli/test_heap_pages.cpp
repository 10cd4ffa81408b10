// back_heap_with_huge_pages: the reservation lies at the heap's top, the
// next blocks come from it, the kernel holds the advice, and a cap on the
// address space or the opt-out variable shrink or stop it. Each case runs in
// a fresh process (this binary again, filtered to the test): the call
// changes malloc's settings for good, and it needs a heap as demold's is
// when main calls it. A child forked after other tests (real parts loaded,
// 100 MB of free chunks in the heap) found a free chunk for its block, and
// the heap did not grow.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "heap_pages.hpp"

namespace {

using demold::back_heap_with_huge_pages;
using demold::HeapPagesParams;
using demold::HeapPagesResult;

bool kernel_has_huge_pages() {
  return std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled").good();
}

constexpr const char* kCaseVariable = "DEMOLD_TEST_HEAP_PAGES_CASE";

// Runs `body` at the start of a fresh process: this test binary, run again
// on the current test alone with `key` in kCaseVariable, where this call
// runs `body` and exits with its value. Returns that exit code. In such a
// process, the calls for the test's other keys return -1 and run nothing.
int in_fresh_process(const std::string& key, const std::function<int()>& body) {
  const testing::TestInfo* test =
      testing::UnitTest::GetInstance()->current_test_info();
  const std::string name =
      std::string(test->test_suite_name()) + "." + test->name();
  const std::string full = name + "/" + key;
  if (const char* chosen = std::getenv(kCaseVariable)) {
    if (full != chosen) return -1;
    _exit(body());
  }
  const pid_t pid = fork();
  if (pid == 0) {
    setenv(kCaseVariable, full.c_str(), 1);
    const std::string filter = "--gtest_filter=" + name;
    execl("/proc/self/exe", "/proc/self/exe", filter.c_str(),
          static_cast<char*>(nullptr));
    _exit(99);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

// The VmFlags of the mapping that holds `address` ("" if none).
std::string vm_flags_at(uintptr_t address) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= address && address < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line;
  }
  return "";
}

TEST(HeapPages, ReservesTheHeapTopAndAdvisesIt) {
  if (!kernel_has_huge_pages()) GTEST_SKIP() << "no transparent huge pages";
  const int code = in_fresh_process("", [] {
    unsetenv("DEMOLD_NO_HUGE_PAGES");
    const HeapPagesParams params;
    const HeapPagesResult r = back_heap_with_huge_pages(params);
    if (!r.advised()) return 1;
    if (r.end - r.begin < params.reserve_bytes / 2) return 2;
    if (r.end - r.begin > 2 * params.reserve_bytes) return 3;
    // A block over glibc's default mmap threshold and under ours comes from
    // the reservation (which starts up to a huge page before the advised
    // range: that is aligned).
    const size_t size = size_t{8} << 20;
    void* block = std::malloc(size);
    const auto at = reinterpret_cast<uintptr_t>(block);
    if (at + size <= r.begin || at + size > r.end) return 4;
    std::free(block);
    // "hg": the mapping is advised for huge pages.
    if (vm_flags_at(r.begin + 4096).find(" hg") == std::string::npos) return 5;
    return 0;
  });
  EXPECT_EQ(code, 0);
}

TEST(HeapPages, ACapOnTheAddressSpaceCutsTheReservation) {
  if (!kernel_has_huge_pages()) GTEST_SKIP() << "no transparent huge pages";
  const int code = in_fresh_process("", [] {
    unsetenv("DEMOLD_NO_HUGE_PAGES");
    // The cap: what the process maps now plus 1 GiB, an eighth of which is
    // below the default reservation once the test binary's libraries count.
    std::ifstream status("/proc/self/status");
    std::string line;
    size_t vm_kb = 0;
    while (std::getline(status, line))
      if (line.rfind("VmSize:", 0) == 0) vm_kb = std::stoul(line.substr(7));
    const size_t cap = (vm_kb << 10) + (size_t{1} << 30);
    rlimit lim;
    lim.rlim_cur = lim.rlim_max = cap;
    if (setrlimit(RLIMIT_AS, &lim) != 0) return 1;
    HeapPagesParams params;
    params.reserve_bytes = size_t{4} << 30;
    const HeapPagesResult r = back_heap_with_huge_pages(params);
    if (!r.advised()) return 2;
    if (r.end - r.begin > cap / 8) return 3;
    if (r.end - r.begin < cap / 16) return 4;
    return 0;
  });
  EXPECT_EQ(code, 0);
}

TEST(HeapPages, TheVariableTurnsItOffUnlessEmptyOrZero) {
  if (!kernel_has_huge_pages()) GTEST_SKIP() << "no transparent huge pages";
  auto advised_with = [](const char* value) {
    return in_fresh_process(value, [value] {
      setenv("DEMOLD_NO_HUGE_PAGES", value, 1);
      return back_heap_with_huge_pages().advised() ? 1 : 0;
    });
  };
  EXPECT_EQ(advised_with("1"), 0);
  EXPECT_EQ(advised_with("yes"), 0);
  EXPECT_EQ(advised_with("0"), 1);
  EXPECT_EQ(advised_with(""), 1);
}

}  // namespace
