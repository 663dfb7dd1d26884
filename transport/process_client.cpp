#include "transport/process_client.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <string.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string_view>
#include <thread>

#include "core/errors.h"
#include "transport/fork_server_client.h"
#include "transport/internal/child_process.h"
#include "transport/internal/spawn_thread.h"
#include "transport/out_of_process.h"
#include "transport/sandbox_limits.h"

extern char** environ;

namespace lblcheck {
namespace {

std::string signal_text(int sig) {
  std::string text = "signal " + std::to_string(sig);
  const char* abbrev = sigabbrev_np(sig);
  const char* description = strsignal(sig);
  if (abbrev != nullptr) {
    text += std::string(" (SIG") + abbrev;
    if (description != nullptr) {
      text += std::string(", ") + description;
    }
    text += ")";
  }
  return text;
}

// What the plugin sandbox's signals mean (transport/sandbox.h).
std::string sandbox_hint(int sig) {
  switch (sig) {
    case SIGSYS:
      return ": SANDBOX_VIOLATION, the estimator made a system call its sandbox denies (named "
             "on the plugin host's stderr)";
    case SIGXCPU:
      return ": a create, reset or fix call used more CPU time than the sandbox allows "
             "(cpu_s_per_call in $LBLCHECK_SANDBOX)";
    case SIGXFSZ:
      return ": the estimator wrote a file larger than the sandbox allows (file_size_mib in "
             "$LBLCHECK_SANDBOX)";
    default:
      return {};
  }
}

bool is_executable(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

std::string find_plugin_host() {
  constexpr const char* kName = "lblcheck-plugin-host";
  std::string looked;
  if (const char* env = std::getenv("LBLCHECK_PLUGIN_HOST"); env != nullptr && *env != '\0') {
    if (is_executable(env)) {
      return env;
    }
    throw SetupError(std::string("LBLCHECK_PLUGIN_HOST=") + env + " is not an executable file");
  }
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::string beside = (self.parent_path() / kName).string();
    if (is_executable(beside)) {
      return beside;
    }
    looked += beside;
  }
#ifdef LBLCHECK_PLUGIN_HOST_BUILD_PATH
  if (is_executable(LBLCHECK_PLUGIN_HOST_BUILD_PATH)) {
    return LBLCHECK_PLUGIN_HOST_BUILD_PATH;
  }
  looked += std::string(looked.empty() ? "" : ", ") + LBLCHECK_PLUGIN_HOST_BUILD_PATH;
#endif
  throw SetupError(std::string("cannot find ") + kName + " (looked in: " + looked +
                   "); set LBLCHECK_PLUGIN_HOST, or use --in-process");
}

namespace wire {

void ignore_sigpipe_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction current {};
    sigaction(SIGPIPE, nullptr, &current);
    if (current.sa_handler == SIG_DFL) {
      signal(SIGPIPE, SIG_IGN);
    }
  });
}

void ChildPipes::close_child_ends() {
  for (int* fd : {&child_stdin, &child_stdout}) {
    if (*fd >= 0) {
      close(*fd);
    }
    *fd = -1;
  }
}

void ChildPipes::close_all() {
  close_child_ends();
  for (int* fd : {&to_child, &from_child}) {
    if (*fd >= 0) {
      close(*fd);
    }
    *fd = -1;
  }
}

ChildPipes make_child_pipes(const std::string& role) {
  int to_child[2];
  int from_child[2];
  if (pipe2(to_child, O_CLOEXEC) != 0) {
    throw SetupError(role + ": pipe: " + strerror(errno));
  }
  if (pipe2(from_child, O_CLOEXEC) != 0) {
    const int err = errno;
    close(to_child[0]);
    close(to_child[1]);
    throw SetupError(role + ": pipe: " + strerror(err));
  }
  return ChildPipes{to_child[0], to_child[1], from_child[0], from_child[1]};
}

pid_t spawn_child(const std::vector<std::string>& argv, int stdin_fd, int stdout_fd,
                  const std::string& role) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, stdin_fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, stdout_fd, STDOUT_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Own session and process group: a hang is ended with one kill of the
  // whole group (the shell of exec: and whatever it started), and the
  // terminal's Ctrl-C reaches the harness only, which then ends it.
  // SIGPIPE is ignored here, and ignored dispositions survive exec: give the
  // child the default back, and an empty signal mask.
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigset_t empty;
  sigemptyset(&empty);
  posix_spawnattr_setsigmask(&attr, &empty);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETSID | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) {
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  pid_t pid = -1;
  int rc = 0;
  run_on_spawn_thread(
      [&] { rc = posix_spawn(&pid, args[0], &actions, &attr, args.data(), environ); });
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw SetupError("cannot start the " + role + " " + argv[0] + ": " + strerror(rc));
  }
  return pid;
}

std::string describe_wait_status(int wait_status, const std::string& role, bool shell) {
  if (wait_status == -1) {
    return "the " + role + " ended (exit status unknown)";
  }
  if (WIFSIGNALED(wait_status)) {
    std::string text = "the " + role + " was killed by " + signal_text(WTERMSIG(wait_status));
    if (!shell) {
      text += sandbox_hint(WTERMSIG(wait_status));
    }
    return text;
  }
  const int code = WEXITSTATUS(wait_status);
  std::string text = "the " + role + " exited with status " + std::to_string(code);
  if (shell && code == 127) {
    text += " (command not found)";
  }
  if (shell && code == 126) {
    text += " (command not executable)";
  }
  if (shell && code > 128 && code < 128 + 65) {
    text += " (the shell reports its command was killed by " + signal_text(code - 128) + ")";
  }
  return text;
}

