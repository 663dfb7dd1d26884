#include "reports/internal/plot_text.h"

#include "reports/internal/utf8.h"

namespace lblcheck::reports {

std::string plot_text(std::string_view text) {
  const std::string clean = valid_utf8(text);
  std::string out;
  out.reserve(clean.size());
  for (const char c : clean) {
    if (c == '#') {
      out += "##";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      out += ' ';  // a newline in a label would draw as a box
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace lblcheck::reports
