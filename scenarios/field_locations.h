// Where each field of a parsed scenario file came from, so that checks made
// after parsing (a beacon below the bottom, a ping with too few replies) can
// still point the user at a line and column.
#pragma once

#include <map>
#include <string>

namespace lblcheck {

class FieldLocations {
 public:
  explicit FieldLocations(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  // Records a field path ("beacons[2].z_m") at a 0-based line and column,
  // as yaml-cpp reports them; negative values mean "unknown".
  void record(const std::string& path, int line0, int column0);
  // "file:line:column" (1-based) of `path` or of its nearest recorded
  // ancestor ("beacons[2].z_m" -> "beacons[2]" -> "beacons"); just the file
  // name when nothing was recorded (a scenario built in code).
  std::string where(const std::string& path) const;

  // "file:line:column" for a 0-based position (just the file if unknown).
  static std::string format(const std::string& source, int line0, int column0);
  // The path one level up: "a.b[3]" -> "a.b", "a.b" -> "a", "a" -> "".
  static std::string parent_path(const std::string& path);

 private:
  struct Position {
    int line0 = -1;
    int column0 = -1;
  };
  std::string source_;
  std::map<std::string, Position> positions_;
};

}  // namespace lblcheck
