// Text for PLplot: '#' is PLplot's escape character ("#u" superscript,
// "#g" Greek), so a label such as "beacon #2" must be escaped or it garbles.
#pragma once

#include <string>
#include <string_view>

namespace lblcheck::reports {

// Valid UTF-8, control characters dropped, '#' doubled (a literal '#').
std::string plot_text(std::string_view text);

}  // namespace lblcheck::reports
