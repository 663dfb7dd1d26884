#include "scenarios/yaml_reader.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include "core/errors.h"
#include "scenarios/yaml_numbers.h"

namespace lblcheck {
namespace {

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

// Levenshtein distance, for "did you mean" on misspelt keys.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The allowed key the user most likely meant: one the key begins (a unit
// suffix left off: "depth" for "depth_m"), else the nearest by edit distance
// if that is a plausible typo. Empty when nothing is close.
std::string_view closest_key(std::string_view key,
                             std::initializer_list<std::string_view> allowed) {
  for (auto option : allowed) {
    if (!key.empty() && option.rfind(key, 0) == 0) {
      return option;
    }
  }
  // Nearest by edit distance; ties go to the longer shared beginning
  // ("opts" -> "options", not "spec").
  std::string_view closest;
  size_t best = key.size() >= 4 ? 4 : 3;  // a typo, not another field
  size_t best_prefix = 0;
  for (auto option : allowed) {
    const size_t d = edit_distance(key, option);
    size_t prefix = 0;
    while (prefix < key.size() && prefix < option.size() && key[prefix] == option[prefix]) {
      ++prefix;
    }
    if (d < best || (d == best && !closest.empty() && prefix > best_prefix)) {
      best = d;
      best_prefix = prefix;
      closest = option;
    }
  }
  return closest;
}

std::string unknown_key_message(std::string_view key, const std::string& parent,
                                std::initializer_list<std::string_view> allowed) {
  std::string message = "unknown key '" + std::string(key) + "'";
  message += parent.empty() ? " at the top level" : " in '" + parent + "'";
  if (const std::string_view closest = closest_key(key, allowed); !closest.empty()) {
    message += "; did you mean '" + std::string(closest) + "'?";
  } else {
    message += ".";
  }
  std::string list;
  for (auto option : allowed) {
    list += (list.empty() ? "" : ", ") + std::string(option);
  }
  return message + " Allowed keys: " + list + " (see docs/scenario-format.md)";
}

LocatedNode locate(const YAML::Node& node, std::string path, const YAML::Mark& mark) {
  return LocatedNode{node, std::move(path), mark.line, mark.column};
}

}  // namespace

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "an empty value";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      break;
  }
  std::string text = node.Scalar();
  if (text.size() > 40) {
    text = text.substr(0, 37) + "...";
  }
  return (node.Tag() == "!" ? "the quoted text \"" : "'") + text + (node.Tag() == "!" ? "\"" : "'");
}

void YamlReader::fail(const LocatedNode& at, const std::string& message) const {
  throw InputError(FieldLocations::format(locations_.source(), at.line0, at.column0), at.path,
                   message);
}

YamlReader::Fields YamlReader::mapping(const LocatedNode& at,
                                       std::initializer_list<std::string_view> allowed) {
  if (!at.node.IsMap()) {
    fail(at, "expected a mapping of 'key: value' entries, got " + describe_node(at.node));
  }
  Fields fields;
  for (auto it = at.node.begin(); it != at.node.end(); ++it) {
    const YAML::Mark key_mark = it->first.Mark();
    const LocatedNode key_at = locate(it->first, at.path, key_mark);
    if (!it->first.IsScalar()) {
      fail(key_at, "a key must be a plain name, got " + describe_node(it->first));
    }
    const std::string& key = it->first.Scalar();
    const std::string path = child_path(at.path, key);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      fail(locate(it->first, path, key_mark), unknown_key_message(key, at.path, allowed));
    }
    if (fields.count(key) != 0) {
      fail(locate(it->first, path, key_mark), "key '" + key + "' appears twice; keep one of them");
    }
    // The key's mark, not the value's: yaml-cpp places an empty value's mark
    // at the next token, often on another line.
    LocatedNode child = locate(it->second, path, key_mark);
    locations_.record(path, child.line0, child.column0);
    fields.emplace(key, std::move(child));
  }
  return fields;
}

std::vector<LocatedNode> YamlReader::sequence(const LocatedNode& at) {
  if (!at.node.IsSequence()) {
    fail(at, "expected a list ('[a, b]' or '- a' lines), got " + describe_node(at.node));
  }
  std::vector<LocatedNode> elements;
  elements.reserve(at.node.size());
  for (size_t i = 0; i < at.node.size(); ++i) {
    const YAML::Node element = at.node[i];
    YAML::Mark mark = element.Mark();
    if (element.IsNull() || mark.line < 0) {
      mark = YAML::Mark{};
      mark.line = at.line0;
      mark.column = at.column0;
    }
    LocatedNode child = locate(element, at.path + "[" + std::to_string(i) + "]", mark);
    locations_.record(child.path, child.line0, child.column0);
    elements.push_back(std::move(child));
  }
  return elements;
}

