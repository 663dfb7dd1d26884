#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "demo/internal/demo_sections.h"
#include "replies/paper_figures.h"
#include "reports/plot.h"

namespace lblcheck::demo {

namespace fs = std::filesystem;

void signal_section(const SectionContext& c) {
  const Scenario& scenario = c.scenario;
  if (scenario.beacons.empty()) return;
  c.progress("received signal (Figure 4)...");
  // The paper's Figure 4: a receiver 43.4 m from the source, at the
  // vehicle's depth, east of the first beacon.
  const Vec3 source_end_m = scenario.beacons.front().pos_end_m;
  const Vec3 receiver_end_m =
      source_end_m + Vec3(43.4, 0.0, scenario.grid.depth_m - source_end_m.z());
  const SignalStudy study = study_signal(scenario, source_end_m, receiver_end_m);
  if (study.arrivals.empty()) return;
  ensure_directory(c.dir / "signal");
  const fs::path png = c.dir / "signal" / "signal.png";
  reports::render_line_plot(study.plot, png);
  std::string replies;
  for (std::size_t i = 0; i < study.replies.size(); ++i) {
    const auto& reply = study.replies[i];
    replies += (replies.empty() ? "" : "; ") + fmt(scenario.trigger_levels[i]) + " V: " +
               (reply.replied ? fmt(reply.time_s, 5) + " s (" + reply.label() + ")"
                              : std::string("no reply"));
  }
  c.page.heading("The received signal (Figure 4)");
  c.page.paragraph(
      "The paper's Figure 4: the signal a receiver 43.4 m from the source perceives, the sum of "
      "the tone bursts of every eigen-ray pair (image method). The pairs with an odd number of "
      "bounces cancel at mid-water. The reply time is when the signal first reaches the trigger "
      "level: " +
      replies + ".");
  c.page.figure(png,
                "Received voltage over time, the arrivals (dashed, with their bounce "
                "counts) and the trigger levels (+ and -).");
}

}  // namespace lblcheck::demo
