#include "reports/tum_trajectory.h"

#include "core/atomic_file.h"
#include "reports/number_format.h"

namespace lblcheck::reports {

std::string tum_text(const std::vector<TimedPosition>& poses) {
  std::string out;
  for (const TimedPosition& p : poses) {
    if (!std::isfinite(p.t_s) || !p.pos_m.allFinite()) continue;
    out += format_round_trip(p.t_s);
    for (int axis = 0; axis < 3; ++axis) out += ' ' + format_round_trip(p.pos_m[axis]);
    out += " 0 0 0 1\n";
  }
  return out;
}

void write_tum(const std::filesystem::path& path, const std::vector<TimedPosition>& poses) {
  write_file_atomic(path, tum_text(poses));
}

}  // namespace lblcheck::reports