const std::string& YamlReader::plain_scalar(const LocatedNode& at,
                                            std::string_view expected) const {
  const std::string& tag = at.node.Tag();
  const bool is_text = tag == "!" || tag == "tag:yaml.org,2002:str";
  if (!at.node.IsScalar() || is_text) {
    std::string message = "expected " + std::string(expected) + ", got " + describe_node(at.node);
    if (is_text && at.node.IsScalar()) {
      message += "; remove the quotes";
    }
    fail(at, message);
  }
  return at.node.Scalar();
}

double YamlReader::number(const LocatedNode& at) const {
  const std::string& text = plain_scalar(at, "a number");
  double value = 0.0;
  switch (parse_yaml_double(text, value)) {
    case NumberStatus::kOk:
      return value;
    case NumberStatus::kNotFinite:
      fail(at, "'" + text + "' is not allowed here: the value must be a finite number");
    case NumberStatus::kOutOfRange:
      fail(at, "'" + text + "' is too large for a number");
    case NumberStatus::kNotANumber:
      break;
  }
  fail(at, "expected a number, got " + describe_node(at.node));
}

double YamlReader::reply_time(const LocatedNode& at) const {
  if (at.node.IsNull()) {
    return std::nan("");
  }
  const std::string& text = plain_scalar(at, "a reply time in seconds, or null for no reply");
  double value = 0.0;
  switch (parse_yaml_double(text, value)) {
    case NumberStatus::kOk:
    case NumberStatus::kNotFinite:
      return value;
    case NumberStatus::kOutOfRange:
      fail(at, "'" + text + "' is too large for a number; write .inf for an infinite time");
    case NumberStatus::kNotANumber:
      break;
  }
  fail(at, "expected a reply time in seconds, or null for no reply, got " + describe_node(at.node));
}

int YamlReader::integer(const LocatedNode& at) const {
  const std::string& text = plain_scalar(at, "a whole number");
  long long value = 0;
  const NumberStatus status = parse_yaml_int(text, value);
  if (status == NumberStatus::kOk && value >= INT_MIN && value <= INT_MAX) {
    return static_cast<int>(value);
  }
  if (status == NumberStatus::kOk || status == NumberStatus::kOutOfRange) {
    fail(at, "'" + text + "' is too large for a whole number");
  }
  fail(at, "expected a whole number (like 10, not 10.5 or 1e1), got " + describe_node(at.node));
}

bool YamlReader::boolean(const LocatedNode& at) const {
  const std::string& text = plain_scalar(at, "true or false");
  if (text == "true" || text == "True" || text == "TRUE") {
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE") {
    return false;
  }
  fail(at, "expected true or false, got " + describe_node(at.node));
}

std::string YamlReader::text(const LocatedNode& at) const {
  if (!at.node.IsScalar()) {
    fail(at, "expected text, got " + describe_node(at.node));
  }
  return at.node.Scalar();
}

Vec3 YamlReader::vec3(const LocatedNode& at) {
  const std::vector<LocatedNode> elements = sequence(at);
  if (elements.size() != 3) {
    fail(at,
         "expected a position [x_m, y_m, z_m] (3 numbers), got " + std::to_string(elements.size()));
  }
  return Vec3(number(elements[0]), number(elements[1]), number(elements[2]));
}

const LocatedNode* YamlReader::find(const Fields& fields, std::string_view key) {
  const auto it = fields.find(key);
  return it == fields.end() ? nullptr : &it->second;
}

const LocatedNode& YamlReader::require(const Fields& fields, const LocatedNode& parent,
                                       std::string_view key, std::string_view example) const {
  if (const LocatedNode* node = find(fields, key)) {
    return *node;
  }
  LocatedNode at = parent;
  at.path = child_path(parent.path, key);
  fail(at, "missing required field '" + std::string(key) + "'" +
               (parent.path.empty() ? "" : " in '" + parent.path + "'") + "; add '" +
               std::string(example) + "'");
}

void YamlReader::optional_number(const Fields& fields, std::string_view key, double& target) const {
  if (const LocatedNode* node = find(fields, key)) {
    target = number(*node);
  }
}

void YamlReader::optional_integer(const Fields& fields, std::string_view key, int& target) const {
  if (const LocatedNode* node = find(fields, key)) {
    target = integer(*node);
  }
}

void YamlReader::optional_boolean(const Fields& fields, std::string_view key, bool& target) const {
  if (const LocatedNode* node = find(fields, key)) {
    target = boolean(*node);
  }
}

void YamlReader::optional_text(const Fields& fields, std::string_view key,
                               std::string& target) const {
  if (const LocatedNode* node = find(fields, key)) {
    target = text(*node);
  }
}

}  // namespace lblcheck
