// Isolated sessions are forks of one waiting plugin host: each crash gets a
// new session of the same server, ended sessions are reaped (no zombies), a
// server killed from outside is replaced and the crash of its session is
// reported, closing the client ends the server, and the host's side of the
// control channel ignores what it does not expect, including a kill of a
// process that is not one of its sessions.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/text_file.h"
#include "tests/transport/transport_test_support.h"
#include "transport/internal/child_process.h"
#include "transport/internal/fork_server_protocol.h"
#include "transport/out_of_process.h"
#include "transport/wire_client.h"

namespace lblcheck::transport_test {
namespace {

using conformance::exact_ping;
using conformance::standard_config;
using test_support::contains;

struct ProcessState {
  char state = '?';
  pid_t parent = -1;
};

// /proc/PID/stat: "pid (name) state ppid ...", the name may hold spaces.
std::optional<ProcessState> state_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t name_end = text.rfind(')');
  if (name_end == std::string::npos) return std::nullopt;
  std::istringstream rest(text.substr(name_end + 1));
  ProcessState s;
  rest >> s.state >> s.parent;
  if (!rest) return std::nullopt;
  return s;
}

std::string command_line_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (char& c : text) c = c == '\0' ? ' ' : c;
  return text;
}

std::vector<pid_t> children_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> children;
  for (pid_t child = 0; in >> child;) children.push_back(child);
  return children;
}

bool gone_within(pid_t pid, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    const std::optional<ProcessState> s = state_of(pid);
    if (!s || s->state == 'Z') return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

LblConfig five_beacons() {
  LblConfig config = standard_config();
  config.beacons.push_back(Beacon{"B5", Vec3(50.0, -20.0, 10.0)});
  return config;
}

wire::WireClient& as_wire(EstimatorClient& client) {
  auto* wire_client = dynamic_cast<wire::WireClient*>(&client);
  EXPECT_NE(wire_client, nullptr);
  return *wire_client;
}

TEST(ForkServer, EveryCrashGetsANewSessionOfTheSameWaitingHostAndNoneIsLeftAZombie) {
  auto client = open_isolated_plugin(test_plugins::kCrashInCreate5plus, options_with_timeout(5.0));
  client->configure(standard_config());
  const pid_t first = as_wire(*client).peer_process_id();
  ASSERT_GT(first, 0);
  const std::optional<ProcessState> first_state = state_of(first);
  ASSERT_TRUE(first_state);
  const pid_t server = first_state->parent;
  EXPECT_NE(server, ::getpid()) << "the session is the server's child, not the harness's";
  EXPECT_TRUE(contains(command_line_of(server), fork_server::kOption)) << command_line_of(server);
  EXPECT_EQ(state_of(server)->parent, ::getpid());

  std::set<pid_t> sessions{first};
  for (int i = 0; i < 6; ++i) {
    try {
      client->configure(five_beacons());
      ADD_FAILURE() << "create() on five beacons should have crashed";
    } catch (const EstimatorSetupFailure& e) {
      // (Under UBSan the plugin's null access is a report and an exit, not a signal.)
      EXPECT_EQ(e.kind(), EstimatorSetupFailure::Kind::kCrashed) << e.what();
    }
    client->configure(standard_config());
    const pid_t session = as_wire(*client).peer_process_id();
    EXPECT_TRUE(sessions.insert(session).second) << "a fresh session after crash " << i;
    EXPECT_EQ(state_of(session)->parent, server) << "forked from the same server";
  }
  const Ping ping = exact_ping(standard_config(), Vec3(30, 60, 10));
  EXPECT_EQ(client->fix(ping).kind, FixKind::kOk);
  // The crashed sessions were reaped before their crash was reported: what
  // the server still has is the session in use and at most its spare.
  const std::vector<pid_t> children = children_of(server);
  EXPECT_LE(children.size(), 2u);
  for (const pid_t child : children) {
    const std::optional<ProcessState> s = state_of(child);
    EXPECT_TRUE(s && s->state != 'Z') << "session " << child << " is a zombie";
  }
}

TEST(ForkServer, AServerKilledFromOutsideIsReplacedAndItsSessionsEndReportedAsCrashes) {
  auto client = open_isolated_plugin("builtin:reference", options_with_timeout(5.0));
  client->configure(standard_config());
  const Ping ping = exact_ping(standard_config(), Vec3(30, 60, 10));
  ASSERT_EQ(client->fix(ping).kind, FixKind::kOk);
  const pid_t session = as_wire(*client).peer_process_id();
  const pid_t server = state_of(session)->parent;
  ASSERT_TRUE(contains(command_line_of(server), fork_server::kOption));

  ASSERT_EQ(::kill(server, SIGKILL), 0);
  EXPECT_TRUE(gone_within(session, 5.0)) << "a session ends with its server";
  const FixOutcome lost = client->fix(ping);
  EXPECT_EQ(lost.kind, FixKind::kCrash) << "a session that died is never a silent answer";

  const FixOutcome next = client->fix(ping);
  ASSERT_EQ(next.kind, FixKind::kOk) << next.reason;
  const pid_t new_session = as_wire(*client).peer_process_id();
  const pid_t new_server = state_of(new_session)->parent;
  EXPECT_NE(new_server, server);
  EXPECT_TRUE(contains(command_line_of(new_server), fork_server::kOption));
}

TEST(ForkServer, ClosingTheClientEndsTheServerAndItsSessions) {
  pid_t server = -1;
  pid_t session = -1;
  {
    auto client = open_isolated_plugin("builtin:reference", options_with_timeout(5.0));
    client->configure(standard_config());
    ASSERT_EQ(client->fix(exact_ping(standard_config(), Vec3(30, 60, 10))).kind, FixKind::kOk);
    session = as_wire(*client).peer_process_id();
    server = state_of(session)->parent;
  }
  EXPECT_FALSE(state_of(server)) << "the server was reaped";
  EXPECT_TRUE(gone_within(session, 5.0));
  EXPECT_TRUE(no_children_left());
}

// The host end of the control channel, driven by hand.
class HandDrivenServer {
 public:
  HandDrivenServer() {
    int pair[2];
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, pair), 0);
    pid_ = wire::spawn_child(
        {kPluginHost, fork_server::kOption, "--sandbox", "off", "--", "builtin:reference"}, pair[1],
        STDERR_FILENO, "fork server under test");
    ::close(pair[1]);
    control_ = pair[0];
  }
  ~HandDrivenServer() {
    if (control_ >= 0) ::close(control_);
    if (pid_ > 0) ::waitpid(pid_, nullptr, 0);
  }
  HandDrivenServer(const HandDrivenServer&) = delete;
  HandDrivenServer& operator=(const HandDrivenServer&) = delete;

  int control() const { return control_; }

  // The next message within 5 s.
  std::optional<fork_server::Message> next(std::vector<int>* fds) {
    pollfd ready{control_, POLLIN, 0};
    if (::poll(&ready, 1, 5000) != 1) return std::nullopt;
    fork_server::Message message{};
    if (fork_server::receive_message(control_, &message, fds, false) != 1) return std::nullopt;
    return message;
  }

  // Closes the channel; the server's exit status.
  int end() {
    ::close(control_);
    control_ = -1;
    int status = -1;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }

 private:
  int control_ = -1;
  pid_t pid_ = -1;
};

