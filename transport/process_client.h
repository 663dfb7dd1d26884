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

// A link to a child process over two pipes, however it was started: how the
// end of its output is explained and how it is closed are the same for all.
// Subclasses reap the child (and must, in their destructors).
class ChildLink : public WireLink {
 public:
  int read_fd() const override { return from_child_fd_; }
  int write_fd() const override { return to_child_fd_; }
  bool is_socket() const override { return false; }
  std::string closed_reason() override;
  void close_gracefully() override;
  bool ended_by_sandbox() const override;

 protected:
  // `role` names the child in reasons ("plugin host", "command"). `shell`
  // says it runs a /bin/sh -c command, whose exit statuses 126, 127 and
  // 128+N carry meaning (and whose SIGSYS is its own, not a sandbox's).
  ChildLink(std::string role, bool shell) : role_(std::move(role)), shell_(shell) {}
  // Waits up to timeout_s for the child to end; true once it was reaped,
  // with wait_status_ set (-1: unknown).
  virtual bool reap_within(double timeout_s) = 0;
  // Kills the child's process group and reaps the child.
  virtual void kill_and_reap() = 0;
  // The harness's ends of the pipes, closed before the destructor reaps.
  void close_pipes();

  std::string role_;
  bool shell_;
  int to_child_fd_ = -1;
  int from_child_fd_ = -1;
  bool reaped_ = false;
  int wait_status_ = -1;
};

class ProcessLink final : public ChildLink {
 public:
  // Starts argv (argv[0] is a path, not searched in PATH) with pipes on its
  // stdin and stdout (see ChildLink for role and shell). Throws SetupError.
  ProcessLink(const std::vector<std::string>& argv, std::string role, bool shell);
  ~ProcessLink() override;  // kills the process group and reaps the child
  ProcessLink(const ProcessLink&) = delete;
  ProcessLink& operator=(const ProcessLink&) = delete;

  pid_t process_id() const override { return reaped_ ? -1 : pid_; }
  int exit_fd() const override { return pidfd_; }

  pid_t pid() const { return pid_; }

 private:
  bool reap_within(double timeout_s) override;
  void kill_and_reap() override;

  pid_t pid_ = -1;
  int pidfd_ = -1;
};

// A WireLinkOpener for a child process (started again after every crash).
WireLinkOpener process_opener(std::vector<std::string> argv, std::string role, bool shell);

}  // namespace wire
}  // namespace lblcheck
