// `lblcheck arrivals`: the image-method eigen-rays between a source and a
// receiver in a scenario's waveguide, as CSV on stdout, sorted by time.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "core/exit_codes.h"
#include "core/parse_values.h"
#include "oracle/image_method.h"
#include "reports/csv_format.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {
namespace {

struct ArrivalsOptions {
  std::string scenario = "paper";
  std::string source, receiver;
  int max_bounces = -1;  // -1: the scenario's
};

void print_arrivals(const ArrivalsOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  const Vec3 source_end_m = parse_vec3(options.source, "--source");
  const Vec3 receiver_end_m = parse_vec3(options.receiver, "--receiver");
  const int bounces = options.max_bounces >= 0 ? options.max_bounces : scenario.max_bounces;
  const Arrivals arrivals = image_arrivals(scenario.water, source_end_m, receiver_end_m, bounces);
  using reports::CsvField;
  const CsvField header[] = {"index",     "time_s",          "path_m",
                             "amplitude", "surface_bounces", "bottom_bounces"};
  std::string out = reports::csv_line(header);
  for (size_t i = 0; i < arrivals.size(); ++i) {
    const Arrival& a = arrivals[i];
    const CsvField row[] = {i,           a.time_s,          a.path_m,
                            a.amplitude, a.surface_bounces, a.bottom_bounces};
    out += reports::csv_line(row);
  }
  std::cout << out;
  set_exit_code(kExitOk);
}

void setup_arrivals_command(CLI::App& app) {
  auto options = std::make_shared<ArrivalsOptions>();
  auto* command = app.add_subcommand(
      "arrivals",
      "Image-method eigen-rays (direct and every surface-first and bottom-first ray up to the "
      "scenario's max_bounces) between a source and a receiver, as CSV on stdout: "
      "index,time_s,path_m,amplitude,surface_bounces,bottom_bounces, sorted by time. "
      "amplitude = B_i / S_i in 1/m (B_i the product of reflection coefficients, without Q R). "
      "Needs isovelocity water.");
  command
      ->add_option("--scenario", options->scenario,
                   "Scenario: 'paper' (built-in) or a YAML file path; gives the water column")
      ->capture_default_str();
  command
      ->add_option("--source", options->source,
                   "Source position X,Y,Z in metres (x east, y north, z depth down)")
      ->required();
  command
      ->add_option("--receiver", options->receiver,
                   "Receiver position X,Y,Z in metres (x east, y north, z depth down)")
      ->required();
  command->add_option("--max-bounces", options->max_bounces,
                      "Largest number of boundary reflections (count); default: the scenario's "
                      "max_bounces");
  command->callback([options] { print_arrivals(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("arrivals", setup_arrivals_command);

}  // namespace lblcheck::cli
