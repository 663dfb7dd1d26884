#include "transport/tcp_client.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>

#include <chrono>
#include <cstdio>

#include "core/errors.h"
#include "core/number_text.h"
#include "transport/out_of_process.h"

#include "transport/host_port.h"

namespace lblcheck::wire {
namespace {

std::string address_text(const std::string& host, uint16_t port) {
  return host_port_text(host, port);
}

// The numeric address and port of a socket address, for messages.
std::string numeric_text(const sockaddr* addr, socklen_t len) {
  char host[NI_MAXHOST] = "?";
  char serv[NI_MAXSERV] = "?";
  getnameinfo(addr, len, host, sizeof host, serv, sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV);
  return host_port_text(host, static_cast<uint16_t>(std::atoi(serv)));
}

// Waits for fd to become ready for `events`; false on timeout.
bool wait_ready(int fd, short events, std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      return false;
    }
    pollfd p{fd, events, 0};
    const int rc = ::poll(&p, 1, static_cast<int>(left.count()));
    if (rc > 0) {
      return true;
    }
    if (rc < 0 && errno != EINTR) {
      return true;  // let the caller's syscall report it
    }
  }
}

void set_nodelay(int fd) {
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

// One connect attempt; returns the fd or -1 with *error set.
int try_connect(const addrinfo* ai, std::chrono::steady_clock::time_point deadline, int* error) {
  const int fd =
      socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, ai->ai_protocol);
  if (fd < 0) {
    *error = errno;
    return -1;
  }
  int rc;
  do {
    rc = ::connect(fd, ai->ai_addr, ai->ai_addrlen);
  } while (rc != 0 && errno == EINTR);
  if (rc != 0 && errno != EINPROGRESS) {
    *error = errno;
    close(fd);
    return -1;
  }
  if (rc != 0) {
    if (!wait_ready(fd, POLLOUT, deadline)) {
      *error = ETIMEDOUT;
      close(fd);
      return -1;
    }
    int so_error = 0;
    socklen_t len = sizeof so_error;
    getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (so_error != 0) {
      *error = so_error;
      close(fd);
      return -1;
    }
  }
  set_nodelay(fd);
  return fd;
}

}  // namespace

SocketLink::SocketLink(int fd, std::string peer) : fd_(fd), peer_(std::move(peer)) {}

SocketLink::~SocketLink() {
  if (fd_ >= 0) {
    close(fd_);
  }
}

void SocketLink::close_gracefully() {
  if (fd_ < 0) {
    return;
  }
  shutdown(fd_, SHUT_WR);
  close(fd_);
  fd_ = -1;
}

std::unique_ptr<WireLink> connect_tcp(const std::string& host, uint16_t port, double timeout_s,
                                      const std::string& listener) {
  const std::string where = "tcp://" + address_text(host, port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port_text = std::to_string(port);
  const int gai = getaddrinfo(host.c_str(), port_text.c_str(), &hints, &found);
  if (gai != 0) {
    throw SetupError(where + ": cannot resolve host '" + host + "': " + gai_strerror(gai));
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  int error = 0;
  int fd = -1;
  for (const addrinfo* ai = found; ai != nullptr && fd < 0; ai = ai->ai_next) {
    fd = try_connect(ai, deadline, &error);
  }
  freeaddrinfo(found);
  if (fd < 0) {
    if (error == ECONNREFUSED) {
      throw SetupError(where + ": connection refused (is " + listener + " listening there?)");
    }
    if (error == ETIMEDOUT) {
      throw SetupError(where + ": no answer to the connection within " + seconds_text(timeout_s) +
                       " (host unreachable or filtered?)");
    }
    throw SetupError(where + ": cannot connect: " + strerror(error));
  }
  return std::make_unique<SocketLink>(fd, where);
}

TcpAcceptor::TcpAcceptor(const std::string& host, uint16_t port) : host_(host) {
  // A name (localhost), an IPv4 or an IPv6 address: the first address it
  // resolves to that can be bound.
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port_text = std::to_string(port);
  if (const int gai = getaddrinfo(host.c_str(), port_text.c_str(), &hints, &found); gai != 0) {
    throw SetupError("cannot listen on '" + host + "': " + gai_strerror(gai));
  }
  int err = 0;
  for (const addrinfo* ai = found; ai != nullptr && fd_ < 0; ai = ai->ai_next) {
    fd_ = socket(ai->ai_family, ai->ai_socktype | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd_ < 0) {
      err = errno;
      continue;
    }
    const int one = 1;
    setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (bind(fd_, ai->ai_addr, ai->ai_addrlen) != 0 || listen(fd_, 4) != 0) {
      err = errno;
      close(fd_);
      fd_ = -1;
    }
  }
  freeaddrinfo(found);
  if (fd_ < 0) {
    throw SetupError("cannot listen on " + address_text(host, port) + ": " + strerror(err));
  }
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port
                                           : reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
}

TcpAcceptor::~TcpAcceptor() {
  if (fd_ >= 0) {
    close(fd_);
  }
}

std::unique_ptr<WireLink> TcpAcceptor::accept_link(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  const std::string where = address_text(host_, port_);
  for (;;) {
    if (!wait_ready(fd_, POLLIN, deadline)) {
      throw SetupError("no estimator connected to " + where + " within " + seconds_text(timeout_s));
    }
    sockaddr_storage peer{};
    socklen_t len = sizeof peer;
    const int fd = accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &len, SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EINTR || errno == ECONNABORTED || errno == EAGAIN) {
        continue;
      }
      throw SetupError("accept on " + where + ": " + strerror(errno));
    }
    set_nodelay(fd);
    return std::make_unique<SocketLink>(
        fd, "vehicle " + numeric_text(reinterpret_cast<const sockaddr*>(&peer), len));
  }
}

std::unique_ptr<WireClient> accept_tcp_estimator(const std::shared_ptr<TcpAcceptor>& acceptor,
                                                 const EstimatorOptions& options,
                                                 double accept_timeout_s,
                                                 double reconnect_timeout_s) {
  WireClientSettings settings;
  settings.spec = "tcp-accept://" + address_text(acceptor->host(), acceptor->port());
  settings.options = options;
  settings.restart_verb = "reconnect";
  // The vehicle connects here, so it cannot be asked to connect again: a
  // version-1 vehicle would refuse HELLO 2 and close for good. Vehicles are
  // greeted in version 1, which every vehicle speaks.
  settings.offered_protocol_version = kOldestProtocolVersion;
  const double again_s = reconnect_timeout_s < 0.0 ? accept_timeout_s : reconnect_timeout_s;
  settings.open_link = [acceptor, accept_timeout_s, again_s,
                        first = std::make_shared<bool>(true)]() {
    const double wait_s = *first ? accept_timeout_s : again_s;
    *first = false;
    return acceptor->accept_link(wait_s);
  };
  return std::make_unique<WireClient>(std::move(settings));
}

}  // namespace lblcheck::wire

namespace lblcheck {

std::unique_ptr<EstimatorClient> open_tcp_estimator(const std::string& host, uint16_t port,
                                                    const EstimatorOptions& options) {
  wire::WireClientSettings settings;
  settings.spec = "tcp://" + (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
                  std::to_string(port);
  settings.options = options;
  settings.restart_verb = "reconnect";
  settings.open_link = [host, port]() {
    return wire::connect_tcp(host, port, wire::kConnectTimeout_s);
  };
  return std::make_unique<wire::WireClient>(std::move(settings));
}

}  // namespace lblcheck
