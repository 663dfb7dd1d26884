#include "replies/grt_scenario_options.h"

#include "scenarios/scenario.h"

namespace lblcheck {

GrtOptions grt_options_from(const GrtParams& params, int max_bounces, const std::string& where) {
  GrtOptions o;
  o.c_weight = params.c_weight;
  o.a_per_rad2 = params.a_per_rad2;
  o.ray_spacing_deg = params.ray_spacing_deg;
  o.fan = parse_fan_kind(params.fan, where);
  o.min_amplitude_fraction = params.min_amplitude_fraction;
  o.max_bounces = max_bounces;
  o.require_valid(where);
  return o;
}

}  // namespace lblcheck
