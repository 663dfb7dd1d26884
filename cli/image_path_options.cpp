#include "cli/image_path_options.h"

#include "cli/scenario_option.h"
#include "core/parse_values.h"

namespace lblcheck::cli {

void add_image_path_options(CLI::App& command, ImagePathOptions& options,
                            const std::string& scenario_gives) {
  add_scenario_option(command, options.scenario, ScenarioDefault::kPaper,
                      "gives " + scenario_gives);
  command
      .add_option("--source", options.source,
                  "Source position X,Y,Z in metres (x east, y north, z depth down)")
      ->required();
  command
      .add_option("--receiver", options.receiver,
                  "Receiver position X,Y,Z in metres (x east, y north, z depth down)")
      ->required();
  command
      .add_option("--max-bounces", options.max_bounces,
                  "Largest number of boundary reflections (count); default: the scenario's "
                  "max_bounces")
      ->check(CLI::NonNegativeNumber);
}

ImagePath trace_image_path(const ImagePathOptions& options) {
  ImagePath path;
  path.scenario = load_scenario(options.scenario);
  path.source_end_m = parse_vec3(options.source, "--source");
  path.receiver_end_m = parse_vec3(options.receiver, "--receiver");
  const int bounces = options.max_bounces >= 0 ? options.max_bounces : path.scenario.max_bounces;
  path.arrivals =
      image_arrivals(path.scenario.water, path.source_end_m, path.receiver_end_m, bounces);
  return path;
}

}  // namespace lblcheck::cli
