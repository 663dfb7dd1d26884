#include "replies/internal/arrivals_reply_source.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "acoustics/signal.h"
#include "core/errors.h"
#include "replies/arrivals_grid.h"
#include "replies/bellhop_arrivals.h"
#include "replies/internal/trigger_reply.h"
#include "reports/number_format.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

// A beacon is the file's source when their depths agree to the precision
// Bellhop writes depths to (single precision).
constexpr double kSourceDepthToleranceM = 1e-3;
// Bellhop writes the frequency in full; anything further apart is another run.
constexpr double kFrequencyRelativeTolerance = 1e-6;

class ArrivalsReplySource final : public ReplySource {
 public:
  ArrivalsReplySource(const Scenario& scenario,
                      std::vector<std::shared_ptr<const ArrivalsGrid>> grids, double level,
                      std::string files)
      : tone_(scenario.signal),
        sound_speed_(scenario.water.sound_speed),
        level_(level),
        grids_(std::move(grids)),
        files_(std::move(files)) {
    for (const Beacon& b : scenario.beacons) beacons_.push_back(b.pos_end_m);
  }

  size_t beacon_count() const override { return beacons_.size(); }
  std::vector<BeaconReply> replies(const Vec3& vehicle_end_m) const override {
    std::vector<BeaconReply> out(beacons_.size());
    for (size_t b = 0; b < out.size(); ++b) out[b] = reply(b, vehicle_end_m);
    return out;
  }
  BeaconReply reply(size_t b, const Vec3& vehicle_end_m) const override {
    if (touches_beacon(vehicle_end_m, beacons_[b])) return immediate_reply();
    const Vec3 d = vehicle_end_m - beacons_[b];
    const std::optional<Arrivals> arrivals = grids_[b]->at(
        std::hypot(d.x(), d.y()), vehicle_end_m.z(), sound_speed_.at(vehicle_end_m.z()));
    if (!arrivals) return {};  // outside the file's receivers: nothing known there
    return reply_from_trigger(detect_trigger(*arrivals, tone_, level_));
  }
  std::string describe() const override {
    return "arr " + files_ + " (Bellhop arrivals, trigger " + std::to_string(level_) + ")";
  }

 private:
  ToneBurst tone_;
  SoundSpeedProfile sound_speed_;  // between receiver depths (ArrivalsGrid::at)
  double level_;
  std::vector<Vec3> beacons_;
  std::vector<std::shared_ptr<const ArrivalsGrid>> grids_;  // per beacon, scenario order
  std::string files_;
};

// Which file each beacon's arrivals come from, scenario order.
std::vector<std::filesystem::path> files_per_beacon(const std::string& spec,
                                                    const Scenario& scenario) {
  std::vector<std::filesystem::path> out(scenario.beacons.size());
  const auto index_of = [&](const std::string& id) -> std::optional<std::size_t> {
    for (std::size_t b = 0; b < scenario.beacons.size(); ++b)
      if (scenario.beacons[b].id == id) return b;
    return std::nullopt;
  };
  std::string ids;
  for (const Beacon& b : scenario.beacons) ids += (ids.empty() ? "" : ", ") + b.id;
  if (spec.find('=') != std::string::npos) {
    std::vector<bool> given(out.size(), false);
    std::size_t start = 0;
    while (start <= spec.size()) {
      const std::size_t comma = std::min(spec.find(',', start), spec.size());
      const std::string item = spec.substr(start, comma - start);
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
        throw InputError::option("times", "arr: item '" + item + "' is not BEACON=FILE.arr");
      }
      const std::string id = item.substr(0, eq);
      const std::optional<std::size_t> b = index_of(id);
      if (!b) {
        throw InputError::option(
            "times", "arr: no beacon '" + id + "' in the scenario; its beacons: " + ids);
      }
      if (given[*b]) throw InputError::option("times", "arr: beacon " + id + " is given twice");
      given[*b] = true;
      out[*b] = item.substr(eq + 1);
      start = comma + 1;
    }
    std::string missing;
    for (std::size_t b = 0; b < out.size(); ++b)
      if (!given[b]) missing += (missing.empty() ? "" : ", ") + scenario.beacons[b].id;
    if (!missing.empty()) {
      throw InputError::option("times", "arr: no arrivals file for beacon(s) " + missing +
                                            " (give BEACON=FILE.arr for every beacon)");
    }
    return out;
  }
  const std::filesystem::path path(spec);
  if (std::filesystem::is_directory(path)) {
    for (std::size_t b = 0; b < out.size(); ++b)
      out[b] = path / ("lblcheck_" + scenario.beacons[b].id + ".arr");
    return out;
  }
  for (std::filesystem::path& p : out) p = path;
  return out;
}

}  // namespace

std::unique_ptr<ReplySource> make_arrivals_reply_source(const std::string& files,
                                                        const Scenario& scenario,
                                                        double trigger_level) {
  if (files.empty()) {
    throw InputError::option("times",
                             "arr: needs a file, arr:FILE.arr, arr:B1=FILE.arr,... or arr:DIR");
  }
  const std::vector<std::filesystem::path> paths = files_per_beacon(files, scenario);
  // Each file read once, each of its source depths prepared once.
  std::map<std::string, BellhopArrivals> loaded;
  std::map<std::pair<std::string, std::size_t>, std::shared_ptr<const ArrivalsGrid>> prepared;
  std::vector<std::shared_ptr<const ArrivalsGrid>> grids;
  for (std::size_t b = 0; b < paths.size(); ++b) {
    const Beacon& beacon = scenario.beacons[b];
    const std::string key = paths[b].string();
    if (!std::filesystem::exists(paths[b])) {
      throw InputError::option(
          "times", "arr: beacon " + beacon.id + "'s arrivals file " + key + " does not exist");
    }
    auto it = loaded.find(key);
    if (it == loaded.end()) {
      it = loaded.emplace(key, read_bellhop_arrivals(paths[b])).first;
      const double f_file = it->second.frequency_hz, f_tone = scenario.signal.frequency_hz;
      if (!(std::abs(f_file - f_tone) <= kFrequencyRelativeTolerance * f_tone)) {
        throw InputError(key, "freq",
                         "the arrivals were computed at " + reports::format_round_trip(f_file) +
                             " Hz, the scenario's tone burst is " +
                             reports::format_round_trip(f_tone) +
                             " Hz (signal.frequency_hz): amplitudes and boundary phases "
                             "depend on it; run Bellhop at the burst's frequency");
      }
    }
    const BellhopArrivals& file = it->second;
    std::optional<std::size_t> source_index;
    std::string depths;
    for (std::size_t s = 0; s < file.source_depths_m.size(); ++s) {
      depths += (depths.empty() ? "" : ", ") + reports::format_round_trip(file.source_depths_m[s]);
      if (std::abs(file.source_depths_m[s] - beacon.pos_end_m.z()) <= kSourceDepthToleranceM &&
          !source_index)
        source_index = s;
    }
    if (!source_index) {
      throw InputError(key, "Sz",
                       "no source depth at beacon " + beacon.id + "'s depth " +
                           reports::format_round_trip(beacon.pos_end_m.z()) +
                           " m (the file's source depths: " + depths + " m)");
    }
    auto& grid = prepared[{key, *source_index}];
    if (!grid) grid = std::make_shared<const ArrivalsGrid>(file, *source_index);
    grids.push_back(grid);
  }
  return std::make_unique<ArrivalsReplySource>(scenario, std::move(grids), trigger_level, files);
}

}  // namespace lblcheck