bool ended_by_sandbox_signal(int wait_status) {
  return wait_status != -1 && WIFSIGNALED(wait_status) && WTERMSIG(wait_status) == SIGSYS;
}

void ChildLink::close_pipes() {
  for (int* fd : {&to_child_fd_, &from_child_fd_}) {
    if (*fd >= 0) {
      close(*fd);
    }
    *fd = -1;
  }
}

std::string ChildLink::closed_reason() {
  // The child closed its output: usually it is dying. Give it a moment.
  if (reap_within(2.0)) {
    return describe_wait_status(wait_status_, role_, shell_);
  }
  kill_and_reap();
  return "the " + role_ + " closed its output but kept running (killed)";
}

void ChildLink::close_gracefully() {
  if (to_child_fd_ >= 0) {
    close(to_child_fd_);  // EOF: the child ends its session
  }
  to_child_fd_ = -1;
  reap_within(1.0);
  kill_and_reap();
}

bool ChildLink::ended_by_sandbox() const {
  // Only the plugin host has a sandbox (an exec: command's SIGSYS is its own).
  return !shell_ && reaped_ && ended_by_sandbox_signal(wait_status_);
}

ProcessLink::ProcessLink(const std::vector<std::string>& argv, std::string role, bool shell)
    : ChildLink(std::move(role), shell) {
  ignore_sigpipe_once();
  ChildPipes pipes = make_child_pipes(role_);
  try {
    pid_ = spawn_child(argv, pipes.child_stdin, pipes.child_stdout, role_);
  } catch (...) {
    pipes.close_all();
    throw;
  }
  pipes.close_child_ends();
  to_child_fd_ = pipes.to_child;
  from_child_fd_ = pipes.from_child;
  pidfd_ = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));  // -1 on old kernels: EOF only
}

ProcessLink::~ProcessLink() {
  close_pipes();
  kill_and_reap();
  if (pidfd_ >= 0) {
    close(pidfd_);
  }
}

bool ProcessLink::reap_within(double timeout_s) {
  if (reaped_) {
    return true;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto pause = std::chrono::microseconds(100);
  for (;;) {
    // Seen ended but not reaped (WNOWAIT): its group id is still reserved,
    // so the processes it forked are killed with it before it is reaped.
    siginfo_t info{};
    const int rc = waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT);
    if (rc == 0 && info.si_pid == pid_) {
      kill_and_reap();
      return true;
    }
    if (rc < 0 && errno == ECHILD) {
      wait_status_ = -1;  // reaped by someone else (SIGCHLD ignored)
      reaped_ = true;
      return true;
    }
    if (rc < 0 && errno != EINTR) {
      return false;
    }
    if (std::chrono::steady_clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
}

void ProcessLink::kill_and_reap() {
  if (pid_ <= 0) {
    return;
  }
  // The group may hold the shell's or the plugin's children even when the
  // leader is gone; the leader is not reaped yet, so its group id cannot
  // have been reused.
  if (!reaped_) {
    kill(-pid_, SIGKILL);
  }
  while (!reaped_) {
    const pid_t rc = waitpid(pid_, &wait_status_, 0);
    if (rc == pid_ || (rc < 0 && errno != EINTR)) {
      if (rc < 0) {
        wait_status_ = -1;
      }
      reaped_ = true;
    }
  }
}

WireLinkOpener process_opener(std::vector<std::string> argv, std::string role, bool shell) {
  return [argv = std::move(argv), role = std::move(role), shell]() -> std::unique_ptr<WireLink> {
    return std::make_unique<ProcessLink>(argv, role, shell);
  };
}

}  // namespace wire

std::unique_ptr<EstimatorClient> open_isolated_plugin(const std::string& path,
                                                      const EstimatorOptions& options) {
  wire::WireClientSettings settings;
  settings.spec = path;
  // The plugin is untrusted code: the host sandboxes it (transport/sandbox.h).
  // "--" so that a plugin path starting with '-' is not read as an option.
  const SandboxLimits limits = sandbox_limits_for_harness();
  std::vector<std::string> host_argv = {find_plugin_host(), "--sandbox",
                                        format_sandbox_spec(limits), "--", path};
  // Sessions are forks of one waiting host, unless the user asks for a new
  // process each ($LBLCHECK_FORK_SERVER=0, to trace or debug one host).
  const char* fork_server = std::getenv("LBLCHECK_FORK_SERVER");
  settings.open_link = fork_server != nullptr && std::string_view(fork_server) == "0"
                           ? wire::process_opener(std::move(host_argv), "plugin host", false)
                           : wire::fork_server_opener(std::move(host_argv), "plugin host");
  settings.options = options;
  settings.start_spare = true;
  return std::make_unique<wire::WireClient>(std::move(settings));
}

std::unique_ptr<EstimatorClient> open_exec_estimator(const std::string& command,
                                                     const EstimatorOptions& options) {
  wire::WireClientSettings settings;
  settings.spec = "exec:" + command;
  settings.open_link = wire::process_opener({"/bin/sh", "-c", command}, "command", true);
  settings.options = options;
  settings.start_spare = true;
  return std::make_unique<wire::WireClient>(std::move(settings));
}

}  // namespace lblcheck
