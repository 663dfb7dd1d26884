#include "transport/host_port.h"

#include <charconv>

namespace lblcheck::wire {

std::optional<HostPort> parse_host_port(std::string_view text, bool allow_port_zero,
                                        std::string* why) {
  const size_t colon = text.rfind(':');
  if (colon == std::string_view::npos) {
    *why = "expected HOST:PORT (no port given)";
    return std::nullopt;
  }
  std::string_view host = text.substr(0, colon);
  const std::string_view port_text = text.substr(colon + 1);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  } else if (host.find(':') != std::string_view::npos) {
    *why = "an IPv6 address needs brackets: [ADDRESS]:PORT, e.g. [::1]:5555";
    return std::nullopt;
  }
  if (host.empty()) {
    *why = "expected HOST:PORT (no host given)";
    return std::nullopt;
  }
  unsigned port = 0;
  const auto [end, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  const unsigned lowest = allow_port_zero ? 0 : 1;
  if (port_text.empty() || ec != std::errc() || end != port_text.data() + port_text.size() ||
      port < lowest || port > 65535) {
    *why = "the port must be a number in " + std::to_string(lowest) + "..65535, got '" +
           std::string(port_text) + "'";
    return std::nullopt;
  }
  return HostPort{std::string(host), static_cast<uint16_t>(port)};
}

std::string host_port_text(const std::string& host, uint16_t port) {
  return (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" +
         std::to_string(port);
}

}  // namespace lblcheck::wire
