// lblcheck-plugin-host: runs one estimator (a plugin .so, or builtin:NAME)
// outside the harness and serves it over the wire protocol of
// docs/protocol.md, so that a crash or a hang of the plugin kills this
// process, not the harness.
//
//   lblcheck-plugin-host [--] SPEC                        serve on stdin/stdout
//   lblcheck-plugin-host --listen 127.0.0.1:PORT [--] SPEC  serve TCP connections,
//                                                          each in a process of its own
//   lblcheck-plugin-host --connect HOST:PORT [--] SPEC      connect to a harness
//                                                          (`lblcheck hil-serve`) and
//                                                          serve that one session
// With --listen, the first line on stdout is "listening on HOST:PORT" (PORT 0
// picks a free port, which this line reports); up to --max-clients sessions
// run at once, and one that sends nothing for --idle-timeout-s is closed, so
// an idle or slow client cannot hold the others off.
// --sandbox SPEC (transport/sandbox_limits.h; the harness passes it) enters
// the sandbox of transport/sandbox.h before the plugin is loaded.
//   lblcheck-plugin-host --fork-server [--sandbox SPEC] [--] SPEC
// serves session starts on stdin, a socket from the harness
// (transport/internal/fork_server_protocol.h): each session is a fork of this
// process that enters the sandbox, loads the plugin and serves the wire
// protocol on the stdin and stdout the harness passed for it.
// It speaks protocol version 2 (and 1 to a harness that offers 1): READY
// carries what the estimator's table declared, FIX its flags and used beacons.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "core/errors.h"
#include "transport/estimator_client.h"
#include "transport/host_port.h"
#include "transport/internal/fork_server_host.h"
#include "transport/internal/fork_server_protocol.h"
#include "transport/internal/sandbox.h"
#include "transport/internal/wire_server.h"
#include "transport/tcp_client.h"

#ifndef LBLCHECK_VERSION
#define LBLCHECK_VERSION "unknown"
#endif

