// The estimator factory: one spec string, whatever the transport.
//   builtin:NAME      a built-in estimator, in-process
//   exec:COMMAND      a program speaking docs/protocol.md on stdin/stdout
//   tcp://HOST:PORT   estimator software on another computer ([IPv6]:PORT too)
//   anything else     a path to a shared-library plugin: isolated in a host
//                     process, or loaded here when options.in_process is set
#include <charconv>
#include <filesystem>
#include <string_view>

#include "core/errors.h"
#include "estimators/builtin_registry.h"
#include "transport/estimator_client.h"
#include "transport/internal/inprocess_client.h"
#include "transport/out_of_process.h"

namespace lblcheck {
namespace {

constexpr std::string_view kBuiltin = "builtin:";
constexpr std::string_view kExec = "exec:";
constexpr std::string_view kTcp = "tcp://";

std::unique_ptr<EstimatorClient> open_tcp(const std::string& spec, std::string_view address,
                                          const EstimatorOptions& options) {
  const size_t colon = address.rfind(':');
  if (colon == std::string_view::npos)
    throw SetupError(spec + ": expected tcp://HOST:PORT (no port given)");
  std::string_view host = address.substr(0, colon);
  const std::string_view port_text = address.substr(colon + 1);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
    host = host.substr(1, host.size() - 2);  // [::1]:5000
  if (host.empty()) throw SetupError(spec + ": expected tcp://HOST:PORT (no host given)");
  unsigned port = 0;
  const auto [end, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || port < 1 || port > 65535)
    throw SetupError(spec + ": the port must be a number in 1..65535");
  return open_tcp_estimator(std::string(host), static_cast<uint16_t>(port), options);
}

}  // namespace

std::unique_ptr<EstimatorClient> open_estimator(const std::string& spec,
                                                const EstimatorOptions& options) {
  const std::string_view s = spec;
  if (s.empty())
    throw SetupError("no estimator given (builtin:NAME, PATH.so, exec:COMMAND, tcp://HOST:PORT)");
  if (s.starts_with(kBuiltin)) return open_builtin_estimator(s.substr(kBuiltin.size()), options);
  if (s.starts_with(kExec)) {
    const std::string command(s.substr(kExec.size()));
    if (command.empty()) throw SetupError(spec + ": no command after exec:");
    return open_exec_estimator(command, options);
  }
  if (s.starts_with(kTcp)) return open_tcp(spec, s.substr(kTcp.size()), options);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec, ec)) {
    std::string hint;
    if (find_builtin(s) != nullptr) hint = " (did you mean builtin:" + spec + "?)";
    throw SetupError(spec + ": no such plugin file" + hint +
                     "; an estimator is builtin:NAME, PATH.so, exec:COMMAND or tcp://HOST:PORT");
  }
  // dlopen searches the library path for a name without a '/', not the
  // current directory: `--estimator libmynav.so` names this file, so load it
  // as ./libmynav.so (which messages then name).
  const std::string path = spec.find('/') == std::string::npos ? "./" + spec : spec;
  if (options.in_process) return open_inprocess_plugin(path, options);
  return open_isolated_plugin(path, options);
}

}  // namespace lblcheck
