// `lblcheck signal`: the received signal V(t) between a source and a
// receiver (image method), as DIR/signal.csv and a plot like the paper's
// Figure 4 (DIR/signal.png), with the reply time at each trigger level.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "cli/command_registry.h"
#include "cli/image_path_options.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "replies/paper_figures.h"
#include "reports/csv_format.h"
#include "reports/csv_writer.h"
#include "reports/number_format.h"
#include "reports/plot.h"
#include "reports/provenance.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck::cli {
namespace {

struct SignalOptions {
  ImagePathOptions path;
  std::string output_dir;
  double t_start_s = NAN, t_end_s = NAN;  // NaN: around the arrivals
};

void write_signal(const SignalOptions& options) {
  const ImagePath path = trace_image_path(options.path);
  const Scenario& scenario = path.scenario;
  const Arrivals& arrivals = path.arrivals;
  const ToneBurst& tone = scenario.signal;
  require_usable_tone(tone, scenario.source);

  const double t0_s = std::isnan(options.t_start_s)
                          ? std::max(0.0, arrivals.front().time_s - 0.1 * tone.duration_s)
                          : options.t_start_s;
  const double t1_s = std::isnan(options.t_end_s) ? arrivals.back().time_s + 1.1 * tone.duration_s
                                                  : options.t_end_s;
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || t1_s <= t0_s) {
    throw InputError("--t-start-s/--t-end-s", "need finite times with t-start < t-end (seconds)");
  }
  const SampledSignal signal = sample_signal(arrivals, tone, t0_s, t1_s);

  const std::filesystem::path dir = options.output_dir;
  ensure_directory(dir);
  {
    reports::write_csv_sidecar(
        dir / "signal.csv", reports::this_run_provenance(scenario_fingerprint(scenario)),
        {{"scenario", scenario.name},
         {"note", "received signal V(t) = Q R sum_i amplitude_i s(t - time_i), image method"}});
    reports::CsvWriter csv(dir / "signal.csv", {"time_s", "voltage"});
    for (size_t k = 0; k < signal.voltage.size(); ++k) {
      csv.row({signal.t0_s + static_cast<double>(k) * signal.dt_s, signal.voltage[k]});
    }
    csv.commit();
  }

  reports::LinePlot plot =
      signal_plot(scenario, path.source_end_m, path.receiver_end_m, arrivals, signal);
  plot.x_min = t0_s;
  plot.x_max = t1_s;

  // Reply time at each of the scenario's trigger levels, on stdout.
  using reports::CsvField;
  const CsvField header[] = {"trigger_level", "reply_time_s", "label"};
  std::string summary = reports::csv_line(header);
  for (double level : scenario.trigger_levels) {
    const TriggerResult reply = detect_trigger(arrivals, tone, level);
    const CsvField row[] = {level, reply.time_s, reply.label()};
    summary += reports::csv_line(row);
  }
  reports::render_line_plot(plot, dir / "signal.png");
  std::cout << summary;
  set_exit_code(kExitOk);
}

void setup_signal_command(CLI::App& app) {
  auto options = std::make_shared<SignalOptions>();
  auto* command = app.add_subcommand(
      "signal",
      "Received signal V(t) between a source and a receiver (image method): writes "
      "DIR/signal.csv (time_s,voltage) and DIR/signal.png (like the paper's Figure 4: arrivals "
      "marked, trigger levels drawn), and prints the reply time at each trigger level.");
  add_image_path_options(*command, options->path, "water, signal and trigger levels");
  command->add_option("-o,--output", options->output_dir, "Output directory (created if missing)")
      ->required();
  command->add_option("--t-start-s,--t-start", options->t_start_s,
                      "Start of the sampled window, seconds after emission; default: just "
                      "before the direct arrival");
  command->add_option("--t-end-s,--t-end", options->t_end_s,
                      "End of the sampled window, seconds after emission; default: the end "
                      "of the last arrival's burst");
  command->callback([options] { write_signal(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND(
    "signal", "received signal between a source and a receiver, reply time per trigger (Figure 4)",
    setup_signal_command);

}  // namespace lblcheck::cli
