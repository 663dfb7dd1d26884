// The control channel between the harness and a plugin host started with
// --fork-server: a SOCK_SEQPACKET socket pair, one fixed-size message per
// datagram, descriptors passed with SCM_RIGHTS. The host has parsed its
// arguments but not loaded the plugin nor entered its sandbox; each session
// is a fork of it that does both, so a session costs a fork and the plugin's
// own loading, not an exec and the dynamic linking of the host.
//
//   harness -> host  kStart, with 2 descriptors: the session's stdin and stdout
//   host -> harness  kStarted, pid; with the session's pidfd when the kernel has one
//                    kNotStarted, value = errno of the failed fork
//   harness -> host  kKill, pid: SIGKILL to the session's process group, unless
//                    it has already been reaped (so a reused pid is never hit)
//   host -> harness  kEnded, pid, value = its wait status, once reaped (after its
//                    process group was killed, as for a directly started host)
//
// A session is the host's child, so only the host can reap it and read its
// status; it dies with the host (PR_SET_PDEATHSIG), the host with the harness.
#pragma once

#include <cstdint>
#include <vector>

namespace lblcheck::fork_server {

enum class Kind : int32_t { kStart = 1, kStarted = 2, kNotStarted = 3, kKill = 4, kEnded = 5 };

struct Message {
  Kind kind;
  int32_t pid;
  int32_t value;
};

inline constexpr const char* kOption = "--fork-server";

// At most this many descriptors ride with one message.
inline constexpr int kMaxPassedFds = 2;

// Sends one message with `fds` (at most kMaxPassedFds; the caller keeps and
// closes its own copies). False when the peer is gone.
bool send_message(int socket_fd, const Message& message, const std::vector<int>& fds = {});

// Receives one message and the descriptors that came with it (close-on-exec).
// 1: a message; 0: the peer closed the channel; -1: errno says why (EAGAIN
// with `dont_wait` and nothing there). A malformed datagram (short, or with
// its descriptors cut off) is -1 with EBADMSG and leaves no descriptor open.
int receive_message(int socket_fd, Message* message, std::vector<int>* fds, bool dont_wait);

}  // namespace lblcheck::fork_server
