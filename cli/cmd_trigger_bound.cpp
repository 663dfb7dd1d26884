// `lblcheck trigger-bound`: the paper's upper bound on the trigger level,
// A = R Q / r_max, the weakest direct-path voltage at the largest range. A
// level above it can make a far receiver reply late (on a later arrival) or
// not at all.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "acoustics/signal.h"
#include "cli/command_registry.h"
#include "cli/scenario_option.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "reports/number_format.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct TriggerBoundOptions {
  std::optional<double> r_max_m;
  std::string scenario;  // empty: none
};

struct LargestRange {
  double r_m = 0.0;
  std::string beacon_id;
  int grid_index = -1;
};

LargestRange largest_beacon_to_grid_range(const Scenario& scenario) {
  LargestRange best;
  for (int i = 0; i < scenario.grid.size(); ++i) {
    const Vec3 p = scenario.grid.point(i);
    for (const Beacon& b : scenario.beacons) {
      const double r_m = (p - b.pos_end_m).norm();
      if (r_m > best.r_m) {
        best = {r_m, b.id, i};
      }
    }
  }
  return best;
}

std::string six_digits(double v) {
  return reports::format_significant(v, 6);
}

void print_bounds(const TriggerBoundOptions& options) {
  if (!options.r_max_m && options.scenario.empty()) {
    throw InputError("trigger-bound", "give --r-max-m (metres) and/or --scenario");
  }
  std::optional<Scenario> scenario;
  if (!options.scenario.empty()) {
    scenario = load_scenario(options.scenario);
  }
  const ToneBurst tone = scenario ? scenario->signal : ToneBurst{};
  std::string out;
  if (options.r_max_m) {
    out += "r_max_m=" + six_digits(*options.r_max_m) +
           " trigger_level_bound=" + six_digits(trigger_level_bound(tone, *options.r_max_m)) + "\n";
  }
  if (scenario) {
    if (scenario->beacons.empty() || scenario->grid.size() < 1) {
      throw InputError(scenario->source, "beacons/receiver_grid",
                       "the scenario needs beacons and a receiver grid for its largest range");
    }
    const LargestRange far = largest_beacon_to_grid_range(*scenario);
    const double bound = trigger_level_bound(tone, far.r_m);
    out += "scenario=" + scenario->name + " r_max_m=" + six_digits(far.r_m) + " (beacon " +
           far.beacon_id + " to grid point " + std::to_string(far.grid_index) +
           ") trigger_level_bound=" + six_digits(bound) + "\n";
    for (double level : scenario->trigger_levels) {
      out += "  trigger level " + six_digits(level) +
             (level <= bound ? ": at or below the bound\n"
                             : ": ABOVE the bound: the farthest receivers may reply late (on a "
                               "later arrival) or not at all\n");
    }
  }
  std::cout << out;
  set_exit_code(kExitOk);
}

void setup_trigger_bound_command(CLI::App& app) {
  auto options = std::make_shared<TriggerBoundOptions>();
  auto* command = app.add_subcommand(
      "trigger-bound",
      "Upper bound on the trigger level, A = R Q / r_max (volts; the paper: 0.0067 for "
      "r_max = 150 m). With --scenario, also the bound for that scenario's largest "
      "beacon-to-grid-point range, and how its trigger levels compare.");
  command->add_option("--r-max-m,--r-max", options->r_max_m,
                      "Largest beacon-receiver range, metres (> 0)");
  add_scenario_option(*command, options->scenario, ScenarioDefault::kOptional,
                      "its Q R is used and its largest beacon-to-grid-point range (metres) is "
                      "reported");
  command->callback([options] { print_bounds(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("trigger-bound",
                          "upper bound on the trigger level, R Q / r_max (the paper's 0.0067 V)",
                          setup_trigger_bound_command);

}  // namespace lblcheck::cli
