#include "scale/fuzz_shard.h"

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <random>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "fuzz/reproducer.h"
#include "reports/json_io.h"
#include "scale/resource_merge.h"
#include "scale/shard_sweep.h"

namespace lblcheck::scale {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRecordFile = "shard.fuzz";
constexpr const char* kTimingFile = "timing.json";

std::string shard_dir_name(int shard, int shards) {
  return "fuzz-shard-" + std::to_string(shard) + "-of-" + std::to_string(shards);
}

// What decides a campaign's cases (the shard aside): shards of one campaign agree on it.
nlohmann::json campaign_json(const fuzz::FuzzOptions& o) {
  std::vector<int> properties;
  for (fuzz::Property p : o.properties) properties.push_back(static_cast<int>(p));
  return {{"estimator_spec", o.estimator_spec},
          {"estimator_options", o.estimator_options},
          {"properties", properties},
          {"seed", o.seed},
          {"max_cases", o.max_cases},
          {"time_budget_s", o.time_budget_s},
          {"corpus_dir", o.corpus_dir.string()},
          {"fix_timeout_s", o.fix_timeout_s},
          {"in_process", o.in_process},
          {"min_metered_fixes", o.min_metered_fixes},
          {"fix_deadline_ms", o.resources.fix_deadline_ms},
          {"leak_threshold_bytes_per_fix", o.resources.leak_threshold_bytes_per_fix},
          {"leak_min_fixes", o.resources.leak_min_fixes},
          {"leak_min_growth_bytes", o.resources.leak_min_growth_bytes}};
}

fuzz::FuzzOptions campaign_from(const nlohmann::json& j) {
  fuzz::FuzzOptions o;
  o.estimator_spec = j.at("estimator_spec").get<std::string>();
  o.estimator_options = j.at("estimator_options").get<std::map<std::string, std::string>>();
  o.properties.clear();
  for (int p : j.at("properties").get<std::vector<int>>())
    o.properties.push_back(static_cast<fuzz::Property>(p));
  o.seed = j.at("seed").get<uint64_t>();
  o.max_cases = j.at("max_cases").get<int64_t>();
  o.time_budget_s = j.at("time_budget_s").get<double>();
  o.corpus_dir = j.at("corpus_dir").get<std::string>();
  o.fix_timeout_s = j.at("fix_timeout_s").get<double>();
  o.in_process = j.at("in_process").get<bool>();
  o.min_metered_fixes = j.at("min_metered_fixes").get<int64_t>();
  o.resources.fix_deadline_ms = j.at("fix_deadline_ms").get<double>();
  o.resources.leak_threshold_bytes_per_fix = j.at("leak_threshold_bytes_per_fix").get<double>();
  o.resources.leak_min_fixes = j.at("leak_min_fixes").get<int64_t>();
  o.resources.leak_min_growth_bytes = j.at("leak_min_growth_bytes").get<int64_t>();
  return o;
}

std::string campaign_fingerprint(const nlohmann::json& campaign) {
  const std::string text = campaign.dump();
  char hex[9];
  std::snprintf(
      hex, sizeof hex, "%08lx",
      crc32(0L, reinterpret_cast<const Bytef*>(text.data()), static_cast<uInt>(text.size())) &
          0xffffffffUL);
  return hex;
}

nlohmann::json failure_json(const fuzz::FailureRecord& f) {
  const fuzz::PropertyResult& r = f.result;
  // A corpus file is named by its path (every shard replays the same
  // corpus); a new one by its name in the shard's reproducers/.
  const std::string file = f.from_corpus ? f.reproducer.string() : f.reproducer.filename().string();
  return {{"t", "failure"},
          {"signature", f.signature},
          {"property", static_cast<int>(f.property)},
          {"case", f.case_index},
          {"shrink_steps", f.shrink_steps},
          {"known", f.known},
          {"from_corpus", f.from_corpus},
          {"file", file},
          {"outcome", static_cast<int>(r.outcome)},
          {"finding", r.finding},
          {"shape", r.shape},
          {"flags", r.flags},
          {"reason", r.reason},
          {"detail", r.detail},
          {"in_create", r.in_create},
          {"truth_m", {r.truth_end_m.x(), r.truth_end_m.y(), r.truth_end_m.z()}}};
}

// The corpus's copy first, then the lowest case: the order the unsharded
// campaign meets a signature's failures in.
std::pair<bool, uint64_t> failure_rank(const nlohmann::json& f) {
  return {!f["from_corpus"].get<bool>(), f["case"].get<uint64_t>()};
}

struct ShardCopy {
  fs::path dir;
  nlohmann::json header;
  std::vector<nlohmann::json> records;
};

std::vector<fs::path> shard_folders(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::path& in : inputs) {
    if (fs::exists(in / kRecordFile, ec)) {
      out.push_back(in);
      continue;
    }
    if (!fs::is_directory(in, ec)) continue;
    std::vector<fs::path> subs;
    for (const auto& e : fs::directory_iterator(in))
      if (e.is_directory() && e.path().filename().string().rfind("fuzz-shard-", 0) == 0 &&
          fs::exists(e.path() / kRecordFile, ec))
        subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    out.insert(out.end(), subs.begin(), subs.end());
  }
  return out;
}

}  // namespace

