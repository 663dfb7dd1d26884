// Reads the one YAML document of a scenario file, turning every way the text
// can fail to be a single YAML document into an InputError with a position.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace lblcheck {

// The document's root (Null for an empty file). Throws InputError
// "source:line:column: malformed YAML: ..." for text that is not YAML, and
// for more than one document.
YAML::Node load_single_yaml_document(const std::string& text, const std::string& source);

// "source:line:column" of a place in the YAML text (1-based, as editors count).
std::string yaml_location(const std::string& source, const YAML::Mark& mark);

}  // namespace lblcheck
