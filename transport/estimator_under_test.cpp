#include "transport/estimator_under_test.h"

#include <cmath>
#include <string_view>

#include "core/errors.h"

namespace lblcheck {

const char* to_string(TransportKind kind) {
  switch (kind) {
    case TransportKind::kBuiltin:
      return "builtin";
    case TransportKind::kPluginInProcess:
      return "plugin, in-process";
    case TransportKind::kPluginIsolated:
      return "plugin, isolated";
    case TransportKind::kExec:
      return "exec";
    case TransportKind::kTcp:
      return "tcp";
  }
  return "unknown";
}

TransportKind EstimatorUnderTest::transport() const {
  const std::string_view s = spec;
  if (s.starts_with("builtin:")) return TransportKind::kBuiltin;
  if (s.starts_with("exec:")) return TransportKind::kExec;
  if (s.starts_with("tcp://")) return TransportKind::kTcp;
  return options.in_process ? TransportKind::kPluginInProcess : TransportKind::kPluginIsolated;
}

std::optional<FieldProblem> EstimatorUnderTest::problem() const {
  // An infinite deadline would overflow the clock arithmetic of the wait.
  if (!(options.fix_timeout_s > 0.0) || !std::isfinite(options.fix_timeout_s))
    return FieldProblem{"fix_timeout_s", "must be finite and > 0 s"};
  return std::nullopt;
}

std::unique_ptr<EstimatorClient> EstimatorUnderTest::open() const {
  return open_estimator(spec, options);
}

EstimatorUnderTest EstimatorUnderTest::without_options() const {
  EstimatorUnderTest bare = *this;
  bare.options.options.clear();
  return bare;
}

void add_key_values(const std::vector<std::string>& items, const std::string& where,
                    std::map<std::string, std::string>& into) {
  for (const std::string& kv : items) {
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(where, "expected KEY=VALUE, got '" + kv + "'");
    into[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
}

}  // namespace lblcheck
