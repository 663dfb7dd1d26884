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
#include <thread>

#include "core/errors.h"
#include "transport/internal/spawn_thread.h"
#include "transport/out_of_process.h"
#include "transport/sandbox_limits.h"

extern char** environ;

namespace lblcheck {
namespace {

// The harness writes to children that may die at any moment: a vanished
// reader must be an EPIPE status, never a SIGPIPE that kills the harness.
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

ProcessLink::ProcessLink(const std::vector<std::string>& argv, std::string role, bool shell)
    : role_(std::move(role)), shell_(shell) {
  ignore_sigpipe_once();
  int to_child[2];
  int from_child[2];
  if (pipe2(to_child, O_CLOEXEC) != 0) {
    throw SetupError(role_ + ": pipe: " + strerror(errno));
  }
  if (pipe2(from_child, O_CLOEXEC) != 0) {
    const int err = errno;
    close(to_child[0]);
    close(to_child[1]);
    throw SetupError(role_ + ": pipe: " + strerror(err));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_child[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, from_child[1], STDOUT_FILENO);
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
  int rc = 0;
  run_on_spawn_thread(
      [&] { rc = posix_spawn(&pid_, args[0], &actions, &attr, args.data(), environ); });
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(to_child[0]);
  close(from_child[1]);
  if (rc != 0) {
    close(to_child[1]);
    close(from_child[0]);
    throw SetupError("cannot start the " + role_ + " " + argv[0] + ": " + strerror(rc));
  }
  to_child_fd_ = to_child[1];
  from_child_fd_ = from_child[0];
  pidfd_ = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));  // -1 on old kernels: EOF only
}

ProcessLink::~ProcessLink() {
  if (to_child_fd_ >= 0) {
    close(to_child_fd_);
  }
  if (from_child_fd_ >= 0) {
    close(from_child_fd_);
  }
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
      if (rc < 0) wait_status_ = -1;
      reaped_ = true;
    }
  }
}

bool ProcessLink::ended_by_sandbox() const {
  // Only the plugin host has a sandbox (an exec: command's SIGSYS is its own).
  return !shell_ && reaped_ && wait_status_ != -1 && WIFSIGNALED(wait_status_) &&
         WTERMSIG(wait_status_) == SIGSYS;
}

std::string ProcessLink::describe_status() const {
  if (wait_status_ == -1) {
    return "the " + role_ + " ended (exit status unknown)";
  }
  if (WIFSIGNALED(wait_status_)) {
    std::string text = "the " + role_ + " was killed by " + signal_text(WTERMSIG(wait_status_));
    if (!shell_) text += sandbox_hint(WTERMSIG(wait_status_));
    return text;
  }
  const int code = WEXITSTATUS(wait_status_);
  std::string text = "the " + role_ + " exited with status " + std::to_string(code);
  if (shell_ && code == 127) {
    text += " (command not found)";
  }
  if (shell_ && code == 126) {
    text += " (command not executable)";
  }
  if (shell_ && code > 128 && code < 128 + 65) {
    text += " (the shell reports its command was killed by " + signal_text(code - 128) + ")";
  }
  return text;
}

std::string ProcessLink::closed_reason() {
  // The child closed its output: usually it is dying. Give it a moment.
  if (reap_within(2.0)) {
    return describe_status();
  }
  kill_and_reap();
  return "the " + role_ + " closed its output but kept running (killed)";
}

void ProcessLink::close_gracefully() {
  if (to_child_fd_ >= 0) {
    close(to_child_fd_);  // EOF: the child ends its session
  }
  to_child_fd_ = -1;
  reap_within(1.0);
  kill_and_reap();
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
  settings.open_link = wire::process_opener(
      {find_plugin_host(), "--sandbox", format_sandbox_spec(limits), "--", path}, "plugin host",
      false);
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