bool holds_fuzz_shards(const std::vector<fs::path>& inputs) {
  return !shard_folders(inputs).empty();
}

fs::path fuzz_shard_staging(const fs::path& run_dir, const ShardId& shard) {
  std::random_device rd;
  return run_dir / ("." + shard_dir_name(shard.index, shard.count) + ".tmp." +
                    std::to_string(getpid()) + "." + std::to_string(rd() % 100000));
}

CommitResult commit_fuzz_shard(const fuzz::FuzzOptions& options, const fuzz::FuzzReport& report,
                               const ShardId& shard, const fs::path& staging,
                               const fs::path& run_dir) {
  const nlohmann::json campaign = campaign_json(options);
  nlohmann::json timing = {{"elapsed_s", report.elapsed_s},
                           {"resources", summary_to_json(report.resources)},
                           {"found_after_s", nlohmann::json::object()}};
  {
    FramedWriter w(staging / kRecordFile,
                   shard_header({{"kind", "fuzz-shard"},
                                 {"fingerprint", campaign_fingerprint(campaign)},
                                 {"shard", shard.index},
                                 {"shards", shard.count},
                                 {"counted", options.max_cases > 0},
                                 {"campaign", campaign}}));
    w.line(nlohmann::json({{"t", "capabilities"}, {"text", report.capabilities}}).dump());
    w.line(nlohmann::json({{"t", "estimator"},
                           {"name", report.estimator_identity.name},
                           {"version", report.estimator_identity.version}})
               .dump());
    w.line(nlohmann::json({{"t", "corpus"},
                           {"replayed", report.corpus_replayed},
                           {"still_failing", report.corpus_still_failing}})
               .dump());
    w.line(
        nlohmann::json({{"t", "cases"}, {"n", report.cases}, {"interrupted", report.interrupted}})
            .dump());
    for (const auto& [p, st] : report.stats)
      w.line(nlohmann::json({{"t", "stats"},
                             {"property", static_cast<int>(p)},
                             {"cases", st.cases},
                             {"passed", st.passed},
                             {"discarded", st.discarded},
                             {"failed", st.failed}})
                 .dump());
    for (const auto& [text, cases] : report.capability_limits)
      w.line(nlohmann::json({{"t", "limit"}, {"text", text}, {"cases", cases}}).dump());
    for (const fuzz::FailureRecord& f : report.failures) {
      w.line(failure_json(f).dump());
      timing["found_after_s"][f.signature] = f.found_after_s;
    }
    w.commit();
  }
  reports::write_json(staging / kTimingFile, timing);
  const fs::path final_dir = run_dir / shard_dir_name(shard.index, shard.count);
  std::error_code ec;
  fs::rename(staging, final_dir, ec);
  CommitResult out;
  out.path = final_dir;
  if (!ec) return out;
  if (!fs::exists(final_dir / kRecordFile))
    throw InputError(final_dir.string(), "cannot commit the shard: " + ec.message());
  if (same_bytes(staging / kRecordFile, final_dir / kRecordFile)) {
    fs::remove_all(staging);
    out.outcome = CommitOutcome::kIdentical;
    return out;
  }
  out.outcome = CommitOutcome::kDiffers;
  out.path = final_dir.string() + ".differs-" + verify_framed_file(staging / kRecordFile).crc32;
  fs::rename(staging, out.path);
  return out;
}

