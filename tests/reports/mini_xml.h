// Test helper: a strict little XML parser (elements, attributes, text, the
// five predefined entities and numeric references, an optional prolog).
// Enough to prove the JUnit writer's output is well-formed and to read it back.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lblcheck::reports::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // values unescaped
  std::vector<XmlElement> children;
  std::string text;  // concatenated character data, unescaped

  std::vector<const XmlElement*> all(std::string_view element_name) const;  // descendants
  std::string attr(const std::string& key) const;
};

// nullopt with `error` set when the document is not well-formed.
std::optional<XmlElement> parse_xml(std::string_view doc, std::string* error = nullptr);

}  // namespace lblcheck::reports::test
