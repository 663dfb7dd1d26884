#include "transport/internal/sandbox.h"
#include "core/sanitizer_build.h"

#include <errno.h>
#include <pthread.h>
#include <seccomp.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace lblcheck {
namespace {

// si_code of a SIGSYS from a seccomp filter (the kernel's SYS_SECCOMP, which
// glibc's headers do not export).
constexpr int kSigsysFromSeccomp = 1;

// Written by the SIGSYS handler (async-signal-safe: fixed texts only).
pid_t g_host_pid = 0;
struct DeniedCall {
  int number = 0;
  char text[160] = {};
};
DeniedCall g_denied[32];
int g_denied_count = 0;

void note_denied(int number, const char* name, const char* why) {
  for (int i = 0; i < g_denied_count; ++i) {
    if (g_denied[i].number == number) return;
  }
  if (g_denied_count == static_cast<int>(sizeof g_denied / sizeof g_denied[0])) return;
  DeniedCall& d = g_denied[g_denied_count++];
  d.number = number;
  std::snprintf(d.text, sizeof d.text,
                "lblcheck-plugin-host: SANDBOX_VIOLATION: the estimator called %s (%s)\n", name,
                why);
}

void write_text(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

// A denied call in the host itself: say which, and die of SIGSYS (the
// handler was reset on entry, and the signal is delivered when it returns).
// In a process the plugin forked: tell the host, which then dies the same way.
void on_sigsys(int, siginfo_t* info, void*) {
  if (info->si_code == kSigsysFromSeccomp) {
    const char* text = "lblcheck-plugin-host: SANDBOX_VIOLATION: a denied system call\n";
    for (int i = 0; i < g_denied_count; ++i) {
      if (g_denied[i].number == info->si_syscall) text = g_denied[i].text;
    }
    write_text(text);
  }
  if (::getpid() != g_host_pid) {
    ::kill(g_host_pid, SIGSYS);
    ::_exit(128 + SIGSYS);
  }
  ::syscall(SYS_tgkill, g_host_pid, ::gettid(), SIGSYS);
}

// Processes the plugin forks end with their parent, as the host ends with
// the harness: nothing it starts outlives the run.
void child_dies_with_parent() {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
}

std::string limit(int resource, uint64_t value, uint64_t unit, const char* name) {
  if (value == 0) return {};
  rlimit current{};
  ::getrlimit(resource, &current);
  const rlim_t wanted = static_cast<rlim_t>(value * unit);
  rlimit next{};
  next.rlim_max = current.rlim_max == RLIM_INFINITY ? wanted : std::min(current.rlim_max, wanted);
  next.rlim_cur = next.rlim_max;
  if (::setrlimit(resource, &next) != 0) {
    return std::string("cannot limit ") + name + ": " + std::strerror(errno);
  }
  return {};
}

class Filter {
 public:
  Filter() : ctx_(seccomp_init(SCMP_ACT_ALLOW)) {}
  ~Filter() { seccomp_release(ctx_); }
  Filter(const Filter&) = delete;
  Filter& operator=(const Filter&) = delete;

  // Denies `name` (when the comparisons hold, if any).
  void deny(const char* name, const char* why, std::vector<scmp_arg_cmp> when = {}) {
    const int number = seccomp_syscall_resolve_name(name);
    if (number == __NR_SCMP_ERROR) return;  // not on this architecture
    note_denied(number, name, why);
    const int rc = seccomp_rule_add_array(ctx_, SCMP_ACT_TRAP, number,
                                          static_cast<unsigned>(when.size()), when.data());
    if (rc != 0 && error_.empty())
      error_ = std::string("seccomp rule for ") + name + ": " + std::strerror(-rc);
  }
  std::string load() {
    if (!error_.empty()) return error_;
    seccomp_attr_set(ctx_, SCMP_FLTATR_CTL_TSYNC, 1);
    const int rc = seccomp_load(ctx_);
    return rc == 0 ? std::string() : std::string("seccomp_load: ") + std::strerror(-rc);
  }

 private:
  scmp_filter_ctx ctx_;
  std::string error_;
};

std::string install_filter(const SandboxLimits& limits) {
  Filter filter;
  const auto me = static_cast<scmp_datum_t>(g_host_pid);
  const char* signal_why = "signalling a process other than itself";
  for (const char* call : {"kill", "tgkill", "rt_sigqueueinfo", "rt_tgsigqueueinfo"}) {
    filter.deny(call, signal_why, {SCMP_A0(SCMP_CMP_NE, me)});
  }
  for (const char* call : {"tkill", "pidfd_send_signal"}) filter.deny(call, signal_why);
  const char* trace_why = "tracing or reading another process";
#if !defined(LBLCHECK_ADDRESS_SANITIZER)
  // LeakSanitizer traces its own process at exit: sanitized builds allow it.
  filter.deny("ptrace", trace_why);
#endif
  for (const char* call : {"process_vm_readv", "process_vm_writev", "pidfd_getfd"}) {
    filter.deny(call, trace_why);
  }
  for (const char* call : {"setsid", "setpgid"}) {
    filter.deny(call, "leaving its session or process group");
  }
  filter.deny("rt_sigaction", "taking over SIGSYS, which records violations",
              {SCMP_A0(SCMP_CMP_EQ, SIGSYS)});
  if (!limits.network) {
    for (int family : {AF_INET, AF_INET6, AF_PACKET}) {
      filter.deny("socket", "the network (allow it with network=1 in $LBLCHECK_SANDBOX)",
                  {SCMP_A0(SCMP_CMP_EQ, static_cast<scmp_datum_t>(family))});
    }
  }
  return filter.load();
}

double cpu_seconds_used() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void arm_cpu_budget(uint64_t cpu_s) {
  if (cpu_s == 0) return;
  rlimit current{};
  ::getrlimit(RLIMIT_CPU, &current);
  rlimit next = current;
  next.rlim_cur = static_cast<rlim_t>(std::ceil(cpu_seconds_used())) + cpu_s;
  if (current.rlim_max != RLIM_INFINITY) next.rlim_cur = std::min(next.rlim_cur, current.rlim_max);
  ::setrlimit(RLIMIT_CPU, &next);
}

class CpuBudgetClient final : public EstimatorClient {
 public:
  CpuBudgetClient(std::unique_ptr<EstimatorClient> inner, uint64_t cpu_s)
      : inner_(std::move(inner)), cpu_s_(cpu_s) {}
  void configure(const LblConfig& config) override {
    arm_cpu_budget(cpu_s_);
    inner_->configure(config);
  }
  void reset() override {
    arm_cpu_budget(cpu_s_);
    inner_->reset();
  }
  FixOutcome fix(const Ping& ping) override {
    arm_cpu_budget(cpu_s_);
    return inner_->fix(ping);
  }
  std::string describe() const override { return inner_->describe(); }
  EstimatorIdentity identity() const override { return inner_->identity(); }
  EstimatorCapabilities capabilities() const override { return inner_->capabilities(); }

 private:
  std::unique_ptr<EstimatorClient> inner_;
  uint64_t cpu_s_;
};

}  // namespace

std::string enter_sandbox(const SandboxLimits& limits) {
  if (!limits.enabled) return {};
  g_host_pid = ::getpid();
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (limits.harness_pid != 0 && ::getppid() != limits.harness_pid) {
    return "the harness (process " + std::to_string(limits.harness_pid) + ") has already ended";
  }
  ::pthread_atfork(nullptr, nullptr, child_dies_with_parent);
  constexpr uint64_t kMiB = 1024 * 1024;
  std::string why;
#if !defined(LBLCHECK_ADDRESS_SANITIZER)
  // AddressSanitizer reserves terabytes of address space: sanitized builds
  // leave it unlimited.
  why += limit(RLIMIT_AS, limits.address_space_mib, kMiB, "the address space");
#endif
  why += limit(RLIMIT_NOFILE, limits.open_files, 1, "open files");
  why += limit(RLIMIT_NPROC, limits.processes, 1, "processes");
  why += limit(RLIMIT_FSIZE, limits.file_size_mib, kMiB, "the file size");
  if (!why.empty()) return why;
  struct sigaction action {};
  action.sa_sigaction = on_sigsys;
  action.sa_flags = SA_SIGINFO | SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  if (::sigaction(SIGSYS, &action, nullptr) != 0) return "cannot handle SIGSYS";
  return install_filter(limits);
}

std::unique_ptr<EstimatorClient> with_cpu_budget(std::unique_ptr<EstimatorClient> inner,
                                                 uint64_t cpu_s_per_call) {
  if (cpu_s_per_call == 0) return inner;
  return std::make_unique<CpuBudgetClient>(std::move(inner), cpu_s_per_call);
}

}  // namespace lblcheck
