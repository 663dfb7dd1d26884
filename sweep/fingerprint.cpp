#include "sweep/fingerprint.h"

#include "core/fnv1a.h"
#include "sweep/cell_result.h"

namespace lblcheck::sweep {

std::string sweep_fingerprint(const Scenario& scenario, const SweepOptions& options,
                              const std::string& estimator_identity) {
  // Thread count, the resume flag and the resource limits are deliberately
  // absent: they never change a cell.
  std::string id = scenario_to_yaml(scenario);
  id += "\nestimator=" + estimator_identity + "\ntimes=" + options.times;
  id += "\ntrigger=" + format_double(trigger_level_for(scenario, options));
  id += "\nspacing=" + format_double(options.spacing_m);
  for (double v : sweep_area(scenario, options)) id += "\narea=" + format_double(v);
  id += "\ndepth=" + std::to_string(options.give_depth);
  id += "\nrefine=" + std::to_string(options.refine_levels);
  id += "\nfloor=" + format_double(options.tolerance.floor_m);
  id += "\nk=" + format_double(options.tolerance.k_sigma);
  id += "\nsigma=" + format_double(options.tolerance.noise_sigma_s);
  id += "\nseed=" + std::to_string(options.seed);
  // Appended only when set, so that sweeps without them resume as before.
  if (options.prior_offset_m) {
    for (int i = 0; i < 3; ++i) id += "\nprior=" + format_double((*options.prior_offset_m)[i]);
  }
  if (options.ping_time_s != 0.0) id += "\nt=" + format_double(options.ping_time_s);
  if (!options.velocity_end_mps.isZero(0.0)) {
    for (int i = 0; i < 3; ++i) id += "\nvelocity=" + format_double(options.velocity_end_mps[i]);
  }
  return fnv1a64_hex(id);
}

}  // namespace lblcheck::sweep
