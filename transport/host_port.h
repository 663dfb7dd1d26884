// "HOST:PORT" as every TCP option takes it (tcp://HOST:PORT, hil-serve
// --listen, lblcheck-plugin-host --listen/--connect): HOST a name
// (localhost), an IPv4 address or an IPv6 one in brackets ([::1]:5555).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lblcheck::wire {

struct HostPort {
  std::string host;  // without the brackets of an IPv6 address
  uint16_t port = 0;
};

// nullopt with *why set ("no port given", "the port must be ...") when the
// text is not HOST:PORT; port 0 ("any free port") only when allowed.
std::optional<HostPort> parse_host_port(std::string_view text, bool allow_port_zero,
                                        std::string* why);

// HOST:PORT back, with the brackets an IPv6 address needs.
std::string host_port_text(const std::string& host, uint16_t port);

}  // namespace lblcheck::wire
