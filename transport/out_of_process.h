// The out-of-process transports: the estimator runs in another process (or
// on another computer) and speaks the wire protocol of docs/protocol.md, so
// a crash or a hang is a FixOutcome (CRASH, TIMEOUT), not the end of the run.
// Implemented over the wire protocol (process_client.cpp for the isolated
// plugin host and exec:, tcp_client.cpp for tcp://);
// open_estimator() dispatches to them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "transport/estimator_client.h"

namespace lblcheck {

// A shared library loaded by a separate host process (the default for a path spec).
std::unique_ptr<EstimatorClient> open_isolated_plugin(const std::string& path,
                                                      const EstimatorOptions& options);

// `exec:COMMAND`: a program speaking the wire protocol on stdin/stdout.
std::unique_ptr<EstimatorClient> open_exec_estimator(const std::string& command,
                                                     const EstimatorOptions& options);

// `tcp://HOST:PORT`: estimator software on another computer.
std::unique_ptr<EstimatorClient> open_tcp_estimator(const std::string& host, uint16_t port,
                                                    const EstimatorOptions& options);

}  // namespace lblcheck
