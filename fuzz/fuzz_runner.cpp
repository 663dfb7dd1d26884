// The fuzz loop: corpus first, then seeded cases until the budget is spent;
// each failure shrunk, signed, written once.
#include "fuzz/fuzz_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "core/option_problem.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "lblcheck/conformance/option_check.h"
#include "fuzz/reproducer.h"
#include "transport/metered_client.h"

namespace lblcheck::fuzz {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string quote_arg(const std::string& s) {
  if (s.find_first_of(" '\"$\\") == std::string::npos) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string FuzzOptions::validate() const {
  if (estimator_spec.empty()) return "estimator_spec: is required";
  if (properties.empty()) return "properties: names no property";
  if (!(time_budget_s >= 0) || !std::isfinite(time_budget_s)) return "time_budget_s: must be >= 0";
  if (max_cases < 0) return "max_cases: must be >= 0";
  if (!(shrink_budget_s >= 0) || !std::isfinite(shrink_budget_s))
    return "shrink_budget_s: must be >= 0";
  if (max_shrink_steps < 0) return "max_shrink_steps: must be >= 0";
  if (!(fix_timeout_s > 0) || !std::isfinite(fix_timeout_s)) return "fix_timeout_s: must be > 0";
  if (out_dir.empty()) return "out_dir: is required (-o DIR)";
  if (min_metered_fixes < 0) return "min_metered_fixes: must be >= 0";
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    return "shard: --shard K/N needs 0 <= K < N";
  if (const std::string bad = resources.validate(); !bad.empty()) return bad;
  return tolerances.validate();
}

std::string reproduce_command(const FuzzOptions& o, const std::filesystem::path& file) {
  std::string cmd = "lblcheck fuzz --estimator " + quote_arg(o.estimator_spec);
  for (const auto& [k, v] : o.estimator_options)
    cmd += " --estimator-opt " + quote_arg(k + "=" + v);
  if (o.in_process) cmd += " --in-process";
  std::ostringstream t;
  t << o.fix_timeout_s;
  if (o.fix_timeout_s != 1.0) cmd += " --fix-timeout-s " + t.str();
  return cmd + " --replay " + quote_arg(file.string());
}

std::string failure_signature(Property p, const PropertyResult& r) {
  // A create() that fails fails every property alike: one signature.
  std::string out = std::string(r.in_create ? "create" : to_string(p)) + "/" +
                    (r.finding.empty() ? std::string(to_string(r.outcome)) : r.finding);
  if (!r.shape.empty()) out += "/" + r.shape;
  return out;
}

ReplayOutcome replay_reproducer(const std::filesystem::path& file, EstimatorClient& client,
                                const PropertyTolerances& tol) {
  const ReproducerHeader h = read_reproducer_header(file);
  ReplayOutcome out;
  out.property = h.property;
  out.result = guarded_check(h.property, client, h.genome, tol);
  out.signature = out.result.status == CaseStatus::kFail ? failure_signature(h.property, out.result)
                                                         : h.signature;
  return out;
}

FuzzReport run_fuzz(const FuzzOptions& o, const std::function<void(const std::string&)>& log) {
  require_no_problem(o.validate());
  EstimatorOptions eo;
  eo.options = o.estimator_options;
  eo.seed = o.seed;
  eo.fix_timeout_s = o.fix_timeout_s;
  eo.in_process = o.in_process;
  // Every call goes through the meter: latency and resident memory of each fix.
  auto metered = std::make_unique<MeteredClient>(open_estimator(o.estimator_spec, eo));
  MeteredClient& meter = *metered;
  std::unique_ptr<EstimatorClient> client = std::move(metered);
  check_estimator_options(o.estimator_spec, eo, *client);

  FuzzReport report;
  const auto note_limit = [&](const PropertyResult& r) {
    if (r.capability_limit.empty()) return;
    if (report.capability_limits[r.capability_limit]++ == 0)
      log("capability limit: the estimator " + r.capability_limit + " (" + r.detail + ")");
  };
  const auto t0 = Clock::now();
  std::set<std::string> known;  // signatures held by the corpus
  std::set<std::string> seen;   // signatures reported in this run
  const std::filesystem::path repro_dir = o.out_dir / "reproducers";
  ensure_directory(repro_dir);

  // 1. The corpus, replayed first: known failures are re-checked before new cases.
  if (!o.corpus_dir.empty()) {
    ensure_directory(o.corpus_dir);
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(o.corpus_dir))
      if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      ReproducerHeader h;
      try {
        h = read_reproducer_header(file);
      } catch (const InputError& e) {
        log(std::string("corpus: skipped ") + e.what());
        continue;
      }
      known.insert(h.signature);
      ++report.corpus_replayed;
      const PropertyResult r = guarded_check(h.property, *client, h.genome, o.tolerances);
      if (r.status != CaseStatus::kFail) {
        log("corpus: " + file.filename().string() + " now passes (" + h.signature + ")");
        continue;
      }
      ++report.corpus_still_failing;
      FailureRecord f;
      f.property = h.property;
      f.signature = h.signature;
      f.result = r;
      f.genome = f.original = h.genome;
      f.known = f.from_corpus = true;
      f.reproducer = file;
      f.command = reproduce_command(o, file);
      seen.insert(h.signature);
      log("KNOWN FAIL " + h.signature + ": " + r.detail + "\n  reproduce: " + f.command);
      report.failures.push_back(std::move(f));
    }
  }

