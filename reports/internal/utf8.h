// Text that reaches a figure, a page or an XML file may come from a
// misbehaving estimator or a corrupt file; it is made valid UTF-8 first so
// that no writer downstream (cairo, XML parsers, JSON) chokes on it.
#pragma once

#include <string>
#include <string_view>

namespace lblcheck::reports {

// `text` with every invalid or overlong UTF-8 sequence replaced by U+FFFD.
std::string valid_utf8(std::string_view text);

}  // namespace lblcheck::reports
