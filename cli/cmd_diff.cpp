// `lblcheck diff BEFORE AFTER -o DIR`: two sweep (or two fuzz) report
// folders compared (diff/): failure regions new, fixed, grown or shrunk,
// fuzz signatures new and gone. Exit 1 when anything is new.
#include <iostream>
#include <memory>
#include <string>

#include "cli/command_registry.h"
#include "cli/log_output.h"
#include "core/errors.h"
#include "core/exit_codes.h"
#include "diff/diff_report.h"
#include "diff/report_folder.h"

namespace lblcheck::cli {
namespace {

struct DiffCliOptions {
  std::string before, after, output_dir;
};

void run_sweeps(const DiffCliOptions& o) {
  const diff::SweepFolder before = diff::read_sweep_folder(o.before);
  const diff::SweepFolder after = diff::read_sweep_folder(o.after);
  const diff::SweepDiff d = diff::diff_sweeps(before, after);
  diff::write_sweep_diff(o.output_dir, before, after, d);
  for (const diff::RegionChange& c : d.changes) {
    if (c.status == diff::RegionStatus::kSame) continue;
    result_out() << "  " << diff::to_string(c.status) << " " << sweep::to_string(c.attribution)
                 << " " << (c.after.empty() ? "(before " + c.before.front() + ")" : c.after)
                 << " at (" << c.centroid_m[0] << ", " << c.centroid_m[1]
                 << "): " << c.area_before_m2 << " -> " << c.area_after_m2 << " m^2, IoU " << c.iou
                 << "\n";
  }
  result_out() << "diff: " << d.count(diff::RegionStatus::kNew) << " new, "
               << d.count(diff::RegionStatus::kGrown) << " grown, "
               << d.count(diff::RegionStatus::kWorse) << " worse, "
               << d.count(diff::RegionStatus::kShrunk) << " shrunk, "
               << d.count(diff::RegionStatus::kSame) << " unchanged, "
               << d.count(diff::RegionStatus::kFixed) << " fixed regions; report " << o.output_dir
               << "/index.html\n";
  set_exit_code(d.anything_new() ? kExitFailures : kExitOk);
}

void run_fuzz(const DiffCliOptions& o) {
  const diff::FuzzFolder before = diff::read_fuzz_folder(o.before);
  const diff::FuzzFolder after = diff::read_fuzz_folder(o.after);
  const diff::FuzzDiff d = diff::diff_fuzz(before, after);
  diff::write_fuzz_diff(o.output_dir, before, after, d);
  for (const diff::SignatureChange& c : d.changes)
    if (c.status != "still") result_out() << "  " << c.status << " " << c.failure.signature << "\n";
  result_out() << "diff: " << d.count("new") << " new, " << d.count("still") << " still failing, "
               << d.count("gone") << " gone signatures; report " << o.output_dir << "/index.html\n";
  set_exit_code(d.anything_new() ? kExitFailures : kExitOk);
}

void run(const DiffCliOptions& o) {
  const diff::ReportKind a = diff::report_kind(o.before), b = diff::report_kind(o.after);
  if (a != b)
    throw InputError(o.after, "AFTER",
                     std::string("a ") + diff::to_string(b) + " report, but BEFORE is a " +
                         diff::to_string(a) + " report: compare two of one kind");
  if (a == diff::ReportKind::kSweep) {
    run_sweeps(o);
  } else {
    run_fuzz(o);
  }
}

void setup_diff(CLI::App& app) {
  auto o = std::make_shared<DiffCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "diff",
      "Compare two sweep (or two fuzz) report folders, e.g. two versions of one estimator: "
      "failure regions new, grown, worse (a more severe verdict), shrunk or fixed (area and IoU, "
      "matched within one attribution), fuzz signatures new and gone. Writes DIR/diff.json, "
      "DIR/junit.xml and DIR/index.html (both verdict maps). Exit 1 when anything is new or "
      "worse: what a navigation "
      "library's CI runs on each change.");
  cmd->add_option("BEFORE", o->before, "report folder of the earlier run")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("AFTER", o->after, "report folder of the later run")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", o->output_dir, "output folder")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace

LBLCHECK_REGISTER_COMMAND("diff",
                          "compare two sweep or fuzz report folders: what is new, what is fixed",
                          setup_diff);

}  // namespace lblcheck::cli
