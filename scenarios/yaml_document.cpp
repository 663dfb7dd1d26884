#include "scenarios/yaml_document.h"

#include <yaml-cpp/eventhandler.h>

#include <sstream>

#include "core/errors.h"
#include "scenarios/field_locations.h"

namespace lblcheck {
namespace {

// Notes where each document starts; the events themselves are not needed.
class DocumentStarts : public YAML::EventHandler {
 public:
  YAML::Mark last_start;
  void OnDocumentStart(const YAML::Mark& mark) override { last_start = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

[[noreturn]] void malformed(const std::string& source, const YAML::Mark& mark,
                            const std::string& what) {
  throw InputError(
      yaml_location(source, mark), "",
      "malformed YAML: " + what + "; check the indentation, colons, brackets and quotes near here");
}

}  // namespace

std::string yaml_location(const std::string& source, const YAML::Mark& mark) {
  return FieldLocations::format(source, mark.line, mark.column);
}

YAML::Node load_single_yaml_document(const std::string& text, const std::string& source) {
  // First pass with the event parser, at most two documents deep: yaml-cpp
  // 0.7's LoadAll never returns on a stray ',' at the top level (it yields
  // the same empty document forever), so documents are counted here with a
  // bound and a no-progress check instead.
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts starts;
    if (parser.HandleNextDocument(starts)) {
      const YAML::Mark first = starts.last_start;
      if (parser.HandleNextDocument(starts)) {
        const YAML::Mark second = starts.last_start;
        if (second.pos == first.pos) {
          malformed(source, second, "unexpected ',' or other text the parser cannot read");
        }
        throw InputError(yaml_location(source, second), "",
                         "more than one YAML document ('---'); a scenario file holds exactly one");
      }
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    malformed(source, e.mark, e.msg);
  }
}

}  // namespace lblcheck
