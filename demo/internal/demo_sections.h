// The sections of the demo page, each computing its part and writing it
// under the output folder before it describes it on the page.
#pragma once

#include <filesystem>
#include <string>

#include "demo/demo_options.h"
#include "reports/html_page.h"
#include "scenarios/scenario.h"
#include "sim/mission_runner.h"

namespace lblcheck::demo {

struct SectionContext {
  const Scenario& scenario;
  const DemoOptions& options;
  const std::filesystem::path& dir;
  const DemoProgress& progress;
  reports::HtmlPage& page;
};

// Short numbers for prose ("50", "0.013").
std::string fmt(double v, int precision = 3);

// The mean of the beacon positions: the centre of the paper's square, where
// its hole was; the page says whether a defect region contains it.
Vec3 layout_centre_m(const Scenario& scenario);

// The sweep with exact times; returns whether an ESTIMATOR_DEFECT region was found.
bool sweep_section(const SectionContext& c);
void mission_section(const SectionContext& c, const std::string& times, const std::string& name,
                     const std::string& what, sim::LoopMode loop = sim::LoopMode::kOpen);
// The received signal 43.4 m from a beacon (the paper's Figure 4) into DIR/signal/.
void signal_section(const SectionContext& c);
// The model comparison (the paper's Figure 6) into DIR/models/.
void models_section(const SectionContext& c);
// The trigger study (its range-error maps into DIR/trigger_study/), the
// interpolation error (Figure 11, DIR/interp_error/), then a table and a
// mission per trigger level, and the worst table flown again in closed loop.
void tables_section(const SectionContext& c);
// Where a sloping site with a thermocline (builtin:sloping_thermocline) has
// its direct paths out-triggered by bounces or shadowed, per beacon and
// trigger level, by GRT (DIR/multipath/).
void multipath_section(const SectionContext& c);

}  // namespace lblcheck::demo
