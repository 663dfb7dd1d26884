#include <vector>

#include "logs/log_report.h"
#include "reports/tum_trajectory.h"

namespace lblcheck::logs {

void write_log_tum(const PingLog& log, const LogReplayResult& result,
                   const std::filesystem::path& dir) {
  std::vector<reports::TimedPosition> estimate, oracle, truth;
  for (const ReplayedLogPing& p : result.pings) {
    const LoggedPing& logged = log.pings[p.log_index];
    if (p.estimate.has_position()) estimate.push_back({logged.t_s, *p.estimate.pos_end_m});
    if (p.oracle.fix.usable) oracle.push_back({logged.t_s, p.oracle.fix.pos_end_m});
    // The log's truth is horizontal (GNSS or a track): its depth is the
    // depth reading, or 0 without one.
    if (logged.truth_end_m)
      truth.push_back({logged.t_s, Vec3(logged.truth_end_m->x(), logged.truth_end_m->y(),
                                        logged.depth_m.value_or(0.0))});
  }
  reports::write_tum(dir / "estimate.tum", estimate);
  reports::write_tum(dir / "oracle.tum", oracle);
  if (!truth.empty()) reports::write_tum(dir / "truth.tum", truth);
}

}  // namespace lblcheck::logs
