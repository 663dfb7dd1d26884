#include "replies/direct_map_report.h"

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "reports/csv_writer.h"
#include "reports/provenance.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck {

namespace {

void require_direct_map(const TriggerStudyResult& result, const TriggerStudyCell& cell) {
  if (cell.beacon >= result.direct_eigen_ray.size()) {
    throw InputError("direct map", "direct_map",
                     "the trigger study was run without its direct-path map (direct_map = false)");
  }
}

}  // namespace

DirectStatusShares direct_status_shares(const TriggerStudyResult& result,
                                        const TriggerStudyCell& cell) {
  require_direct_map(result, cell);
  const std::vector<bool>& exists = result.direct_eigen_ray[cell.beacon];
  std::size_t counts[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < cell.replies.size(); ++i) {
    ++counts[static_cast<int>(direct_status(exists[i], cell.replies[i]))];
  }
  const double n = cell.replies.empty() ? 1.0 : static_cast<double>(cell.replies.size());
  DirectStatusShares shares;
  shares.direct = counts[static_cast<int>(DirectStatus::kDirect)] / n;
  shares.missed = counts[static_cast<int>(DirectStatus::kMissed)] / n;
  shares.out_triggered = counts[static_cast<int>(DirectStatus::kOutTriggered)] / n;
  shares.shadowed = counts[static_cast<int>(DirectStatus::kShadowed)] / n;
  return shares;
}

void write_direct_map_csv(const Scenario& scenario, const TriggerStudyOptions& options,
                          const TriggerStudyResult& result, const std::filesystem::path& csv_path) {
  const TableGrid& g = result.grid;
  for (const TriggerStudyCell& c : result.cells) require_direct_map(result, c);
  reports::write_csv_sidecar(
      csv_path, reports::this_run_provenance(scenario_fingerprint(scenario)),
      {{"scenario", scenario.name},
       {"model", options.model},
       {"spacing_m", options.spacing_m},
       {"depth_m", g.depth_m},
       {"note",
        "direct_status: direct (the direct eigen-ray triggered), missed (it exists, nothing "
        "triggered), out_triggered (it exists, a bounced arrival triggered), shadowed (no direct "
        "eigen-ray); range_error_m = reply range - true range, empty without a reply"}});
  reports::CsvWriter csv(csv_path, {"level", "x_m", "y_m", "beacon", "direct_status",
                                    "trigger_path", "range_error_m"});
  for (const TriggerStudyCell& c : result.cells) {
    for (int iy = 0; iy < g.ny; ++iy) {
      for (int ix = 0; ix < g.nx; ++ix) {
        const std::size_t i = static_cast<std::size_t>(iy) * g.nx + ix;
        const BeaconReply& reply = c.replies[i];
        const DirectStatus status = direct_status(result.direct_eigen_ray[c.beacon][i], reply);
        const reports::CsvField error =
            reply.replied ? reports::CsvField(c.range_error_m[i]) : reports::CsvField::none();
        csv.row({c.level, g.x_m(ix), g.y_m(iy), c.beacon_id, direct_status_name(status),
                 reply.label(), error});
      }
    }
  }
  csv.commit();
}

}  // namespace lblcheck
