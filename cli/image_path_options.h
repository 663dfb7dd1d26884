// The options `arrivals` and `signal` share: a scenario's waveguide and one
// source-receiver path through it (--scenario, --source, --receiver,
// --max-bounces), and the image-method eigen-rays along that path.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "core/geometry.h"
#include "acoustics/image_method.h"
#include "scenarios/scenario.h"

namespace lblcheck::cli {

struct ImagePathOptions {
  std::string scenario = "paper";
  std::string source, receiver;  // "X,Y,Z" in metres
  int max_bounces = -1;          // -1: the scenario's
};

// Registers the four options on `command`; `scenario_gives` ends the
// --scenario help ("the water column", "water, signal and trigger levels").
void add_image_path_options(CLI::App& command, ImagePathOptions& options,
                            const std::string& scenario_gives);

struct ImagePath {
  Scenario scenario;
  Vec3 source_end_m = Vec3::Zero();
  Vec3 receiver_end_m = Vec3::Zero();
  Arrivals arrivals;  // sorted by time
};

// Loads the scenario, parses the positions (InputError naming the option)
// and traces the eigen-rays.
ImagePath trace_image_path(const ImagePathOptions& options);

}  // namespace lblcheck::cli
