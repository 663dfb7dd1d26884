#include "transport/fork_server_client.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "core/errors.h"
#include "transport/internal/child_process.h"
#include "transport/internal/fork_server_protocol.h"
#include "transport/process_client.h"

namespace lblcheck::wire {
namespace {

using fork_server::Kind;
using fork_server::Message;

// How long a session start may take before the server is deemed stuck, and
// how long a killed session may take to be reported reaped.
constexpr double kStartReply_s = 10.0;
constexpr double kKilledReaped_s = 10.0;
// The longest one poll of the channel lasts, so that a waiter whose message
// another thread read sees it soon.
constexpr auto kPollSlice = std::chrono::milliseconds(50);

using SteadyClock = std::chrono::steady_clock;

SteadyClock::time_point after(double seconds) {
  return SteadyClock::now() +
         std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(seconds));
}

// What the server answered to one start request.
struct Started {
  pid_t pid = -1;  // -1: not started (why says why)
  int pidfd = -1;
  std::string why;
};

// One waiting host and its control channel; shared by the opener and every
// link it made, so it lives until the last of them is gone.
class ForkServer {
 public:
  ForkServer(const std::vector<std::string>& host_argv, std::string role) : role_(std::move(role)) {
    ignore_sigpipe_once();
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair) != 0) {
      throw SetupError(role_ + ": socketpair: " + strerror(errno));
    }
    std::vector<std::string> argv = host_argv;
    argv.insert(argv.begin() + 1, fork_server::kOption);
    try {
      pid_ = spawn_child(argv, pair[1], STDERR_FILENO, role_);
    } catch (...) {
      ::close(pair[0]);
      ::close(pair[1]);
      throw;
    }
    ::close(pair[1]);
    control_fd_ = pair[0];
  }

  ~ForkServer() {
    // Its end of input: it kills and reaps what sessions remain, and ends.
    ::close(control_fd_);
    const auto deadline = after(2.0);
    int status = 0;
    for (;;) {
      const pid_t rc = ::waitpid(pid_, &status, WNOHANG);
      if (rc == pid_ || (rc < 0 && errno != EINTR)) {
        return;
      }
      if (SteadyClock::now() >= deadline) {
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (!server_reaped_) {
      ::kill(pid_, SIGKILL);
    }
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  ForkServer(const ForkServer&) = delete;
  ForkServer& operator=(const ForkServer&) = delete;

  bool ended() {
    std::lock_guard lock(mutex_);
    return ended_;
  }

  // Asks for a session on `pipes` (their child ends are closed here) and
  // returns its ticket at once: the server forks while the harness goes on,
  // and await_started() collects the answer. Throws SetupError when the
  // server is gone (ended() is then true, and the opener starts another).
  uint64_t request_session(ChildPipes& pipes) {
    std::lock_guard lock(mutex_);  // tickets follow the order of the requests
    const bool sent = !ended_ && fork_server::send_message(control_fd_, Message{Kind::kStart, 0, 0},
                                                           {pipes.child_stdin, pipes.child_stdout});
    pipes.close_child_ends();
    if (!sent) {
      ended_ = true;
      throw SetupError("the " + role_ + "'s fork server has ended" + exit_text());
    }
    return next_request_++;
  }

  Started await_started(uint64_t ticket) {
    const auto deadline = after(kStartReply_s);
    std::unique_lock lock(mutex_);
    for (;;) {
      if (const auto it = answers_.find(ticket); it != answers_.end()) {
        Started started = std::move(it->second);
        answers_.erase(it);
        return started;
      }
      if (ended_) {
        return Started{
            -1, -1,
            "the " + role_ + "'s fork server ended before it started the session" + exit_text()};
      }
      if (SteadyClock::now() >= deadline) {
        ended_ = true;  // stuck: the opener starts another; this one is killed with its last link
        if (!server_reaped_) {
          ::kill(pid_, SIGKILL);
        }
        return Started{-1, -1,
                       "the " + role_ + "'s fork server did not start a session within " +
                           std::to_string(static_cast<int>(kStartReply_s)) + " s"};
      }
      pump(lock, deadline);
    }
  }

  void kill_session(pid_t pid) {
    fork_server::send_message(control_fd_, Message{Kind::kKill, pid, 0});
  }

  // The session's wait status once the server has reaped it; -1 when the
  // server is gone (the session then died with it); nullopt on timeout.
  std::optional<int> wait_status(pid_t pid, double timeout_s) {
    const auto deadline = after(timeout_s);
    std::unique_lock lock(mutex_);
    for (;;) {
      if (const auto it = statuses_.find(pid); it != statuses_.end()) {
        const int status = it->second;
        statuses_.erase(it);
        return status;
      }
      if (ended_) {
        return -1;
      }
      if (SteadyClock::now() >= deadline) {
        return std::nullopt;
      }
      pump(lock, deadline);
    }
  }

 private:
  // Reads what the server sent, waiting until `until` at most; one thread
  // reads at a time, the others wait for what it read.
  void pump(std::unique_lock<std::mutex>& lock, SteadyClock::time_point until) {
    until = std::min(until, SteadyClock::now() + kPollSlice);
    if (reading_) {
      read_cv_.wait_until(lock, until);
      return;
    }
    reading_ = true;
    lock.unlock();
    pollfd ready{control_fd_, POLLIN, 0};
    const auto wait_ms = std::chrono::ceil<std::chrono::milliseconds>(until - SteadyClock::now());
    ::poll(&ready, 1, static_cast<int>(std::max<int64_t>(0, wait_ms.count())));
    std::vector<Started> replies;
    std::vector<Message> ends;
    bool closed = false;
    for (;;) {
      Message message{};
      std::vector<int> fds;
      const int got = fork_server::receive_message(control_fd_, &message, &fds, true);
      if (got == 0 || (got < 0 && errno != EAGAIN && errno != EBADMSG)) {
        closed = true;
        break;
      }
      if (got < 0 && errno == EAGAIN) {
        break;
      }
      if (got < 0) {
        continue;  // malformed: dropped
      }
      if (message.kind == Kind::kEnded) {
        ends.push_back(message);
      } else if (message.kind == Kind::kStarted) {
        replies.push_back(Started{message.pid, fds.empty() ? -1 : fds.front(), {}});
        if (!fds.empty()) {
          fds.erase(fds.begin());
        }
      } else if (message.kind == Kind::kNotStarted) {
        replies.push_back(
            Started{-1, -1, "cannot start the " + role_ + ": fork: " + strerror(message.value)});
      }
      for (const int fd : fds) {
        ::close(fd);
      }
    }
    lock.lock();
    reading_ = false;
    for (const Message& m : ends) {
      statuses_[m.pid] = m.value;
    }
    for (Started& r : replies) {
      answers_[next_answer_++] = std::move(r);
    }
    if (closed) {
      ended_ = true;
    }
    read_cv_.notify_all();
  }

  std::string exit_text() {
    int status = 0;
    const pid_t rc = ::waitpid(pid_, &status, WNOHANG);
    if (rc != pid_) {
      return "";
    }
    server_reaped_ = true;
    return ": " + describe_wait_status(status, "fork server", false);
  }

  std::string role_;
  pid_t pid_ = -1;
  bool server_reaped_ = false;  // by exit_text(), under mutex_
  int control_fd_ = -1;
  std::mutex mutex_;  // guards what follows
  std::condition_variable read_cv_;
  bool reading_ = false;
  bool ended_ = false;
  uint64_t next_request_ = 0;
  uint64_t next_answer_ = 0;
  std::map<uint64_t, Started> answers_;  // by ticket
  std::map<pid_t, int> statuses_;
};

// A session whose start may still be under way: its pipes exist at once,
// its pid and pidfd once the server has answered (the first call that
// needs them waits for that).
class ForkedLink final : public ChildLink {
 public:
  ForkedLink(std::shared_ptr<ForkServer> server, std::string role)
      : ChildLink(std::move(role), false), server_(std::move(server)) {
    ChildPipes pipes = make_child_pipes(role_);
    try {
      ticket_ = server_->request_session(pipes);
    } catch (...) {
      pipes.close_all();
      throw;
    }
    to_child_fd_ = pipes.to_child;
    from_child_fd_ = pipes.from_child;
  }
  ~ForkedLink() override {
    close_pipes();
    kill_and_reap();
    if (started().pidfd >= 0) {
      ::close(started().pidfd);
    }
  }
  ForkedLink(const ForkedLink&) = delete;
  ForkedLink& operator=(const ForkedLink&) = delete;

  std::string closed_reason() override {
    if (started().pid < 0) {
      return started().why;
    }
    return ChildLink::closed_reason();
  }
  pid_t process_id() const override { return reaped_ ? -1 : started().pid; }
  int exit_fd() const override { return started().pidfd; }

 private:
  const Started& started() const {
    if (!started_) {
      started_ = server_->await_started(ticket_);
    }
    return *started_;
  }
  bool reap_within(double timeout_s) override {
    if (reaped_) {
      return true;
    }
    if (started().pid < 0) {
      reaped_ = true;  // never started: nothing to reap
      return true;
    }
    const std::optional<int> status = server_->wait_status(started().pid, timeout_s);
    if (!status) {
      return false;
    }
    wait_status_ = *status;
    reaped_ = true;
    return true;
  }
  void kill_and_reap() override {
    if (reaped_) {
      return;
    }
    if (started().pid >= 0) {
      server_->kill_session(started().pid);
    }
    if (!reap_within(kKilledReaped_s)) {
      wait_status_ = -1;  // the server answers no more; it is killed with its last link
      reaped_ = true;
    }
  }

  std::shared_ptr<ForkServer> server_;
  uint64_t ticket_ = 0;
  mutable std::optional<Started> started_;
};

}  // namespace

WireLinkOpener fork_server_opener(std::vector<std::string> host_argv, std::string role) {
  struct Shared {
    std::vector<std::string> host_argv;
    std::string role;
    std::mutex mutex;
    std::shared_ptr<ForkServer> server;
  };
  auto shared = std::make_shared<Shared>();
  shared->host_argv = std::move(host_argv);
  shared->role = std::move(role);
  return [shared]() -> std::unique_ptr<WireLink> {
    // A server that ended (killed from outside, say) is replaced once.
    for (int attempt = 0;; ++attempt) {
      std::shared_ptr<ForkServer> server;
      {
        std::lock_guard lock(shared->mutex);
        if (!shared->server || shared->server->ended()) {
          shared->server.reset();
          shared->server = std::make_shared<ForkServer>(shared->host_argv, shared->role);
        }
        server = shared->server;
      }
      try {
        return std::make_unique<ForkedLink>(server, shared->role);
      } catch (const SetupError&) {
        if (attempt > 0 || !server->ended()) {
          throw;
        }
      }
    }
  };
}

}  // namespace lblcheck::wire
