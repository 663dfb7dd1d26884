// Fuzz reproducer files: a scenario (scenario_to_yaml) holding the failing
// ping under `pings:` and the estimator under `estimator:`, replayable by
// `lblcheck replay`, with a first comment line that `lblcheck fuzz --replay`
// and the corpus replay read back (the property and the exact genome), so a
// corpus entry re-checks the very property that failed, bit-for-bit.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "fuzz/checks.h"

namespace lblcheck::fuzz {

struct ReproducerHeader {
  Property property = Property::kExact;
  std::string signature;
  Genome genome;
};

// The YAML text of a reproducer (header comment + scenario).
std::string reproducer_text(const ReproducerHeader& header, const PropertyResult& result,
                            const std::string& estimator_spec,
                            const std::map<std::string, std::string>& estimator_options);

// Whether the file starts with a fuzz reproducer's header line.
bool is_fuzz_reproducer(const std::filesystem::path& file);

// Reads the header line of a reproducer. Throws InputError naming the file.
ReproducerHeader read_reproducer_header(const std::filesystem::path& file);

// A file-name-safe form of a signature ("exact/WRONG_FIX/mirror" -> "exact-WRONG_FIX-mirror").
std::string signature_slug(const std::string& signature);

}  // namespace lblcheck::fuzz
