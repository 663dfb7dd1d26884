// Writing reply-time tables (the reader is reply_table_parse.cpp).
#include <cmath>
#include <string>

#include "core/atomic_file.h"
#include "replies/reply_table_csv.h"
#include "reports/csv_format.h"
#include "reports/number_format.h"

namespace lblcheck {
nlohmann::json reply_table_metadata(const ReplyTable& table) {
  nlohmann::json beacons = nlohmann::json::array();
  for (const Beacon& b : table.beacons)
    beacons.push_back({{"x_m", b.pos_end_m.x()},
                       {"y_m", b.pos_end_m.y()},
                       {"z_m", b.pos_end_m.z()},
                       {"id", b.id}});
  return {{"table", "lblcheck reply-time table: one-way reply times (s) per grid node and beacon"},
          {"scenario", table.scenario_name},
          {"model", table.model},
          {"trigger_level",
           std::isfinite(table.trigger_level) ? nlohmann::json(table.trigger_level) : nullptr},
          {"sound_speed_mps", table.sound_speed_mps},
          {"spacing_m", table.spacing_m},
          {"grid_x0_m", table.grid.x0_m},
          {"grid_y0_m", table.grid.y0_m},
          {"grid_x1_m", table.grid.x1_m},
          {"grid_y1_m", table.grid.y1_m},
          {"grid_nx", table.grid.nx},
          {"grid_ny", table.grid.ny},
          {"depth_m", table.grid.depth_m},
          {"beacons", beacons}};
}

std::string reply_table_to_csv(const ReplyTable& table) {
  std::string out;
  out.reserve(64 + table.entries.size() * 40);
  out += "x_m,y_m,beacon,time_s,arrival\n";
  for (int ix = 0; ix < table.grid.nx; ++ix) {
    const std::string x = reports::format_round_trip(table.grid.x_m(ix)) + ",";
    for (int iy = 0; iy < table.grid.ny; ++iy) {
      const std::string xy = x + reports::format_round_trip(table.grid.y_m(iy)) + ",";
      for (std::size_t b = 0; b < table.beacons.size(); ++b) {
        const BeaconReply& e = table.at(ix, iy, b);
        out += xy;
        out += reports::csv_quote(table.beacons[b].id);
        out += ',';
        if (e.replied) out += reports::format_round_trip(e.one_way_s);
        out += ',';
        out += e.label();
        out += '\n';
      }
    }
  }
  return out;
}

void write_reply_table(const ReplyTable& table, const std::filesystem::path& csv_path,
                       const reports::Provenance& provenance) {
  // The sidecar first: a reader that finds the table finds its metadata.
  reports::write_csv_sidecar(csv_path, provenance, reply_table_metadata(table));
  write_file_atomic(csv_path, reply_table_to_csv(table));
}

}  // namespace lblcheck
