#include "reports/json_io.h"

#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace lblcheck::reports {

std::string json_text(const nlohmann::json& value) {
  // nlohmann's serializer already writes non-finite numbers as null; the
  // replace handler keeps a bad byte from an estimator's message from
  // aborting the whole report.
  return value.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

void write_json(const std::filesystem::path& path, const nlohmann::json& value) {
  write_file_atomic(path, json_text(value));
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open JSON file");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string() + ":byte " + std::to_string(e.byte),
                     "not valid JSON: " + std::string(e.what()));
  }
}

}  // namespace lblcheck::reports
