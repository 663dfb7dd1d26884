#include "replies/interp_error.h"

#include <cmath>

#include "acoustics/grt_parallel.h"
#include "core/errors.h"
#include "replies/bilinear.h"

namespace lblcheck {

InterpErrorResult interpolation_error(const ReplyTable& table, int refine, int threads) {
  if (refine < 1 || refine > 1000) throw InputError("refine", "must be 1 .. 1000");
  InterpErrorResult result;
  result.sound_speed_mps = table.sound_speed_mps;
  result.fine = table.grid;
  result.fine.nx = (table.grid.nx - 1) * refine + 1;
  result.fine.ny = (table.grid.ny - 1) * refine + 1;
  const TableGrid& fine = result.fine;
  if (fine.nodes() * std::max<std::size_t>(1, table.beacons.size()) > kMaxTableEntries)
    throw InputError("refine", "the finer grid would have too many points");
  const std::size_t n_points = fine.nodes();
  result.beacons.resize(table.beacons.size());
  for (std::size_t b = 0; b < table.beacons.size(); ++b) {
    result.beacons[b].beacon = table.beacons[b];
    result.beacons[b].error_s.assign(n_points, std::nan(""));
  }
  // Each fine row writes its own slots: identical for any thread count.
  parallel_for(static_cast<std::size_t>(fine.ny), threads, [&](std::size_t row) {
    const int iy = static_cast<int>(row);
    for (int ix = 0; ix < fine.nx; ++ix) {
      const Vec3 p = fine.node_end_m(ix, iy);
      for (std::size_t b = 0; b < table.beacons.size(); ++b) {
        const BeaconReply reply = interpolate_reply(table, b, p.x(), p.y());
        if (!reply.replied) continue;
        const double exact_s = (p - table.beacons[b].pos_end_m).norm() / table.sound_speed_mps;
        result.beacons[b].error_s[row * static_cast<std::size_t>(fine.nx) + ix] =
            reply.one_way_s - exact_s;
      }
    }
  });
  for (InterpErrorMap& map : result.beacons) {
    double sum_sq = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n_points; ++i) {
      const double e = map.error_s[i];
      if (std::isnan(e)) {
        ++map.no_reply_points;
        continue;
      }
      sum_sq += e * e;
      ++count;
      if (std::abs(e) > map.max_abs_error_s || count == 1) {
        map.max_abs_error_s = std::abs(e);
        const Vec3 p =
            fine.node_end_m(static_cast<int>(i % fine.nx), static_cast<int>(i / fine.nx));
        map.max_x_m = p.x();
        map.max_y_m = p.y();
        map.max_distance_to_beacon_m = (p - map.beacon.pos_end_m).norm();
      }
    }
    map.rms_error_s = count ? std::sqrt(sum_sq / static_cast<double>(count)) : std::nan("");
  }
  return result;
}

}  // namespace lblcheck
