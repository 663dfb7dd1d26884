// Writing reply-time tables (the reader is reply_table_parse.cpp).
#include <cmath>
#include <string>

#include "core/atomic_file.h"
#include "replies/reply_table_csv.h"
#include "reports/csv_format.h"
#include "reports/number_format.h"

namespace lblcheck {
namespace {

std::string num(double v) {
  return reports::format_round_trip(v);
}

}  // namespace

std::string reply_table_to_csv(const ReplyTable& table) {
  std::string out;
  out.reserve(64 + table.entries.size() * 40);
  const auto key = [&out](const std::string& k, const std::string& v) {
    out += "# " + k + ": " + v + "\n";
  };
  out += "# lblcheck reply-time table: one-way reply times (s) per grid node and beacon\n";
  key("lblcheck_version", table.lblcheck_version);
  key("scenario", table.scenario_name);
  key("model", table.model);
  key("trigger_level", std::isfinite(table.trigger_level) ? num(table.trigger_level) : "none");
  key("sound_speed_mps", num(table.sound_speed_mps));
  key("spacing_m", num(table.spacing_m));
  key("grid_x0_m", num(table.grid.x0_m));
  key("grid_y0_m", num(table.grid.y0_m));
  key("grid_x1_m", num(table.grid.x1_m));
  key("grid_y1_m", num(table.grid.y1_m));
  key("grid_nx", std::to_string(table.grid.nx));
  key("grid_ny", std::to_string(table.grid.ny));
  key("depth_m", num(table.grid.depth_m));
  // "x_m y_m z_m ID": the id last, so it may hold blanks.
  for (const Beacon& b : table.beacons)
    key("beacon", num(b.pos_end_m.x()) + " " + num(b.pos_end_m.y()) + " " + num(b.pos_end_m.z()) +
                      " " + b.id);
  out += "x_m,y_m,beacon,time_s,arrival\n";
  for (int ix = 0; ix < table.grid.nx; ++ix) {
    const std::string x = num(table.grid.x_m(ix)) + ",";
    for (int iy = 0; iy < table.grid.ny; ++iy) {
      const std::string xy = x + num(table.grid.y_m(iy)) + ",";
      for (std::size_t b = 0; b < table.beacons.size(); ++b) {
        const BeaconReply& e = table.at(ix, iy, b);
        out += xy;
        out += reports::csv_quote(table.beacons[b].id);
        out += ',';
        if (e.replied) out += num(e.one_way_s);
        out += ',';
        out += e.label();
        out += '\n';
      }
    }
  }
  return out;
}

void write_reply_table(const ReplyTable& table, const std::filesystem::path& csv_path) {
  write_file_atomic(csv_path, reply_table_to_csv(table));
}

}  // namespace lblcheck
