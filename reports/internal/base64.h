// Base64 (RFC 4648, with padding), used to embed figures in self-contained
// HTML pages as data URIs.
#pragma once

#include <string>
#include <string_view>

namespace lblcheck::reports {

std::string base64_encode(std::string_view bytes);

}  // namespace lblcheck::reports
