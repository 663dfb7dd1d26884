// How a scenario is evaluated: receiver grid, trigger levels, GRT constants.
#include "scenarios/scenario_reader.h"

namespace lblcheck::scenario_reader {

ReceiverGrid read_receiver_grid(YamlReader& reader, const LocatedNode& at) {
  const auto fields =
      reader.mapping(at, {"x0_m", "y0_m", "x1_m", "y1_m", "nx", "ny", "depth_m", "cell_centred"});
  ReceiverGrid grid;
  reader.optional_number(fields, "x0_m", grid.x0_m);
  reader.optional_number(fields, "y0_m", grid.y0_m);
  reader.optional_number(fields, "x1_m", grid.x1_m);
  reader.optional_number(fields, "y1_m", grid.y1_m);
  reader.optional_integer(fields, "nx", grid.nx);
  reader.optional_integer(fields, "ny", grid.ny);
  reader.optional_number(fields, "depth_m", grid.depth_m);
  reader.optional_boolean(fields, "cell_centred", grid.cell_centred);
  return grid;
}

std::vector<double> read_number_list(YamlReader& reader, const LocatedNode& at) {
  std::vector<double> values;
  for (const auto& element : reader.sequence(at)) {
    values.push_back(reader.number(element));
  }
  return values;
}

GrtParams read_grt(YamlReader& reader, const LocatedNode& at) {
  const auto fields =
      reader.mapping(at, {"c", "a", "ray_spacing_deg", "fan", "min_amplitude_fraction"});
  GrtParams grt;
  reader.optional_number(fields, "c", grt.c_weight);
  reader.optional_number(fields, "a", grt.a_per_rad2);
  reader.optional_number(fields, "ray_spacing_deg", grt.ray_spacing_deg);
  reader.optional_text(fields, "fan", grt.fan);
  reader.optional_number(fields, "min_amplitude_fraction", grt.min_amplitude_fraction);
  return grt;
}

}  // namespace lblcheck::scenario_reader
