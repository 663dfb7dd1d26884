// The sweep's report folder:
//   index.html      self-contained page: heatmaps (verdict, estimator error,
//                   oracle error, HDOP) with colour bars, beacons, regions
//   cells.csv       x_m,y_m,verdict,attribution,est_x_m,est_y_m,err_m,oracle_err_m,hdop,level,ix,iy
//   regions.json    one object per failure region, with its reproducer
//   summary.json    provenance (reports/provenance.h), cells, failing_cells, regions per
//   attribution, settings,
//                   resources (latency, resident memory: timing) and their verdicts
//   junit.xml       a test case per region and per check
//   reproducers/    R<id>.yaml, one failing ping each
//   figures/        the heatmap PNGs embedded in index.html
// Every file is written atomically.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/html_page.h"
#include "reports/provenance.h"
#include "scenarios/scenario.h"
#include "sweep/regions.h"
#include "sweep/sweep_options.h"
#include "sweep/sweep_runner.h"

namespace lblcheck::sweep {

struct SweepReportInputs {
  const Scenario& scenario;
  const SweepOptions& options;
  const EstimatorSpec& estimator;
  const SweepResult& result;
  const std::vector<Region>& regions;
};

void write_sweep_report(const std::filesystem::path& dir, const SweepReportInputs& in);

// The parts, for tests and other reports.
std::string cells_csv(const std::vector<CellResult>& cells);
// The same text written to `path` atomically a chunk at a time, so a report
// of 10^7 cells never holds its 1.3 GB of text.
void write_cells_csv(const std::filesystem::path& path, const std::vector<CellResult>& cells);
nlohmann::json summary_json(const SweepReportInputs& in);
// Writes reproducers/R<id>.yaml under dir and returns the regions array.
nlohmann::json write_regions_and_reproducers(const std::filesystem::path& dir,
                                             const SweepReportInputs& in);
void write_junit_report(const std::filesystem::path& path, const SweepReportInputs& in);
void write_html_report(const std::filesystem::path& dir, const SweepReportInputs& in,
                       const nlohmann::json& regions);

// The provenance of the report: this run, the scenario, the estimator.
reports::Provenance sweep_provenance(const SweepReportInputs& in);

// True when any region is attributed to the estimator.
bool has_estimator_defect(const std::vector<Region>& regions);

// The resources part (report_resources.cpp): the resource verdicts of the
// run (DEADLINE_MISS, LEAK: failures of the sweep as a whole, with no cell),
// the `resources` object of summary.json, and the index.html section.
std::vector<ResourceFailure> resource_failures(const SweepReportInputs& in);
nlohmann::json resources_json(const SweepReportInputs& in);
void add_resources_section(reports::HtmlPage& page, const SweepReportInputs& in);

// The sweep's exit 1: an ESTIMATOR_DEFECT region or a resource failure.
bool sweep_failed(const SweepReportInputs& in);

}  // namespace lblcheck::sweep
