// Typed, located access to a parsed YAML tree. Every read names the field
// path ("beacons[2].z_m") and the line and column it came from, and refuses
// what the scenario format does not allow: unknown or repeated keys, a value
// of the wrong type, NaN or infinity where a finite number is needed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry.h"
#include "scenarios/field_locations.h"

namespace lblcheck {

// A YAML node with the field path that leads to it and where it was written
// (0-based, as yaml-cpp counts; -1 = unknown).
struct LocatedNode {
  YAML::Node node;
  std::string path;  // "" for the document itself
  int line0 = -1;
  int column0 = -1;
};

class YamlReader {
 public:
  using Fields = std::map<std::string, LocatedNode, std::less<>>;

  explicit YamlReader(FieldLocations& locations) : locations_(locations) {}

  // Throws InputError at `at` ("file:line:column", field path, message).
  [[noreturn]] void fail(const LocatedNode& at, const std::string& message) const;

  // The entries of a mapping whose keys are all in `allowed`, each once.
  Fields mapping(const LocatedNode& at, std::initializer_list<std::string_view> allowed);
  // The elements of a sequence ("[a, b]" or "- a" lines).
  std::vector<LocatedNode> sequence(const LocatedNode& at);

  double number(const LocatedNode& at) const;  // finite
  // A round-trip time: finite, +-.inf (deliberately bad input for estimator
  // tests), or NaN for "no reply" written as null, ~, an empty value or .nan.
  double reply_time(const LocatedNode& at) const;
  int integer(const LocatedNode& at) const;
  bool boolean(const LocatedNode& at) const;
  std::string text(const LocatedNode& at) const;  // any scalar, quoted or not
  Vec3 vec3(const LocatedNode& at);               // [x, y, z], finite

  // Looks up `key` among `fields`; nullptr when absent.
  static const LocatedNode* find(const Fields& fields, std::string_view key);
  // Like find, but a missing key is an error at `parent`; `example` shows the
  // line to add ("depth_m: 20").
  const LocatedNode& require(const Fields& fields, const LocatedNode& parent, std::string_view key,
                             std::string_view example) const;

  // Read `key` into `target` when present; an absent key keeps the default.
  void optional_number(const Fields& fields, std::string_view key, double& target) const;
  void optional_integer(const Fields& fields, std::string_view key, int& target) const;
  void optional_boolean(const Fields& fields, std::string_view key, bool& target) const;
  void optional_text(const Fields& fields, std::string_view key, std::string& target) const;

 private:
  // Refuses anything but an unquoted, untagged-as-string scalar: a quoted
  // "10" is text in YAML, and reading it as a number would hide a mistake.
  const std::string& plain_scalar(const LocatedNode& at, std::string_view expected) const;

  FieldLocations& locations_;
};

// How a node is described in messages: "an empty value", "a list", "'abc'".
std::string describe_node(const YAML::Node& node);

}  // namespace lblcheck