  // 2. New cases: case i uses case_seed(seed, i) and property i mod count.
  // With --max-cases the clock decides nothing (neither when to stop nor how
  // far to shrink), so the same cases and failures come out on any machine.
  const bool counted = o.max_cases > 0;
  const auto loop0 = Clock::now();
  const size_t np = o.properties.size();
  for (uint64_t i = static_cast<uint64_t>(o.shard_index);;
       i += static_cast<uint64_t>(o.shard_count)) {
    if (o.stop != nullptr && o.stop->load()) {
      report.interrupted = true;
      break;
    }
    if (counted && static_cast<int64_t>(i) >= o.max_cases) break;
    // A clocked run goes on past its budget until enough fixes are metered
    // to judge a leak (the nightly profile), unless a leak is evident already.
    if (!counted && seconds_since(loop0) >= o.time_budget_s &&
        (meter.meter().fixes() >= o.min_metered_fixes || meter.meter().leak_evident(o.resources)))
      break;
    const Property p = o.properties[i % np];
    const Genome g = random_genome(case_seed(o.seed, i));
    PropertyResult r = guarded_check(p, *client, g, o.tolerances);
    if (o.stop != nullptr && o.stop->load()) {
      report.interrupted = true;  // the case in flight was cut short: not a verdict
      break;
    }
    PropertyStats& st = report.stats[p];
    ++st.cases;
    ++report.cases;
    if (r.status == CaseStatus::kPass) {
      ++st.passed;
      continue;
    }
    if (r.status == CaseStatus::kDiscard) {
      ++st.discarded;
      note_limit(r);
      continue;
    }
    ++st.failed;
    // Shrink greedily: the first candidate that fails with the same
    // signature wins (a candidate failing otherwise is another defect).
    const std::string sig = failure_signature(p, r);
    Genome cur = g;
    int steps = 0;
    const auto s0 = Clock::now();
    for (bool improved = true; improved;) {
      improved = false;
      for (const Genome& cand : shrink_candidates(cur)) {
        if (steps >= o.max_shrink_steps) break;
        if (o.stop != nullptr && o.stop->load()) break;
        if (!counted && seconds_since(s0) >= o.shrink_budget_s) break;
        ++steps;
        PropertyResult rr = guarded_check(p, *client, cand, o.tolerances);
        if (rr.status == CaseStatus::kFail && failure_signature(p, rr) == sig) {
          cur = cand;
          r = std::move(rr);
          improved = true;
          break;
        }
      }
    }
    if (!seen.insert(sig).second) continue;  // deduplicated
    FailureRecord f;
    f.property = p;
    f.signature = sig;
    f.result = r;
    f.genome = cur;
    f.original = g;
    f.case_index = i;
    f.shrink_steps = steps;
    f.found_after_s = seconds_since(t0);
    f.known = known.count(sig) > 0;
    const std::string text =
        reproducer_text({p, sig, cur}, r, o.estimator_spec, o.estimator_options);
    f.reproducer = repro_dir / (signature_slug(sig) + ".yaml");
    write_file_atomic(f.reproducer, text);
    if (!o.corpus_dir.empty() && !f.known && o.write_corpus) {
      write_file_atomic(o.corpus_dir / (signature_slug(sig) + ".yaml"), text);
      f.reproducer = o.corpus_dir / (signature_slug(sig) + ".yaml");
    }
    f.command = reproduce_command(o, f.reproducer);
    std::ostringstream line;
    line << (f.known ? "KNOWN FAIL " : "NEW FAIL ") << sig << " seed=" << o.seed << " case=" << i
         << " after " << f.found_after_s << " s, shrunk in " << steps << " steps: " << r.detail
         << "\n  truth (" << r.truth_end_m.x() << ", " << r.truth_end_m.y() << ", "
         << r.truth_end_m.z() << ") m; reproduce: " << f.command << "\n  or: lblcheck replay "
         << quote_arg(f.reproducer.string()) << " --estimator " << quote_arg(o.estimator_spec);
    log(line.str());
    report.failures.push_back(std::move(f));
    if (o.stop_at_first) break;
  }
  report.capabilities = client->capabilities().describe();
  report.estimator_identity = client->identity();
  // 3. Resources over every fix of the run (corpus, cases, shrinking).
  meter.sample_now();
  const ResourceMeter* meters[] = {&meter.meter()};
  report.resources = summarize_resources(meters, o.resources);
  report.resource_failures = judge_resources(report.resources, o.resources);
  for (const ResourceFailure& f : report.resource_failures)
    log("FAIL " + f.signature + ": " + f.detail);
  report.elapsed_s = seconds_since(t0);
  return report;
}

}  // namespace lblcheck::fuzz
