// `lblcheck sweep`: every vehicle position of a grid, one ping each to the
// estimator under test and to the oracle; verdicts, attribution, failure
// regions with reproducers, and the report folder (see sweep/report.h).
// Exit 1 when an ESTIMATOR_DEFECT region is found or a resource check fails.
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/log_output.h"
#include "cli/resource_options.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "cli/times_option.h"
#include "cli/tolerance_options.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "core/option_problem.h"
#include "core/parse_values.h"
#include "scale/shard_sweep.h"
#include "scenarios/scenario.h"
#include "sweep/fingerprint.h"
#include "sweep/progress_bar.h"
#include "sweep/regions.h"
#include "sweep/report.h"
#include "sweep/sweep_runner.h"
#include "transport/estimator_client.h"

namespace lblcheck::cli {
namespace {

struct SweepCliOptions {
  std::string scenario;
  EstimatorFlags estimator;
  RunControl run;
  std::string area;
  std::string prior_offset;  // DX,DY[,DZ] (m)
  std::string velocity;      // VX,VY (m/s)
  bool no_depth = false;
  uint64_t stop_after_cells = 0;  // test hook, 0 = off
  std::string output_dir;
  std::string shard;  // K/N: one shard of a sharded sweep
  std::optional<int> phase;
  sweep::SweepOptions sweep;
};

// What a resumed sweep must have been run with (cells.partial's identity).
std::string identity(const EstimatorUnderTest& estimator) {
  std::string id = estimator.spec;
  for (const auto& [k, v] : estimator.options.options) id += " " + k + "=" + v;
  return id + " timeout=" + std::to_string(estimator.options.fix_timeout_s);
}

void run_shard(SweepCliOptions& o, const Scenario& scenario, const EstimatorUnderTest& estimator,
               const sweep::ClientFactory& factory, const EstimatorUnderTest& without_options) {
  const scale::ShardId shard = scale::parse_shard(o.shard, "--shard");
  const EstimatorSpec named{estimator.spec, estimator.options.options};
  scale::SweepManifest m{scenario, o.sweep, named, identity(estimator), "", shard.count};
  m.fingerprint = sweep::sweep_fingerprint(scenario, o.sweep, m.estimator_identity);
  sweep::SweepControl control;
  const InterruptibleRun interruptible(o.run);
  control.stop = o.run.stop;
  if (!estimator.options.options.empty())
    control.open_without_options = [&] { return without_options.open(); };
  const scale::ShardSweepResult r =
      scale::run_sweep_shard(m, factory, shard, o.phase, o.output_dir, control);
  if (!r.complete) {
    log_warning() << "lblcheck sweep: shard " << shard.name() << " of phase " << r.phase
                  << " stopped after " << r.cells << " cells; nothing committed: run it again\n";
    set_exit_code(kExitFailures);
    return;
  }
  result_out() << "sweep shard " << shard.name() << ", phase " << r.phase << ": " << r.cells
               << " cells in " << r.elapsed_s << " s; ";
  switch (r.commit.outcome) {
    case scale::CommitOutcome::kCommitted:
      result_out() << "committed " << r.commit.path.string();
      break;
    case scale::CommitOutcome::kIdentical:
      result_out() << "already committed with the same bytes: accepted once ("
                   << r.commit.path.string() << ")";
      break;
    case scale::CommitOutcome::kDiffers:
      result_out() << "NONDETERMINISM: a committed copy holds other results; this one kept as "
                   << r.commit.path.string();
      break;
  }
  result_out() << "\n  then: lblcheck merge -o OUT " << o.output_dir << "\n";
  set_exit_code(r.commit.outcome == scale::CommitOutcome::kDiffers ? kExitFailures : kExitOk);
}

void run(SweepCliOptions& o) {
  const Scenario scenario = load_scenario(o.scenario);
  if (!o.area.empty()) {
    const std::vector<double> a = parse_double_list(o.area, "--area-m", false);
    if (a.size() != 4) throw InputError("--area-m", "expected X0,Y0,X1,Y1 (metres)");
    o.sweep.area = std::array<double, 4>{a[0], a[1], a[2], a[3]};
  }
  o.sweep.give_depth = !o.no_depth;
  if (!o.prior_offset.empty()) {
    o.sweep.prior_offset_m = parse_offset_m(o.prior_offset, "--prior-offset-m");
  }
  if (!o.velocity.empty()) {
    const std::vector<double> v = parse_double_list(o.velocity, "--velocity-mps", false);
    if (v.size() != 2)
      throw InputError("--velocity-mps",
                       "expected VX,VY in m/s (east, north), got '" + o.velocity + "'");
    o.sweep.velocity_end_mps = Vec3(v[0], v[1], 0.0);
  }
  if (o.stop_after_cells > 0) o.sweep.stop_after_cells = o.stop_after_cells;
  o.sweep.threads = o.run.threads;
  // The seed of the noise is also the estimator's create() seed.
  const EstimatorUnderTest estimator =
      resolve_estimator(o.estimator, scenario.estimator, o.sweep.seed);
  require_no_problem(o.sweep.validate());

  const sweep::ClientFactory factory = [&] { return estimator.open(); };
  const EstimatorUnderTest without_options = estimator.without_options();

  const std::filesystem::path dir = o.output_dir;
  ensure_directory(dir);
  if (!o.shard.empty()) {
    run_shard(o, scenario, estimator, factory, without_options);
    return;
  }
  if (o.sweep.resume && !std::filesystem::exists(dir / "cells.partial"))
    log_warning() << "lblcheck sweep: --resume: no " << (dir / "cells.partial").string()
                  << " to resume from; starting afresh\n";
  sweep::ProgressBar bar(verbosity() == Verbosity::kQuiet ? nullptr : stderr);
  sweep::SweepControl control;
  const InterruptibleRun interruptible(o.run);
  control.stop = o.run.stop;
  control.on_progress = [&](const sweep::SweepProgress& p) { bar.update(p); };
  if (!estimator.options.options.empty())
    control.open_without_options = [&] { return without_options.open(); };
  sweep::SweepResult result;
  try {
    result = sweep::run_sweep(scenario, o.sweep, factory, identity(estimator),
                              dir / "cells.partial", control);
  } catch (...) {
    bar.finish();
    throw;
  }
  bar.finish();
  if (!result.complete) {
    log_warning()
        << "lblcheck sweep: stopped after " << result.cells.size() << " cells (saved in "
        << (dir / "cells.partial").string()
        << "); run the same command again with --resume to finish without recomputing them\n";
    set_exit_code(kExitFailures);
    return;
  }
  const std::vector<sweep::Region> regions = sweep::find_regions(result.grid, result.cells);
  const EstimatorSpec named{estimator.spec, estimator.options.options};
  const sweep::SweepReportInputs inputs{scenario, o.sweep, named, result, regions};
  sweep::write_sweep_report(dir, inputs);

  size_t failing = 0;
  for (const auto& c : result.cells) failing += c.failing();
  result_out() << "sweep: " << result.cells.size() << " cells (" << result.resumed_cells
               << " resumed), " << failing << " failing, " << regions.size() << " regions, "
               << result.elapsed_s << " s\n";
  for (const auto& r : regions) {
    const auto& w = result.cells[r.worst_cell];
    result_out() << "  " << r.name() << " " << to_string(r.attribution) << ": bbox_m ["
                 << r.bbox_m[0] << ", " << r.bbox_m[1] << ", " << r.bbox_m[2] << ", " << r.bbox_m[3]
                 << "], area " << r.area_m2 << " m2, worst " << to_string(w.verdict) << " at ("
                 << w.x_m << ", " << w.y_m << "), reproducer "
                 << (dir / "reproducers" / (r.name() + ".yaml")).string() << "\n";
  }
  if (result.create_failure)
    result_out() << "  estimator not created: " << result.create_failure->reason << "\n";
  result_out() << "  resources: " << describe_resources(result.resources) << "\n";
  for (const ResourceFailure& f : sweep::resource_failures(inputs))
    result_out() << "  FAIL " << f.signature << ": " << f.detail << "\n";
  result_out() << "report: " << (dir / "index.html").string() << "\n";
  set_exit_code(sweep::sweep_failed(inputs) ? kExitFailures : kExitOk);
}

void setup_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Sweep a grid of vehicle positions: one ping per cell to the estimator and to the oracle, "
      "verdicts (PASS NO_FIX WRONG_FIX CRASH TIMEOUT INVALID), attribution (ESTIMATOR_DEFECT "
      "GEOMETRY_LIMIT SIGNAL), failure regions with reproducers, and a report folder "
      "(index.html, cells.csv, regions.json, summary.json, junit.xml). Latency and resident "
      "memory of every fix are measured (summary.json `resources`). Exit 1 when an "
      "ESTIMATOR_DEFECT region is found (a create() that crashes, hangs or refuses the layout "
      "is one, over the whole area) or a resource check fails (DEADLINE_MISS, LEAK).");
  add_scenario_option(*cmd, o->scenario, ScenarioDefault::kPaper);
  add_estimator_options(*cmd, o->estimator, EstimatorDefault::kScenarioElsePaperLike);
  add_times_option(*cmd, o->sweep.times);
  cmd->add_option("--trigger-v,--trigger", o->sweep.trigger_level,
                  "trigger level (volts) for image/grt/arr times (default: the scenario's first)");
  cmd->add_option("--noise-sigma-s", o->sweep.tolerance.noise_sigma_s,
                  "one-way timing noise added per ping (seconds, 1 sigma)")
      ->capture_default_str();
  cmd->add_option("--seed", o->sweep.seed, "noise seed (also the estimator's create() seed)")
      ->capture_default_str();
  cmd->add_option("--spacing-m", o->sweep.spacing_m,
                  "base grid spacing (m), adjusted to divide the area evenly")
      ->capture_default_str();
  cmd->add_option("--area-m,--area", o->area,
                  "X0,Y0,X1,Y1 (m) area to sweep (default: the beacons' bounding box)");
  cmd->add_option("--refine-levels", o->sweep.refine_levels,
                  "adaptive refinement levels: 3 x 3 splits where neighbouring verdicts differ")
      ->capture_default_str();
  add_tolerance_options(*cmd, o->sweep.tolerance);
  cmd->add_flag("--no-depth", o->no_depth, "do not give the estimator the vehicle depth");
  cmd->add_option("--prior-offset-m", o->prior_offset,
                  "give every ping a dead-reckoning prior at the truth plus DX,DY[,DZ] (m); where "
                  "two roots fit, the one nearer the prior is then the right one");
  cmd->add_option("--velocity-mps", o->velocity,
                  "the vehicle moves at VX,VY (m/s east, north; heading where it moves) while "
                  "each cell's replies are timed: out leg from the transducer at t0, back leg to "
                  "where it is when the reply arrives; the truth is the reference point at t0 "
                  "and the oracle is told the velocity (the estimator is not), so the error "
                  "maps show the error of an estimator that ignores the motion (default 0,0: "
                  "a vehicle at rest)");
  cmd->add_option("--ping-time-s", o->sweep.ping_time_s,
                  "time of every ping (s; e.g. 1e8 for three years of uptime)")
      ->capture_default_str();
  add_run_control_options(*cmd, o->run);
  cmd->add_flag("--resume", o->sweep.resume,
                "continue an interrupted sweep from DIR/cells.partial without recomputing cells");
  add_resource_options(*cmd, o->sweep.resources, "the sweep");
  cmd->add_option("--stop-after-cells", o->stop_after_cells,
                  "testing: stop as if interrupted after computing N cells")
      ->group("");
  cmd->add_option("--shard", o->shard,
                  "K/N: compute shard K (0..N-1) of a sweep split N ways into -o DIR (a folder all "
                  "shards share); `lblcheck merge` then writes the report (docs/scale.md)");
  cmd->add_option("--phase", o->phase,
                  "with --shard: the phase to compute (0 the base grid, P the refinement of "
                  "level P-1; default the latest one merge planned)");
  cmd->add_option("-o,--output", o->output_dir,
                  "report folder (with --shard: the sharded run's folder)")
      ->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("sweep",
                          "sweep a grid of positions: failure regions, attribution, reproducers",
                          setup_sweep);

}  // namespace lblcheck::cli
