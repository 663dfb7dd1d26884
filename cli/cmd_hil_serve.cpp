// `lblcheck hil-serve`: hardware-in-the-loop. The simulator listens, the
// vehicle software connects (as the paper's QNX computer did over TCP/IP)
// and flies the mission as the estimator, over the wire protocol
// (docs/protocol.md). A vehicle that disconnects or stops answering ends the
// mission with a clear error; the pings so far stay in DIR/pings.csv.
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/log_output.h"
#include "cli/mission_flags.h"
#include "cli/run_control_options.h"
#include "cli/scenario_option.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sim/mission_files.h"
#include "sim/mission_report.h"
#include "sim/mission_runner.h"
#include "transport/host_port.h"
#include "transport/tcp_client.h"

namespace lblcheck::cli {
namespace {

struct HilCliOptions {
  std::string scenario;
  RunControl run;
  std::string listen = "127.0.0.1:0";
  MissionFlags flags;
  double accept_timeout_s = 60.0;
  double fix_timeout_s = 2.0;
  double reconnect_timeout_s = 5.0;
  std::string output_dir;
};

void run(HilCliOptions& o) {
  const Scenario scenario = load_scenario(o.scenario);
  if (!scenario.mission) {
    throw InputError(scenario.source, "mission", "the scenario has no mission");
  }
  const sim::MissionOptions mission = resolve_mission_options(o.flags);
  const bool vehicle_steers = mission.helm == sim::Helm::kVehicle;
  if (!(o.accept_timeout_s > 0.0)) {
    throw InputError("--accept-timeout-s", "must be > 0 s");
  }
  const EstimatorOptions eo = resolve_link_options(o.fix_timeout_s, mission.seed);
  if (!(o.reconnect_timeout_s >= 0.0)) {
    throw InputError("--reconnect-timeout-s", "must be >= 0 s");
  }
  std::string why;
  const std::optional<wire::HostPort> at = wire::parse_host_port(o.listen, true, &why);
  if (!at) throw InputError("--listen", why + " (got '" + o.listen + "')");

  auto acceptor = std::make_shared<wire::TcpAcceptor>(at->host, at->port);
  // Always printed, even with --quiet: scripts read the port from it.
  std::cout << "hil-serve: listening on "
            << wire::host_port_text(acceptor->host(), acceptor->port()) << std::endl;
  std::unique_ptr<wire::WireClient> vehicle =
      wire::accept_tcp_estimator(acceptor, eo, o.accept_timeout_s, o.reconnect_timeout_s);
  vehicle->configure(make_lbl_config(scenario));
  const std::string label = "hil:" + vehicle->describe();
  result_out() << "hil-serve: vehicle connected: " << vehicle->describe() << std::endl;

  if (vehicle_steers) {
    result_out() << "hil-serve: closed loop, the vehicle software steers" << std::endl;
  }
  sim::MissionControl control;
  const InterruptibleRun interruptible(o.run);
  control.stop = o.run.stop;
  const sim::MissionResult result =
      sim::fly_mission_with_client(scenario, mission, *vehicle, label, o.output_dir, control);
  export_mission(o.flags, result, o.output_dir);
  vehicle.reset();  // says BYE to a vehicle still connected

  const sim::MissionStats s = sim::mission_stats(result.pings);
  result_out() << "hil-serve: " << s.pings << " pings, " << s.fixes << " fixes (fix rate "
               << s.fix_rate << "), error RMS " << s.error_rms_m << " m; outputs in "
               << o.output_dir << std::endl;
  if (!result.complete) {
    log_warning() << "lblcheck hil-serve: mission stopped early: " << result.stop_reason << " (the "
                  << s.pings << " pings so far are in " << o.output_dir << "/pings.csv)\n";
  }
  set_exit_code(!result.complete || s.fixes < s.pings ? kExitFailures : kExitOk);
}

void setup_hil_serve(CLI::App& app) {
  auto o = std::make_shared<HilCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "hil-serve",
      "Hardware-in-the-loop: listen for the vehicle software (wire protocol, docs/protocol.md), "
      "then fly the scenario's mission with it as the estimator. Writes DIR/pings.csv "
      "(streamed), DIR/summary.json and DIR/trajectory.png. Exit 1 when pings went without a "
      "fix or the vehicle disconnected or stopped answering (results so far are kept).");
  add_scenario_option(*cmd, o->scenario, ScenarioDefault::kPaper);
  cmd->add_option("--listen", o->listen,
                  "HOST:PORT to listen on: a name (localhost), an IPv4 address, or an IPv6 one "
                  "in brackets ([::1]:5555); port 0: any free port, printed")
      ->capture_default_str();
  add_mission_options(*cmd, o->flags, "vehicle", "vehicle software");
  cmd->add_option("--accept-timeout-s", o->accept_timeout_s,
                  "how long to wait for the vehicle to connect (s)")
      ->capture_default_str();
  add_fix_timeout_option(*cmd, o->fix_timeout_s,
                         "; the same for each set-point (HELM); 3 failed pings in a row (late, "
                         "malformed, or the vehicle gone) end the mission, results so far kept");
  cmd->add_option("--reconnect-timeout-s", o->reconnect_timeout_s,
                  "after the link drops, how long each ping waits for the vehicle to reconnect (s)")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output_dir, "output folder")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("hil-serve",
                          "hardware in the loop: fly the mission with vehicle software over TCP",
                          setup_hil_serve);

}  // namespace lblcheck::cli
