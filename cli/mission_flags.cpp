#include "cli/mission_flags.h"

#include "cli/times_option.h"
#include "core/errors.h"
#include "sim/mission_report.h"

namespace lblcheck::cli {

void add_mission_options(CLI::App& command, MissionFlags& flags, const std::string& helm_default,
                         const std::string& depth_to) {
  sim::MissionOptions& m = flags.mission;
  flags.helm = helm_default;
  add_times_option(command, m.times);
  command
      .add_option("--trigger-v,--trigger", m.trigger_level,
                  "trigger level (volts) for image/grt/arr times (0 = the scenario's first)")
      ->capture_default_str();
  command
      .add_option("--loop", flags.loop,
                  "open: the vehicle follows the plan exactly | closed: it is steered from its "
                  "navigation (last fix + dead reckoning), so navigation errors change the path")
      ->capture_default_str();
  flags.helm_option =
      command
          .add_option(
              "--helm", flags.helm,
              "who steers in closed loop: simulator (its guidance from the fixes) | vehicle "
              "(the estimator is vehicle software, exec:COMMAND or tcp://HOST:PORT, that gets "
              "the plan and its sensors, PLAN and NAV, and answers heading and speed "
              "set-points, HELM; docs/protocol.md)")
          ->capture_default_str();
  command.add_flag("--realtime", m.realtime, "pace pings to wall-clock time (1 sim s = 1 s)");
  command.add_option("--seed", m.seed, "estimator create() seed")->capture_default_str();
  command.add_flag("--no-depth", flags.no_depth, "do not give the " + depth_to + " the depth");
  command
      .add_option("--max-duration-s", m.max_duration_s,
                  "stop after this much simulated time (s); 0 = fly the whole plan")
      ->capture_default_str();
  command.add_option("--step-s", m.step_s, "vehicle model integration step (s)")
      ->capture_default_str();
  command
      .add_option("--export", flags.export_format,
                  "tum: also write DIR/truth.tum and DIR/estimate.tum, the trajectories in the "
                  "TUM format evo reads (evo_ape tum DIR/truth.tum DIR/estimate.tum)")
      ->check(CLI::IsMember({"tum"}));
}

sim::MissionOptions resolve_mission_options(const MissionFlags& flags) {
  sim::MissionOptions m = flags.mission;
  m.loop = sim::parse_loop_mode(flags.loop);
  m.helm = sim::parse_helm(flags.helm);
  const bool helm_given = flags.helm_option != nullptr && flags.helm_option->count() > 0;
  if (m.loop == sim::LoopMode::kOpen && !helm_given) m.helm = sim::Helm::kSimulator;
  m.give_depth = !flags.no_depth;
  if (const std::string why = m.validate(); !why.empty()) {
    throw InputError("mission", why);
  }
  return m;
}

void export_mission(const MissionFlags& flags, const sim::MissionResult& result,
                    const std::filesystem::path& dir) {
  if (flags.export_format == "tum") sim::write_mission_tum(result, dir);
}

}  // namespace lblcheck::cli
