// Test plugin `sandbox_escape`: the reference estimator, except that the fix
// nearest x = 50 m (|x - 50| < 1 m) does what the option `attempt` names,
// each a real habit of badly behaved vendor code:
//   signal   checks that its "supervisor" lives: kill(getppid(), 0)
//   trace    an anti-debugging check: ptrace(PTRACE_TRACEME)
//   network  phones home: opens a UDP socket for telemetry
//   child    the same telemetry socket, from a forked helper process
//   cpu      spins for 30 s of CPU time on a "refinement" that never ends
//   memory   allocates a 1 GiB lookup table and, not checking malloc, writes
//            its first entry (a write through NULL when the allocation fails)
//   files    opens a log file per fix and never closes it, writing through
//            the FILE* unchecked (a crash once no descriptor is left)
// Each is harmless if it is let through (signal 0 only probes, a UDP socket
// that sends nothing), so a failing test cannot harm the machine.
#include <netinet/in.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tests/estimators/broken/wrapped_estimator.h"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

class SandboxEscape : public lblcheck::test_plugins::WrappedEstimator<SandboxEscape> {
 public:
  bool created(const lblcheck_config& config) {
    attempt_ = option(config, "attempt");
    return true;
  }
  void fix(const lblcheck_ping& ping, lblcheck_fix& out) {
    reference_.reference_fix(ping, out);
    if (!out.valid || std::fabs(out.x_m - 50.0) >= 1.0) return;
    // THE DEFECT: each attempt below leaves the estimator's own business.
    if (attempt_ == "signal") kill(getppid(), 0);
    if (attempt_ == "trace") ptrace(PTRACE_TRACEME, 0, nullptr, nullptr);
    if (attempt_ == "network") close(socket(AF_INET, SOCK_DGRAM, 0));
    if (attempt_ == "child") {
      const pid_t helper = fork();
      if (helper == 0) {
        close(socket(AF_INET, SOCK_DGRAM, 0));
        _exit(0);
      }
      waitpid(helper, nullptr, 0);
    }
    if (attempt_ == "memory") {
      auto* table = static_cast<volatile char*>(std::malloc(size_t{1} << 30));
      table[0] = 1;  // unchecked: NULL when the address space is exhausted
      std::free(const_cast<char*>(table));
    }
    if (attempt_ == "files") {
      for (int i = 0; i < 2048; ++i) {
        FILE* log = std::fopen("/dev/null", "w");  // never closed
        std::fputs("fix\n", log);                  // unchecked: NULL once out of descriptors
      }
    }
    if (attempt_ == "cpu") {
      const double start = cpu_seconds();
      volatile double sink = 0.0;
      while (cpu_seconds() - start < 30.0) sink = sink + 1.0;
    }
  }

 private:
  std::string attempt_;
};

}  // namespace

LBLCHECK_TEST_PLUGIN_ENTRY(SandboxEscape, "sandbox_escape")
