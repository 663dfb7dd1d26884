// `lblcheck conform`: the whole conformance battery (the fixed hand-picked
// checks and a bounded, deterministic property run) against one estimator,
// one verdict per check, and a certificate (index.html, junit.xml,
// summary.json) in -o DIR.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/estimator_options.h"
#include "cli/log_output.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "lblcheck/conformance/conform.h"

namespace lblcheck::cli {
namespace {

struct ConformCliOptions {
  std::string out_dir;
  EstimatorFlags estimator;
  conformance::ConformOptions conform;
};

void run(const ConformCliOptions& c) {
  if (c.conform.property_cases < 0) {
    throw InputError("--property-cases", "must be >= 0");
  }
  // The property run's seed is also create()'s.
  const EstimatorUnderTest estimator = resolve_estimator(c.estimator, {}, c.conform.seed);
  const conformance::ConformReport report =
      conformance::run_conformance(estimator.spec, estimator.options, c.conform,
                                   [](const std::string& line) { result_out() << line << "\n"; });
  conformance::write_certificate(report, c.out_dir);
  result_out() << "conform: " << report.estimator_spec << ": "
               << (report.passed()
                       ? "CONFORMS, all " + std::to_string(report.checks.size()) + " checks passed"
                       : "DOES NOT CONFORM, " + std::to_string(report.failed_count()) + " of " +
                             std::to_string(report.checks.size()) + " checks failed")
               << "; certificate " << c.out_dir << "/index.html, " << c.out_dir << "/junit.xml, "
               << c.out_dir << "/summary.json\n";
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
      "check, printed and written as index.html, junit.xml and summary.json into -o DIR (a "
      "check's name is "
      "its JUnit test case). Exit 0 when every check passes, 1 when one fails, 2 on bad input "
      "(an estimator that cannot be opened, a refused --estimator-opt). docs/conformance.md "
      "explains the checks and the CMake kit for plugin projects.");
  add_estimator_options(*cmd, o->estimator, EstimatorDefault::kRequired);
  cmd->add_option("--property-cases", o->conform.property_cases,
                  "generated cases per property (12 properties)")
      ->capture_default_str();
  cmd->add_option("--seed", o->conform.seed,
                  "seed of the property run: the same seed gives the same cases")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->out_dir, "output folder: index.html, junit.xml, summary.json")
      ->required();
  cmd->callback([o] { run(*o); });
}

LBLCHECK_REGISTER_COMMAND(
    "conform", "conformance certificate of an estimator: the whole battery, HTML and JUnit",
    setup_conform);

}  // namespace
}  // namespace lblcheck::cli
