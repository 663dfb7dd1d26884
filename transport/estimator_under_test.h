// The estimator under test as one value: how the user named it (the spec),
// the KEY=VALUE options its create() gets, its seed, the per-fix deadline
// and whether a shared library is loaded into this process or isolated.
// Every command that runs an estimator resolves its options into one of
// these and opens the client through it.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "transport/estimator_client.h"

namespace lblcheck {

// How a spec reaches its estimator (open_estimator's dispatch).
enum class TransportKind {
  kBuiltin,          // builtin:NAME, in this process
  kPluginInProcess,  // PATH.so loaded here (EstimatorOptions::in_process)
  kPluginIsolated,   // PATH.so in an lblcheck-plugin-host process
  kExec,             // exec:COMMAND over its stdin/stdout
  kTcp,              // tcp://HOST:PORT
};
const char* to_string(TransportKind kind);

// A problem with one field of an options struct, named as the struct names
// it; the caller maps the field to its own word for it (a CLI flag).
struct FieldProblem {
  std::string field;
  std::string message;
};

struct EstimatorUnderTest {
  std::string spec;  // builtin:NAME | PATH.so | exec:COMMAND | tcp://HOST:PORT
  EstimatorOptions options;

  // From the spec's prefix and options.in_process; any other spec is a path.
  TransportKind transport() const;
  // The first unusable setting ("fix_timeout_s": finite and > 0 s),
  // nullopt when every one is usable. The spec itself is checked by open().
  std::optional<FieldProblem> problem() const;
  // open_estimator(spec, options): SetupError when it cannot be reached.
  std::unique_ptr<EstimatorClient> open() const;
  // The same estimator without the create() options: where the options
  // make create() refuse a layout, this one shows whether they were at fault.
  EstimatorUnderTest without_options() const;
};

// Adds "KEY=VALUE" items to `into`, later ones winning; everything after the
// first '=' is the value. Throws InputError(where, ...) quoting an item
// without '=' or without a key.
void add_key_values(const std::vector<std::string>& items, const std::string& where,
                    std::map<std::string, std::string>& into);

}  // namespace lblcheck
