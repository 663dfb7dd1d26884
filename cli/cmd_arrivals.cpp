// `lblcheck arrivals`: the image-method eigen-rays between a source and a
// receiver in a scenario's waveguide, as CSV on stdout, sorted by time.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/image_path_options.h"
#include "core/exit_codes.h"
#include "reports/csv_format.h"

namespace lblcheck::cli {
namespace {

void print_arrivals(const ImagePathOptions& options) {
  const Arrivals arrivals = trace_image_path(options).arrivals;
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
  auto options = std::make_shared<ImagePathOptions>();
  auto* command = app.add_subcommand(
      "arrivals",
      "Image-method eigen-rays (direct and every surface-first and bottom-first ray up to the "
      "scenario's max_bounces) between a source and a receiver, as CSV on stdout: "
      "index,time_s,path_m,amplitude,surface_bounces,bottom_bounces, sorted by time. "
      "amplitude = B_i / S_i in 1/m (B_i the product of reflection coefficients, without Q R). "
      "Needs isovelocity water.");
  add_image_path_options(*command, *options, "the water column");
  command->callback([options] { print_arrivals(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("arrivals",
                          "image-method eigen-rays between a source and a receiver, as CSV",
                          setup_arrivals_command);

}  // namespace lblcheck::cli
