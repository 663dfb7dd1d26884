// Estimators on another computer over TCP (the paper's vehicle computer was
// linked to the simulator over TCP/IP). Either the harness connects to a
// listening estimator (`tcp://HOST:PORT`), or a vehicle-side client
// connects to the harness (TcpAcceptor, for hardware-in-the-loop). In both
// cases the harness then speaks first. A dropped connection is a CRASH
// outcome "peer disconnected ..." and the next fix reconnects.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "transport/wire_client.h"

namespace lblcheck::wire {

// A connected TCP socket (TCP_NODELAY: one small message per fix).
class SocketLink final : public WireLink {
 public:
  SocketLink(int fd, std::string peer);  // takes ownership of fd
  ~SocketLink() override;
  SocketLink(const SocketLink&) = delete;
  SocketLink& operator=(const SocketLink&) = delete;

  int read_fd() const override { return fd_; }
  int write_fd() const override { return fd_; }
  bool is_socket() const override { return true; }
  std::string closed_reason() override { return "peer disconnected (" + peer_ + ")"; }
  void close_gracefully() override;

 private:
  int fd_;
  std::string peer_;
};

// How long a connection attempt may take (docs/protocol.md: 5 s).
inline constexpr double kConnectTimeout_s = 5.0;

// Connects within timeout_s. Throws SetupError naming the address: cannot
// resolve, connection refused, unreachable, no answer in time. `listener`
// names who should be listening there, for the refused message's hint (the
// estimator for tcp:// specs; the harness, lblcheck hil-serve, for
// lblcheck-plugin-host --connect).
std::unique_ptr<WireLink> connect_tcp(const std::string& host, uint16_t port, double timeout_s,
                                      const std::string& listener = "the estimator");

// A listening socket for estimators that connect to the harness.
class TcpAcceptor {
 public:
  // Binds host:port (port 0: any free port). Throws SetupError.
  explicit TcpAcceptor(const std::string& host = "127.0.0.1", uint16_t port = 0);
  ~TcpAcceptor();
  TcpAcceptor(const TcpAcceptor&) = delete;
  TcpAcceptor& operator=(const TcpAcceptor&) = delete;

  uint16_t port() const { return port_; }
  const std::string& host() const { return host_; }
  // Waits up to timeout_s for the next connection. Throws SetupError on timeout.
  std::unique_ptr<WireLink> accept_link(double timeout_s);

 private:
  int fd_ = -1;
  std::string host_;
  uint16_t port_ = 0;
};

// An estimator that connects to `acceptor` (and reconnects after a drop):
// waits up to accept_timeout_s for it, then shakes hands. Throws SetupError.
// After a drop, each reconnect waits reconnect_timeout_s (negative: the
// accept timeout); a vehicle that does not come back is an ERROR outcome
// "reconnect failed: ...".
std::unique_ptr<WireClient> accept_tcp_estimator(const std::shared_ptr<TcpAcceptor>& acceptor,
                                                 const EstimatorOptions& options,
                                                 double accept_timeout_s,
                                                 double reconnect_timeout_s = -1.0);

}  // namespace lblcheck::wire