FuzzMerge merge_fuzz(const std::vector<fs::path>& inputs, bool partial, const fs::path& out) {
  FuzzMerge merge;
  std::map<int, std::vector<ShardCopy>> copies;
  std::string fingerprint;
  for (const fs::path& dir : shard_folders(inputs)) {
    const FramedInfo info = verify_framed_file(dir / kRecordFile);
    if (!info.valid) {
      merge.damaged.push_back({0, -1, info.why, {dir / kRecordFile}});
      continue;
    }
    ShardCopy c{dir, parse_header(info.header, dir / kRecordFile), {}};
    if (c.header.value("kind", "") != "fuzz-shard") continue;
    if (fingerprint.empty()) {
      fingerprint = c.header["fingerprint"];
      merge.shards = c.header["shards"];
      merge.options = campaign_from(c.header["campaign"]);
    } else if (c.header["fingerprint"] != fingerprint || c.header["shards"] != merge.shards) {
      throw InputError(dir.string(),
                       "is a shard of another fuzz campaign (other options or shard "
                       "count) than the first shard given");
    }
    FramedReader reader(dir / kRecordFile);
    while (auto line = reader.next()) c.records.push_back(nlohmann::json::parse(*line));
    copies[c.header["shard"].get<int>()].push_back(std::move(c));
  }
  if (fingerprint.empty())
    throw InputError("merge", "no committed fuzz shard in the folders given");
  std::vector<const ShardCopy*> chosen;
  for (int k = 0; k < merge.shards; ++k) {
    const auto it = copies.find(k);
    if (it == copies.end()) {
      merge.missing.push_back(k);
      continue;
    }
    const ShardCopy& first = it->second.front();
    chosen.push_back(&first);
    for (size_t i = 1; i < it->second.size(); ++i) {
      const ShardCopy& other = it->second[i];
      if (!first.header["counted"].get<bool>()) {
        ++merge.uncompared_copies;  // a clocked shard's cases depend on the machine
      } else if (same_bytes(first.dir / kRecordFile, other.dir / kRecordFile)) {
        ++merge.identical_copies;
      } else {
        merge.nondeterministic.push_back(
            {0,
             k,
             "computed more than once with different results (the first copy is merged)",
             {first.dir, other.dir}});
      }
    }
  }
  ensure_directory(out);
  if (!merge.missing.empty() && !partial) {
    merge.state = SweepMerge::State::kIncomplete;
  } else {
    merge.state =
        merge.missing.empty() ? SweepMerge::State::kComplete : SweepMerge::State::kPartial;
    fuzz::FuzzReport& r = merge.report;
    std::map<std::string, std::pair<nlohmann::json, const ShardCopy*>> best;  // per signature
    std::vector<ResourceSummary> timing;
    for (const ShardCopy* c : chosen) {
      nlohmann::json t;
      try {
        t = reports::read_json(c->dir / kTimingFile);
        timing.push_back(summary_from_json(t.at("resources")));
        r.elapsed_s = std::max(r.elapsed_s, t.at("elapsed_s").get<double>());
      } catch (const std::exception&) {
      }
      for (const nlohmann::json& rec : c->records) {
        const std::string type = rec["t"];
        if (type == "capabilities") r.capabilities = rec["text"];
        if (type == "estimator") r.estimator_identity = {rec["name"], rec["version"]};
        if (type == "corpus") {
          // Every shard replays the whole corpus: the same figures, not a sum.
          r.corpus_replayed = rec["replayed"];
          r.corpus_still_failing = rec["still_failing"];
        }
        if (type == "cases") {
          r.cases += rec["n"].get<int64_t>();
          r.interrupted = r.interrupted || rec["interrupted"].get<bool>();
        }
        if (type == "stats") {
          fuzz::PropertyStats& st =
              r.stats[static_cast<fuzz::Property>(rec["property"].get<int>())];
          st.cases += rec["cases"].get<int64_t>();
          st.passed += rec["passed"].get<int64_t>();
          st.discarded += rec["discarded"].get<int64_t>();
          st.failed += rec["failed"].get<int64_t>();
        }
        if (type == "limit") r.capability_limits[rec["text"]] += rec["cases"].get<int64_t>();
        if (type == "failure") {
          nlohmann::json f = rec;
          if (t.contains("found_after_s") && t["found_after_s"].contains(rec["signature"]))
            f["found_after_s"] = t["found_after_s"][rec["signature"].get<std::string>()];
          auto it = best.find(rec["signature"]);
          if (it == best.end() || failure_rank(f) < failure_rank(it->second.first))
            best[rec["signature"]] = {f, c};
        }
      }
    }
    // Reported in the order the unsharded run meets them: corpus, then by case.
    std::vector<std::pair<nlohmann::json, const ShardCopy*>> ordered;
    for (auto& [sig, v] : best) ordered.push_back(v);
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
      return failure_rank(a.first) < failure_rank(b.first);
    });
    ensure_directory(out / "reproducers");
    for (const auto& [j, c] : ordered) {
      fuzz::FailureRecord f;
      f.property = static_cast<fuzz::Property>(j["property"].get<int>());
      f.signature = j["signature"];
      f.case_index = j["case"];
      f.shrink_steps = j["shrink_steps"];
      f.known = j["known"];
      f.from_corpus = j["from_corpus"];
      f.found_after_s = j.value("found_after_s", 0.0);
      f.result.status = fuzz::CaseStatus::kFail;
      f.result.outcome = static_cast<FixKind>(j["outcome"].get<int>());
      f.result.finding = j["finding"];
      f.result.shape = j["shape"];
      f.result.flags = j["flags"];
      f.result.reason = j["reason"];
      f.result.detail = j["detail"];
      f.result.in_create = j["in_create"];
      const auto truth = j["truth_m"].get<std::array<double, 3>>();
      f.result.truth_end_m = Vec3(truth[0], truth[1], truth[2]);
      const std::string file = j["file"];
      if (f.from_corpus) {
        f.reproducer = file;
      } else {
        const fs::path from = c->dir / "reproducers" / file;
        std::ifstream in(from, std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        f.reproducer = out / "reproducers" / file;
        write_file_atomic(f.reproducer, text);
        if (!merge.options.corpus_dir.empty() && !f.known) {
          // Added to the corpus once, by the merge: the shards do not write it.
          ensure_directory(merge.options.corpus_dir);
          f.reproducer = merge.options.corpus_dir / file;
          write_file_atomic(f.reproducer, text);
        }
      }
      f.genome = fuzz::read_reproducer_header(f.reproducer).genome;
      f.original = f.genome;
      f.command = fuzz::reproduce_command(merge.options, f.reproducer);
      merge.new_signatures += f.known ? 0 : 1;
      r.failures.push_back(std::move(f));
    }
    r.resources = combine_resources(timing, merge.options.resources);
    r.resource_failures = judge_resources(r.resources, merge.options.resources);
    merge.options.out_dir = out;
    fuzz::write_fuzz_report(merge.options, r, out);
    if (merge.state == SweepMerge::State::kPartial) {
      nlohmann::json summary = reports::read_json(out / "summary.json");
      summary["partial"] = {{"missing_shards", merge.missing},
                            {"missing_array", array_list(merge.missing)},
                            {"shards", merge.shards}};
      summary["passed"] = false;
      reports::write_json(out / "summary.json", summary);
    }
  }
  nlohmann::json issues = nlohmann::json::array();
  for (const ShardIssue& i : merge.nondeterministic)
    issues.push_back({{"shard", i.shard},
                      {"what", i.what},
                      {"files", {i.files[0].string(), i.files[1].string()}}});
  reports::write_json(out / "merge.json",
                      {{"kind", "fuzz"},
                       {"state", merge.state == SweepMerge::State::kIncomplete ? "incomplete"
                                 : merge.state == SweepMerge::State::kPartial  ? "partial"
                                                                               : "complete"},
                       {"shards", merge.shards},
                       {"missing_shards", merge.missing},
                       {"missing_array", array_list(merge.missing)},
                       {"identical_copies", merge.identical_copies},
                       {"uncompared_copies", merge.uncompared_copies},
                       {"nondeterministic", issues},
                       {"new_signatures", merge.new_signatures},
                       {"signatures", merge.report.failures.size()}});
  return merge;
}

}  // namespace lblcheck::scale