namespace {

using namespace lblcheck;

constexpr int kExitUsage = 2;
constexpr double kDefaultIdleTimeout_s = 300.0;
constexpr int kDefaultMaxClients = 8;

int usage(const char* why) {
  std::fprintf(stderr,
               "lblcheck-plugin-host: %s\n"
               "usage: lblcheck-plugin-host [--listen HOST:PORT [--idle-timeout-s S] "
               "[--max-clients N] | --connect HOST:PORT | --fork-server] [--sandbox SPEC|off] [--] "
               "PLUGIN.so|builtin:NAME\n",
               why);
  return kExitUsage;
}

wire::EstimatorFactory make_factory(const std::string& spec, uint64_t cpu_s_per_call) {
  return [spec, cpu_s_per_call](const EstimatorOptions& options) {
    EstimatorOptions in_here = options;
    in_here.in_process = true;  // this process *is* the isolation
    return with_cpu_budget(open_estimator(spec, in_here), cpu_s_per_call);
  };
}

// Loads the estimator once up front so that a missing file, a missing
// symbol or an ABI mismatch is reported at the handshake, not at CONFIG.
std::string setup_error_of(const wire::EstimatorFactory& factory) {
  try {
    factory(EstimatorOptions{});
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

// The protocol gets private copies of stdin/stdout; the plugin's own
// printf goes to stderr and its reads see /dev/null, so a chatty plugin
// cannot corrupt the stream. Done before the plugin is loaded: its static
// constructors may print too.
bool take_stdio(int* in_fd, int* out_fd) {
  *in_fd = fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 3);
  *out_fd = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  const int null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (*in_fd < 0 || *out_fd < 0 || null_fd < 0) {
    return false;
  }
  dup2(null_fd, STDIN_FILENO);
  dup2(STDERR_FILENO, STDOUT_FILENO);
  close(null_fd);
  return true;
}

void reap_sessions(int* running, bool block) {
  while (*running > 0) {
    const pid_t pid = waitpid(-1, nullptr, block ? 0 : WNOHANG);
    if (pid <= 0) {
      return;
    }
    --*running;
    block = false;
  }
}

// Each connection is served by a child process of its own: a client that
// idles cannot hold off the next one, and a plugin that crashes ends only
// its own session.
int serve_tcp(wire::WireServer& server, const std::string& host, uint16_t port, int out_fd,
              int max_clients) {
  wire::TcpAcceptor acceptor(host, port);
  const std::string line =
      "listening on " + wire::host_port_text(acceptor.host(), acceptor.port()) + "\n";
  if (::write(out_fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
    return kExitUsage;
  }
  const pid_t listener = getpid();
  int running = 0;
  for (;;) {
    reap_sessions(&running, running >= max_clients);
    std::unique_ptr<wire::WireLink> link;
    try {
      link = acceptor.accept_link(1.0);
    } catch (const SetupError&) {
      continue;  // nobody came within the second: reap, keep waiting
    }
    const pid_t child = fork();
    if (child == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);  // sessions end with the listener
      if (getppid() != listener) {
        _exit(0);
      }
      const int flags = fcntl(link->read_fd(), F_GETFL);
      fcntl(link->read_fd(), F_SETFL, flags & ~O_NONBLOCK);
      server.serve(link->read_fd(), link->write_fd(), true);
      _exit(0);
    }
    if (child > 0) {
      ++running;
    }
  }
}

// Hardware-in-the-loop with any plugin: the harness listens (hil-serve) and
// this process connects to it, as vehicle software would.
int serve_connected(wire::WireServer& server, const std::string& host, uint16_t port) {
  const std::unique_ptr<wire::WireLink> link =
      wire::connect_tcp(host, port, wire::kConnectTimeout_s, "the harness (lblcheck hil-serve)");
  // The harness side's sockets are non-blocking; WireServer reads blocking.
  const int flags = fcntl(link->read_fd(), F_GETFL);
  fcntl(link->read_fd(), F_SETFL, flags & ~O_NONBLOCK);
  const wire::SessionEnd end = server.serve(link->read_fd(), link->write_fd(), true);
  return end == wire::SessionEnd::kRefused ? kExitUsage : 0;
}

}  // namespace

int main(int argc, char** argv) {
  signal(SIGPIPE, SIG_IGN);  // a vanished harness is a write error, not a signal
  std::string listen;
  std::string connect;
  std::string spec;
  std::string sandbox_spec;
  double idle_timeout_s = kDefaultIdleTimeout_s;
  int max_clients = kDefaultMaxClients;
  bool fork_server = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == fork_server::kOption) {
      fork_server = true;
    } else if (arg == "--listen" && i + 1 < argc) {
      listen = argv[++i];
    } else if (arg == "--connect" && i + 1 < argc) {
      connect = argv[++i];
    } else if (arg == "--sandbox" && i + 1 < argc) {
      sandbox_spec = argv[++i];
    } else if (arg == "--idle-timeout-s" && i + 1 < argc) {
      const std::string_view text = argv[++i];
      const auto [end, ec] =
          std::from_chars(text.data(), text.data() + text.size(), idle_timeout_s);
      if (ec != std::errc() || end != text.data() + text.size() || !(idle_timeout_s > 0.0) ||
          !(idle_timeout_s <= 86400.0)) {
        return usage("--idle-timeout-s expects seconds between 0 and 86400");
      }
    } else if (arg == "--max-clients" && i + 1 < argc) {
      const std::string_view text = argv[++i];
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), max_clients);
      if (ec != std::errc() || end != text.data() + text.size() || max_clients < 1 ||
          max_clients > 1024) {
        return usage("--max-clients expects a whole number from 1 to 1024");
      }
    } else if (arg == "--" && i + 1 < argc) {
      spec = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      return usage(("unknown option " + std::string(arg)).c_str());
    } else {
      spec = std::string(arg);
    }
  }
  if (spec.empty()) {
    return usage("no estimator given");
  }
  if (!listen.empty() && !connect.empty()) {
    return usage("give --listen or --connect, not both");
  }
  if (fork_server && (!listen.empty() || !connect.empty())) {
    return usage(
        "--fork-server serves sessions the harness starts, not with --listen or --connect");
  }
  if (spec.starts_with("exec:") || spec.starts_with("tcp://")) {
    return usage("only a plugin file or builtin:NAME can be hosted");
  }
  SandboxLimits limits;
  limits.enabled = false;
  if (!sandbox_spec.empty()) {
    try {
      limits = parse_sandbox_spec(sandbox_spec, "--sandbox");
    } catch (const std::exception& e) {
      return usage(e.what());
    }
  }
  std::string host;
  uint16_t port = 0;
  const bool networked = !listen.empty() || !connect.empty();
  if (networked) {
    std::string why;
    const std::optional<wire::HostPort> at =
        wire::parse_host_port(listen.empty() ? connect : listen, !listen.empty(), &why);
    if (!at) {
      return usage(((listen.empty() ? "--connect: " : "--listen: ") + why).c_str());
    }
    host = at->host, port = at->port;
  }
  if (fork_server) {
    // A helper of the harness's, never left behind by it.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (limits.harness_pid != 0 && getppid() != limits.harness_pid) {
      return 0;
    }
    const int control_fd = fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 3);
    if (control_fd < 0) {
      return usage("--fork-server: cannot take the control channel on stdin");
    }
    pid_t server_pid = 0;
    if (!fork_server::serve_session_starts(control_fd, &server_pid)) {
      return 0;
    }
    // Here in a session: its parent is the fork server, not the harness.
    if (limits.harness_pid != 0) {
      limits.harness_pid = server_pid;
    }
  }
  // Before the plugin is loaded: what it prints at load time goes to stderr.
  int in_fd = -1;
  int out_fd = -1;
  if (!take_stdio(&in_fd, &out_fd)) {
    return usage("cannot set up stdin/stdout");
  }
  wire::ServerIdentity identity;
  identity.software = "lblcheck-plugin-host";
  identity.software_version = LBLCHECK_VERSION;
  // Serving over TCP is this process's own use of the network.
  if (networked) {
    limits.network = true;
  }
  if (const std::string why = enter_sandbox(limits); !why.empty()) {
    identity.setup_error = "cannot enter the plugin sandbox: " + why;
  }
  const wire::EstimatorFactory factory =
      make_factory(spec, limits.enabled ? limits.cpu_s_per_call : 0);
  if (identity.setup_error.empty()) {
    identity.setup_error = setup_error_of(factory);
  }
  wire::WireServer server(factory, identity);
  server.set_idle_timeout(listen.empty() ? 0.0 : idle_timeout_s);
  try {
    if (!listen.empty()) {
      return serve_tcp(server, host, port, out_fd, max_clients);
    }
    if (!connect.empty()) {
      return serve_connected(server, host, port);
    }
    const wire::SessionEnd end = server.serve(in_fd, out_fd, false);
    return end == wire::SessionEnd::kRefused ? kExitUsage : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lblcheck-plugin-host: %s\n", e.what());
    return kExitUsage;
  }
}