TEST(ForkServer, TheHostIgnoresMalformedRequestsAndKillsOnlyItsOwnSessions) {
  HandDrivenServer server;
  using fork_server::Kind;
  using fork_server::Message;
  // A short datagram, an unknown kind, a start without its descriptors, and
  // a kill of a process group that is not a session of the server's.
  wire::ChildPipes sleeper_pipes = wire::make_child_pipes("bystander");
  const pid_t bystander = wire::spawn_child({"/bin/sleep", "30"}, sleeper_pipes.child_stdin,
                                            sleeper_pipes.child_stdout, "bystander");
  sleeper_pipes.close_all();
  ASSERT_EQ(::send(server.control(), "xyz", 3, MSG_NOSIGNAL), 3);
  ASSERT_TRUE(fork_server::send_message(server.control(), Message{static_cast<Kind>(99), 0, 0}));
  int spare_pipe[2];
  ASSERT_EQ(::pipe2(spare_pipe, O_CLOEXEC), 0);
  ASSERT_TRUE(
      fork_server::send_message(server.control(), Message{Kind::kStart, 0, 0}, {spare_pipe[0]}));
  ::close(spare_pipe[0]);
  ::close(spare_pipe[1]);
  ASSERT_TRUE(fork_server::send_message(server.control(), Message{Kind::kKill, bystander, 0}));

  // Then a proper start: the session answers, and ends when its input does.
  wire::ChildPipes pipes = wire::make_child_pipes("session under test");
  ASSERT_TRUE(fork_server::send_message(server.control(), Message{Kind::kStart, 0, 0},
                                        {pipes.child_stdin, pipes.child_stdout}));
  pipes.close_child_ends();
  std::vector<int> fds;
  const std::optional<Message> started = server.next(&fds);
  ASSERT_TRUE(started);
  EXPECT_EQ(started->kind, Kind::kStarted) << "the malformed requests before it started nothing";
  EXPECT_GT(started->pid, 0);
  EXPECT_EQ(fds.size(), 1u) << "with the session's pidfd";
  for (const int fd : fds) ::close(fd);
  const pid_t session = started->pid;
  ::close(pipes.to_child);
  char byte = 0;
  while (::read(pipes.from_child, &byte, 1) > 0) {
  }
  ::close(pipes.from_child);
  const std::optional<Message> ended = server.next(&fds);
  ASSERT_TRUE(ended);
  EXPECT_EQ(ended->kind, Kind::kEnded);
  EXPECT_EQ(ended->pid, session);
  EXPECT_TRUE(WIFEXITED(ended->value) && WEXITSTATUS(ended->value) == 0)
      << "a session whose input ends before HELLO exits normally";
  const int status = server.end();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::optional<ProcessState> after = state_of(bystander);
  EXPECT_TRUE(after && after->state != 'Z')
      << "the kill of a group that was no session hit nothing";
  ::kill(bystander, SIGKILL);
  ::waitpid(bystander, nullptr, 0);
}

TEST(ForkServer, TheHostRefusesToForkSessionsForAListener) {
  wire::ChildPipes pipes = wire::make_child_pipes("host under test");
  const pid_t host = wire::spawn_child(
      {kPluginHost, fork_server::kOption, "--listen", "127.0.0.1:0", "--", "builtin:reference"},
      pipes.child_stdin, pipes.child_stdout, "host under test");
  pipes.close_all();
  int status = -1;
  ASSERT_EQ(::waitpid(host, &status, 0), host);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << "a usage error";
}

}  // namespace
}  // namespace lblcheck::transport_test
