// lblcheck-plugin-host: runs one estimator (a plugin .so, or builtin:NAME)
// outside the harness and serves it over the wire protocol of
// docs/protocol.md, so that a crash or a hang of the plugin kills this
// process, not the harness.
//
//   lblcheck-plugin-host [--] SPEC                        serve on stdin/stdout
//   lblcheck-plugin-host --listen 127.0.0.1:PORT [--] SPEC  serve TCP connections
//                                                          one after another
//   lblcheck-plugin-host --connect HOST:PORT [--] SPEC      connect to a harness
//                                                          (`lblcheck hil-serve`) and
//                                                          serve that one session
// With --listen, the first line on stdout is "listening on HOST:PORT" (PORT 0
// picks a free port, which this line reports).
// It speaks protocol version 2 (and 1 to a harness that offers 1): READY
// carries what the estimator's table declared, FIX its flags and used beacons.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "core/errors.h"
#include "transport/estimator_client.h"
#include "transport/tcp_client.h"
#include "transport/wire_server.h"

#ifndef LBLCHECK_VERSION
#define LBLCHECK_VERSION "unknown"
#endif

namespace {

using namespace lblcheck;

constexpr int kExitUsage = 2;

int usage(const char* why) {
  std::fprintf(stderr,
               "lblcheck-plugin-host: %s\n"
               "usage: lblcheck-plugin-host [--listen HOST:PORT | --connect HOST:PORT] [--] "
               "PLUGIN.so|builtin:NAME\n",
               why);
  return kExitUsage;
}

wire::EstimatorFactory make_factory(const std::string& spec) {
  return [spec](const EstimatorOptions& options) {
    EstimatorOptions in_here = options;
    in_here.in_process = true;  // this process *is* the isolation
    return open_estimator(spec, in_here);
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
// cannot corrupt the stream.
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

bool parse_listen(std::string_view text, std::string* host, uint16_t* port) {
  const size_t colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0) {
    return false;
  }
  *host = std::string(text.substr(0, colon));
  const std::string_view port_text = text.substr(colon + 1);
  unsigned value = 0;
  const auto [end, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), value);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || value > 65535) {
    return false;
  }
  *port = static_cast<uint16_t>(value);
  return true;
}

int serve_tcp(wire::WireServer& server, const std::string& host, uint16_t port) {
  wire::TcpAcceptor acceptor(host, port);
  std::printf("listening on %s:%u\n", acceptor.host().c_str(), acceptor.port());
  std::fflush(stdout);
  for (;;) {
    std::unique_ptr<wire::WireLink> link;
    try {
      link = acceptor.accept_link(3600.0);
    } catch (const SetupError&) {
      continue;  // nobody came within the hour: keep waiting
    }
    server.serve(link->read_fd(), link->write_fd(), true);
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
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--listen" && i + 1 < argc) {
      listen = argv[++i];
    } else if (arg == "--connect" && i + 1 < argc) {
      connect = argv[++i];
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
  if (spec.starts_with("exec:") || spec.starts_with("tcp://")) {
    return usage("only a plugin file or builtin:NAME can be hosted");
  }
  const wire::EstimatorFactory factory = make_factory(spec);
  wire::ServerIdentity identity;
  identity.software = "lblcheck-plugin-host";
  identity.software_version = LBLCHECK_VERSION;
  identity.setup_error = setup_error_of(factory);
  wire::WireServer server(factory, identity);
  try {
    if (!listen.empty() || !connect.empty()) {
      const bool listening = !listen.empty();
      std::string host;
      uint16_t port = 0;
      if (!parse_listen(listening ? listen : connect, &host, &port)) {
        return usage(listening ? "--listen expects HOST:PORT" : "--connect expects HOST:PORT");
      }
      return listening ? serve_tcp(server, host, port) : serve_connected(server, host, port);
    }
    int in_fd = -1;
    int out_fd = -1;
    if (!take_stdio(&in_fd, &out_fd)) {
      return usage("cannot set up stdin/stdout");
    }
    const wire::SessionEnd end = server.serve(in_fd, out_fd, false);
    return end == wire::SessionEnd::kRefused ? kExitUsage : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lblcheck-plugin-host: %s\n", e.what());
    return kExitUsage;
  }
}
