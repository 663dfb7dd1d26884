// Writing and reading fuzz reproducers (see reproducer.h).
#include "fuzz/reproducer.h"

#include <fstream>

#include "core/errors.h"
#include "scenarios/scenario.h"

namespace lblcheck::fuzz {
namespace {
constexpr const char* kMagic = "# lblcheck-fuzz";
}

std::string reproducer_text(const ReproducerHeader& header, const PropertyResult& result,
                            const std::string& estimator_spec,
                            const std::map<std::string, std::string>& estimator_options) {
  Scenario s;
  s.name = "fuzz-" + signature_slug(header.signature);
  s.source = "lblcheck fuzz";
  s.beacons = result.config.beacons;
  s.turnaround_s = result.config.turnaround_s;
  // The reply times are recorded below; the clocks that made them need not be.
  s.ranging.one_way = result.config.one_way;
  s.water.sound_speed.depth_m = {0.0};
  s.water.sound_speed.speed_mps = {result.config.sound_speed_mps};
  double deepest = 20.0;
  for (const Beacon& b : s.beacons) deepest = std::max(deepest, b.pos_end_m.z() + 5.0);
  if (std::isfinite(result.truth_end_m.z()))
    deepest = std::max(deepest, result.truth_end_m.z() + 5.0);
  s.water.depth_m = deepest;
  s.estimator.spec = estimator_spec;
  s.estimator.options = estimator_options;
  // A sequence's earlier pings come first: the estimator sees them in order.
  for (size_t i = 0; i < result.earlier_pings.size(); ++i) {
    const Ping& ping = result.earlier_pings[i];
    PingRecord before;
    before.t_s = ping.t_s;
    before.twtt_s = ping.twtt_s;
    before.depth_m = ping.depth_m;
    before.prior_pos_end_m = ping.prior_pos_end_m;
    if (i < result.earlier_truths_end_m.size())
      before.true_pos_end_m = result.earlier_truths_end_m[i];
    before.note = "fuzz " + std::string(to_string(header.property)) + ": earlier ping " +
                  std::to_string(i + 1) + " of the sequence";
    s.pings.push_back(before);
  }
  PingRecord rec;
  rec.t_s = result.ping.t_s;
  rec.twtt_s = result.ping.twtt_s;
  rec.depth_m = result.ping.depth_m;
  rec.prior_pos_end_m = result.ping.prior_pos_end_m;
  rec.true_pos_end_m = result.truth_end_m;
  rec.note = std::string("fuzz ") + to_string(header.property) + ": " + result.detail;
  s.pings.push_back(rec);
  std::string out = std::string(kMagic) + " property=" + to_string(header.property) +
                    " signature=" + header.signature + " genome=" + genome_to_text(header.genome) +
                    "\n";
  out += "# Replay: lblcheck fuzz --estimator SPEC --replay THIS_FILE (re-checks the property)\n";
  out += "#     or: lblcheck replay THIS_FILE --estimator SPEC (judged like a sweep cell)\n";
  out += scenario_to_yaml(s);
  return out;
}

bool is_fuzz_reproducer(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  return in && std::getline(in, line) && line.rfind(kMagic, 0) == 0;
}

ReproducerHeader read_reproducer_header(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot read the reproducer");
  std::string line;
  std::getline(in, line);
  if (line.rfind(kMagic, 0) != 0)
    throw InputError(file.string() + ":1", "not a fuzz reproducer (no '# lblcheck-fuzz' line)");
  const auto field = [&](const std::string& key) {
    const size_t at = line.find(" " + key + "=");
    if (at == std::string::npos)
      throw InputError(file.string() + ":1", key, "missing in the lblcheck-fuzz line");
    const size_t from = at + key.size() + 2;
    return line.substr(from, line.find(' ', from) - from);
  };
  ReproducerHeader h;
  const auto p = parse_property(field("property"));
  if (!p) throw InputError(file.string() + ":1", "property", "unknown property");
  h.property = *p;
  h.signature = field("signature");
  if (!genome_from_text(field("genome"), &h.genome))
    throw InputError(file.string() + ":1", "genome", "malformed or out of range");
  return h;
}

std::string signature_slug(const std::string& signature) {
  std::string out = signature;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '-';
  return out;
}

}  // namespace lblcheck::fuzz
