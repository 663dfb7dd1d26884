#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "demo/demo_options.h"
#include "demo/internal/demo_sections.h"
#include "reports/html_page.h"
#include "scenarios/scenario.h"

namespace lblcheck::demo {

namespace fs = std::filesystem;

DemoResult run_demo(const DemoOptions& o, const DemoProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario scenario = load_scenario(o.scenario);
  if (!scenario.mission)
    throw InputError(scenario.source, "mission", "the scenario has no mission");
  const fs::path dir = o.output_dir;
  ensure_directory(dir);
  reports::HtmlPage page("lblcheck demo: " + scenario.name + " with " + o.estimator.spec);
  page.paragraph(
      "This page reproduces the paper (An assessment of AUV navigation performance using long "
      "baseline acoustic modeling and simulation) with the estimator under test " +
      o.estimator.spec + ". Each section says what the paper found and what lblcheck found.");
  page.contents();
  const SectionContext c{scenario, o, dir, progress, page};
  const bool defect = sweep_section(c);

  page.heading("HIL missions");
  mission_section(c, "exact", "mission-exact",
                  "The lawnmower mission with exact reply times (distance / c): no table or "
                  "interpolation error at all, yet fixes are still missing where the central "
                  "lane crosses the hole, as in the paper's Figure 12.");
  std::vector<std::string> left_out;
  signal_section(c);
  try {
    models_section(c);
  } catch (const InputError& e) {
    left_out.push_back(std::string("model comparison (GRT vs image method, Figure 6): ") +
                       e.what());
    progress(std::string("model comparison left out: ") + e.what());
  }
  try {
    tables_section(c);
  } catch (const InputError& e) {
    left_out.push_back(std::string("trigger study / tables: ") + e.what());
    progress(std::string("tables left out: ") + e.what());
  }
  try {
    multipath_section(c);
  } catch (const InputError& e) {
    left_out.push_back(std::string("multipath outliers on a sloping site: ") + e.what());
    progress(std::string("multipath section left out: ") + e.what());
  }
  if (!left_out.empty()) {
    page.heading("Not in this demo");
    page.list(left_out);
  }
  page.write(dir / "index.html");
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress("done in " + fmt(elapsed_s) + " s: " + (dir / "index.html").string());
  if (defect) progress("ESTIMATOR_DEFECT region found (exit 1)");
  return DemoResult{defect, dir / "index.html", elapsed_s};
}

}  // namespace lblcheck::demo
