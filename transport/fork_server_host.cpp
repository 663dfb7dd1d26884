#include "transport/internal/fork_server_host.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>
#include <vector>

#include "transport/internal/fork_server_protocol.h"

namespace lblcheck::fork_server {
namespace {

void close_all(const std::vector<int>& fds) {
  for (const int fd : fds) {
    ::close(fd);
  }
}

// Sessions that have ended are reaped the way the harness reaps a host it
// started itself: seen ended but not reaped (WNOWAIT), so that its group id
// is still reserved, its process group killed (whatever the plugin forked),
// then reaped and its status sent.
void reap_ended(int control_fd, std::set<pid_t>* sessions) {
  for (auto it = sessions->begin(); it != sessions->end();) {
    siginfo_t info{};
    const pid_t pid = *it;
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 ||
        info.si_pid != pid) {
      ++it;
      continue;
    }
    ::kill(-pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    send_message(control_fd, Message{Kind::kEnded, pid, status});
    it = sessions->erase(it);
  }
}

}  // namespace

bool serve_session_starts(int control_fd, pid_t* server_pid) {
  const pid_t me = ::getpid();
  sigset_t child_ended;
  sigemptyset(&child_ended);
  sigaddset(&child_ended, SIGCHLD);
  sigset_t previous_mask;
  ::sigprocmask(SIG_BLOCK, &child_ended, &previous_mask);
  // Without a signalfd (it cannot fail on a kernel this runs on, but a
  // descriptor limit can), ended sessions are looked for every 10 ms.
  const int ended_fd = ::signalfd(-1, &child_ended, SFD_CLOEXEC | SFD_NONBLOCK);
  std::set<pid_t> sessions;
  for (;;) {
    pollfd ready[2] = {{control_fd, POLLIN, 0}, {ended_fd, POLLIN, 0}};
    if (::poll(ready, ended_fd >= 0 ? 2 : 1, ended_fd >= 0 ? -1 : 10) < 0 && errno != EINTR) {
      break;
    }
    if (ended_fd >= 0 && (ready[1].revents & POLLIN) != 0) {
      signalfd_siginfo drained{};
      while (::read(ended_fd, &drained, sizeof drained) == static_cast<ssize_t>(sizeof drained)) {
      }
    }
    reap_ended(control_fd, &sessions);
    if ((ready[0].revents & (POLLIN | POLLHUP | POLLERR)) == 0) {
      continue;
    }
    Message request{};
    std::vector<int> passed;
    const int got = receive_message(control_fd, &request, &passed, true);
    if (got == 0) {
      break;  // the harness closed the channel: no more sessions
    }
    if (got < 0) {
      if (errno == EAGAIN || errno == EBADMSG) {
        continue;
      }
      break;
    }
    if (request.kind == Kind::kKill) {
      close_all(passed);
      if (sessions.count(request.pid) != 0) {
        ::kill(-request.pid, SIGKILL);
      }
      continue;
    }
    if (request.kind != Kind::kStart || passed.size() != 2) {
      close_all(passed);
      continue;  // not a request this version knows: ignored
    }
    const pid_t child = ::fork();
    if (child == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != me) {
        ::_exit(0);  // the host ended while this forked
      }
      ::sigprocmask(SIG_SETMASK, &previous_mask, nullptr);
      if (ended_fd >= 0) {
        ::close(ended_fd);
      }
      ::close(control_fd);
      ::dup2(passed[0], STDIN_FILENO);
      ::dup2(passed[1], STDOUT_FILENO);
      close_all(passed);
      // Its own session and group, as a host the harness starts directly:
      // one kill of the group ends what the plugin forks.
      ::setsid();
      *server_pid = me;
      return true;
    }
    const int fork_errno = errno;
    close_all(passed);
    if (child < 0) {
      send_message(control_fd, Message{Kind::kNotStarted, 0, fork_errno});
      continue;
    }
    sessions.insert(child);
    // Opened before the child can have been reaped (only this process reaps
    // it), so the pidfd cannot name a reused pid.
    const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, child, 0));
    std::vector<int> with;
    if (pidfd >= 0) {
      with.push_back(pidfd);
    }
    send_message(control_fd, Message{Kind::kStarted, child, 0}, with);
    if (pidfd >= 0) {
      ::close(pidfd);
    }
  }
  for (const pid_t pid : sessions) {
    ::kill(-pid, SIGKILL);
  }
  for (const pid_t pid : sessions) {
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  return false;
}

}  // namespace lblcheck::fork_server
