#include "cli/tolerance_options.h"

namespace lblcheck::cli {

void add_tolerance_options(CLI::App& command, sweep::ToleranceOptions& tolerance) {
  command
      .add_option("--tolerance-m", tolerance.floor_m,
                  "WRONG_FIX tolerance floor (m), plus k x the oracle's bound for the noise")
      ->capture_default_str();
  command
      .add_option("--tolerance-k", tolerance.k_sigma,
                  "multiple k of the oracle's Cramer-Rao bound added to the tolerance")
      ->capture_default_str();
}

}  // namespace lblcheck::cli
