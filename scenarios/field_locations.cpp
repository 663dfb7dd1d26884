#include "scenarios/field_locations.h"

namespace lblcheck {

void FieldLocations::record(const std::string& path, int line0, int column0) {
  positions_[path] = Position{line0, column0};
}

std::string FieldLocations::where(const std::string& path) const {
  std::string p = path;
  while (true) {
    if (auto it = positions_.find(p); it != positions_.end()) {
      return format(source_, it->second.line0, it->second.column0);
    }
    if (p.empty()) {
      return source_;
    }
    p = parent_path(p);
  }
}

std::string FieldLocations::format(const std::string& source, int line0, int column0) {
  if (line0 < 0) {
    return source;
  }
  // Appended piecewise: `":" + std::to_string(...)` trips a false GCC 12
  // -Wrestrict warning.
  std::string out = source;
  out += ':';
  out += std::to_string(line0 + 1);
  if (column0 >= 0) {
    out += ':';
    out += std::to_string(column0 + 1);
  }
  return out;
}

std::string FieldLocations::parent_path(const std::string& path) {
  const auto cut = path.find_last_of(".[");
  return cut == std::string::npos ? std::string() : path.substr(0, cut);
}

}  // namespace lblcheck
