// Escaping for HTML and XML text and attribute values (the same rules serve
// both: the five special characters become entities).
#pragma once

#include <string>
#include <string_view>

namespace lblcheck::reports {

// `text` made valid UTF-8, with & < > " ' as entities and the control
// characters XML 1.0 forbids (all below U+0020 except tab, LF, CR) replaced
// by U+FFFD, so the result is safe in element content and quoted attributes.
std::string escape_markup(std::string_view text);

}  // namespace lblcheck::reports
