#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>

#include "demo/internal/demo_sections.h"
#include "sim/mission_files.h"
#include "sim/mission_report.h"

namespace lblcheck::demo {

namespace fs = std::filesystem;

std::string fmt(double v, int precision) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

void mission_section(const SectionContext& c, const std::string& times, const std::string& name,
                     const std::string& what, sim::LoopMode loop) {
  const Scenario& scenario = c.scenario;
  const fs::path& dir = c.dir;
  reports::HtmlPage& page = c.page;
  c.progress("mission " + name + " (" + times + " times)...");
  sim::MissionOptions mo;
  mo.times = times;
  mo.loop = loop;
  const sim::MissionResult r = sim::fly_mission_to_dir(scenario, mo, c.options.estimator.spec,
                                                       c.options.estimator.options, dir / name);
  const sim::MissionStats s = sim::mission_stats(r.pings);
  c.progress("mission " + name + ": " + std::to_string(s.fixes) + "/" + std::to_string(s.pings) +
             " fixes, RMS error " + fmt(s.error_rms_m) + " m");
  page.heading("Mission: " + name, 3);
  const size_t gaps = sim::missing_intervals(r.pings).size();
  page.paragraph(what + " Fix rate " + fmt(s.fix_rate) + " (" + std::to_string(s.fixes) + " of " +
                 std::to_string(s.pings) + " pings), error RMS " + fmt(s.error_rms_m) + " m, max " +
                 fmt(s.error_max_m) + " m; " + std::to_string(gaps) +
                 (gaps == 1 ? " stretch" : " stretches") +
                 " without a fix; away from the turns the true path keeps within " +
                 fmt(sim::max_cross_track_m(r, sim::line_keeping_margin_m(*scenario.mission, mo))) +
                 " m of its lane.");
  page.figure(dir / name / "trajectory.png",
              "True path (line), fixes (dots), beacons (circles), pings without a fix (crosses).");
  page.link(name + "/pings.csv", name + ": every ping (pings.csv)");
  page.link(name + "/summary.json", name + ": summary.json");
}

}  // namespace lblcheck::demo
