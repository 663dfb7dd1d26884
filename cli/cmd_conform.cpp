// `lblcheck conform`: the whole conformance battery (the fixed hand-picked
// checks and a bounded, deterministic property run) against one estimator,
// one verdict per check, and a certificate (index.html, junit.xml) in -o DIR.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command_registry.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "core/parse_values.h"
#include "lblcheck/conformance/conform.h"

namespace lblcheck::cli {
namespace {

struct ConformCliOptions {
  std::string spec, out_dir;
  std::vector<std::string> estimator_opts;
  EstimatorOptions estimator;
  conformance::ConformOptions conform;
};

void run(ConformCliOptions c) {
  for (const std::string& kv : c.estimator_opts) {
    auto [key, value] = parse_key_value(kv, "--estimator-opt");
    c.estimator.options.insert_or_assign(std::move(key), std::move(value));
  }
  if (!(c.estimator.fix_timeout_s > 0)) {
    throw InputError("--fix-timeout-s", "must be > 0");
  }
  if (c.conform.property_cases < 0) {
    throw InputError("--property-cases", "must be >= 0");
  }
  c.estimator.seed = c.conform.seed;
  const conformance::ConformReport report = conformance::run_conformance(
      c.spec, c.estimator, c.conform, [](const std::string& line) { std::cout << line << "\n"; });
  conformance::write_certificate(report, c.out_dir);
  std::cout << "conform: " << report.estimator_spec << ": "
            << (report.passed()
                    ? "CONFORMS, all " + std::to_string(report.checks.size()) + " checks passed"
                    : "DOES NOT CONFORM, " + std::to_string(report.failed_count()) + " of " +
                          std::to_string(report.checks.size()) + " checks failed")
            << "; certificate " << c.out_dir << "/index.html, " << c.out_dir << "/junit.xml\n";
  set_exit_code(report.passed() ? kExitOk : kExitFailures);
}

void setup_conform(CLI::App& app) {
  auto o = std::make_shared<ConformCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "conform",
      "Conformance certificate of an estimator: every check of the fixed battery (exact fixes "
      "at the centre, near each beacon, on each baseline, outside the square, on a grid; "
      "dropouts, bad input, reset, permutation, translation, sound speed, turnaround, unknown "
      "options; the whole fix at hand-picked hard places) and a bounded, deterministic run of "
      "every fuzz property on the cases lblcheck fuzz draws for the same seed. One verdict per "
      "check, printed and written as index.html and junit.xml into -o DIR (a check's name is "
      "its JUnit test case). Exit 0 when every check passes, 1 when one fails, 2 on bad input "
      "(an estimator that cannot be opened, a refused --estimator-opt). docs/conformance.md "
      "explains the checks and the CMake kit for plugin projects.");
  cmd->add_option("--estimator", o->spec,
                  "estimator under test: builtin:NAME | PATH.so | exec:COMMAND | tcp://HOST:PORT")
      ->required();
  cmd->add_option("--estimator-opt", o->estimator_opts, "estimator option KEY=VALUE (repeatable)");
  cmd->add_option("--property-cases", o->conform.property_cases,
                  "generated cases per property (12 properties)")
      ->capture_default_str();
  cmd->add_option("--seed", o->conform.seed,
                  "seed of the property run: the same seed gives the same cases")
      ->capture_default_str();
  cmd->add_flag("--in-process", o->estimator.in_process,
                "load a shared-library estimator into this process (fast; a crash kills lblcheck)");
  cmd->add_option("--fix-timeout-s", o->estimator.fix_timeout_s,
                  "per-fix deadline of out-of-process transports, seconds (a hang is TIMEOUT)")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->out_dir, "output folder: index.html, junit.xml")->required();
  cmd->callback([o] { run(*o); });
}

LBLCHECK_REGISTER_COMMAND("conform", setup_conform);

}  // namespace
}  // namespace lblcheck::cli
