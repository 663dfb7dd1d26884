// The estimator side of the wire protocol (docs/protocol.md): answers HELLO,
// CONFIG, RESET, PING and BYE from a harness over a byte stream, computing
// fixes with an EstimatorClient. Used by lblcheck-plugin-host (a plugin or a
// builtin on stdin/stdout or TCP), by the transport tests, and by the HIL
// simulator. Malformed input is answered with ERROR, never a crash.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "lblcheck/estimator_abi.h"
#include "transport/estimator_client.h"

namespace lblcheck::wire {

// Makes a fresh estimator for each CONFIG (options and seed come with it).
// May throw (SetupError, InputError, ...): the reason goes back as ERROR create.
using EstimatorFactory =
    std::function<std::unique_ptr<EstimatorClient>(const EstimatorOptions& options)>;

// A factory for a plugin table (a builtin's, or one a caller loaded): each
// CONFIG creates a fresh instance through the table. `spec` names it.
EstimatorFactory abi_table_factory(const lblcheck_estimator_api* api, std::string spec);

struct ServerIdentity {
  std::string software = "lblcheck-plugin-host";
  std::string software_version;
  // Non-empty: the estimator could not be loaded; every HELLO is answered
  // with "ERROR setup <this text>" so the harness can report it.
  std::string setup_error;
};

enum class SessionEnd {
  kBye,     // the harness said BYE
  kClosed,  // the stream ended (EOF, reset, write failure)
  kRefused  // handshake refused (version mismatch, setup error)
};

class WireServer {
 public:
  WireServer(EstimatorFactory factory, ServerIdentity identity);
  ~WireServer();
  WireServer(const WireServer&) = delete;
  WireServer& operator=(const WireServer&) = delete;

  // Serves one session on blocking descriptors (they may be the same socket).
  // Each reply is written before the next request is processed, so that if
  // the estimator kills the process, every finished answer has been sent.
  // A session in which nothing arrives for idle_timeout_s is closed
  // (SessionEnd::kClosed); 0, the default, waits for ever.
  SessionEnd serve(int in_fd, int out_fd, bool is_socket);
  void set_idle_timeout(double idle_timeout_s) { idle_timeout_s_ = idle_timeout_s; }

 private:
  class Session;
  EstimatorFactory factory_;
  ServerIdentity identity_;
  double idle_timeout_s_ = 0.0;
};

}  // namespace lblcheck::wire
