// `lblcheck table`: the paper's reply-time table -- the one-way reply time
// of every beacon at every node of a grid over the receiver area, and which
// arrival triggered it -- written as a CSV with a JSON sidecar that
// `--times table:FILE` (sweeps, the HIL mission) interpolates in.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/log_output.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "cli/times_option.h"
#include "core/exit_codes.h"
#include "replies/reply_table.h"
#include "replies/reply_table_csv.h"
#include "reports/number_format.h"
#include "reports/provenance.h"
#include "scenarios/scenario.h"
#include "scenarios/scenario_fingerprint.h"

namespace lblcheck::cli {
namespace {

struct TableCommandOptions {
  std::string scenario;
  std::string output;
  TableBuildOptions build;
};

void run_table(TableCommandOptions& options) {
  const Scenario scenario = load_scenario(options.scenario);
  if (options.build.model == "exact") options.build.trigger_level = std::nan("");
  ReplyTable table = build_reply_table(scenario, options.build);
  write_reply_table(table, options.output,
                    reports::this_run_provenance(scenario_fingerprint(scenario)));
  std::size_t direct = 0, later = 0, none = 0;
  for (const BeaconReply& e : table.entries) (e.is_direct() ? direct : e.replied ? later : none)++;
  result_out() << "wrote " << options.output << ": " << table.grid.nx << " x " << table.grid.ny
               << " nodes (spacing " << reports::format_significant(table.spacing_m) << " m) x "
               << table.beacons.size() << " beacons, model " << table.model;
  if (std::isfinite(table.trigger_level))
    result_out() << " at trigger level " << reports::format_significant(table.trigger_level)
                 << " V";
  result_out() << "\n  entries: " << direct << " direct, " << later << " later arrival, " << none
               << " none\n";
  set_exit_code(kExitOk);
}

void setup_table_command(CLI::App& app) {
  auto options = std::make_shared<TableCommandOptions>();
  options->build.threads = 0;
  auto* command = app.add_subcommand(
      "table",
      "Reply-time table (the paper's HIL set-up): the one-way reply time (s) of every beacon at "
      "every node of a grid over the scenario's receiver area (x0..x1, y0..y1 at its depth, "
      "nodes on both edges), with the arrival that triggered it (direct, bounce:K, none). "
      "CSV: the header x_m,y_m,beacon,time_s,arrival, then one row per node and beacon; how "
      "the table was made (beacons, grid, model, trigger level) and its provenance in the "
      "sidecar FILE.json beside it (keep the two together).");
  add_scenario_option(*command, options->scenario, ScenarioDefault::kPaper);
  command
      ->add_option("--model,--times", options->build.model,
                   "Acoustic model: exact (distance / nominal sound speed), image (method of "
                   "images + trigger detection), grt (Gaussian ray tracing + trigger) or " +
                       arrivals_times_help())
      ->default_val("exact");
  command->add_option("--trigger-v,--trigger", options->build.trigger_level,
                      "Trigger level, volts (Q R = 1 in the paper; needed by image, grt and arr)");
  command
      ->add_option("--spacing-m", options->build.spacing_m,
                   "Distance between grid nodes, metres (must divide the area's extents)")
      ->default_val(1.0);
  add_threads_option(*command, options->build.threads);
  command->add_option("-o,--output", options->output, "Table CSV to write (atomically)")
      ->required();
  command->callback([options] { run_table(*options); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("table",
                          "reply-time table over the receiver area (the paper's HIL tables)",
                          setup_table_command);

}  // namespace lblcheck::cli
