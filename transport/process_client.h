// Estimators in a child process speaking the wire protocol on its stdin and
// stdout: a plugin isolated in lblcheck-plugin-host (the default for a .so),
// or `exec:COMMAND` run by /bin/sh -c. The child runs in its own process
// group so that a hang or a crash is ended and reaped completely, and the
// next fix starts a fresh child.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

#include "transport/wire_client.h"

namespace lblcheck {

// Where lblcheck-plugin-host is: $LBLCHECK_PLUGIN_HOST, else beside the
// running executable, else where this build tree put it. Throws SetupError
// naming the places it looked.
std::string find_plugin_host();

namespace wire {

class ProcessLink final : public WireLink {
 public:
  // Starts argv (argv[0] is a path, not searched in PATH) with pipes on its
  // stdin and stdout. `role` names the child in reasons ("plugin host",
  // "command"). `shell` says argv runs a /bin/sh -c command, whose exit
  // statuses 126, 127 and 128+N carry meaning. Throws SetupError.
  ProcessLink(const std::vector<std::string>& argv, std::string role, bool shell);
  ~ProcessLink() override;  // kills the process group and reaps the child
  ProcessLink(const ProcessLink&) = delete;
  ProcessLink& operator=(const ProcessLink&) = delete;

  int read_fd() const override { return from_child_fd_; }
  int write_fd() const override { return to_child_fd_; }
  bool is_socket() const override { return false; }
  std::string closed_reason() override;
  void close_gracefully() override;
  pid_t process_id() const override { return reaped_ ? -1 : pid_; }
  int exit_fd() const override { return pidfd_; }
  bool ended_by_sandbox() const override;

  pid_t pid() const { return pid_; }

 private:
  // Waits up to timeout_s for the child to end; true when it was reaped.
  bool reap_within(double timeout_s);
  void kill_and_reap();
  std::string describe_status() const;

  std::string role_;
  bool shell_;
  pid_t pid_ = -1;
  int to_child_fd_ = -1;
  int from_child_fd_ = -1;
  int pidfd_ = -1;
  bool reaped_ = false;
  int wait_status_ = 0;
};

// A WireLinkOpener for a child process (started again after every crash).
WireLinkOpener process_opener(std::vector<std::string> argv, std::string role, bool shell);

}  // namespace wire
}  // namespace lblcheck
