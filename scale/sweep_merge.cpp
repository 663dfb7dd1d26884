#include "scale/sweep_merge.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "reports/json_io.h"
#include "scale/framed_file.h"
#include "scale/resource_merge.h"
#include "scale/run_layout.h"
#include "scale/shard_record.h"
#include "scale/shard_spec.h"
#include "scale/shard_sweep.h"
#include "scale/task_plan.h"
#include "sweep/leaf_index.h"
#include "sweep/refinement.h"
#include "sweep/report.h"

namespace lblcheck::scale {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// The copy of one shard the merge reads, chosen among every copy found.
struct ChosenShard {
  fs::path file;
  fs::path run_dir;
  nlohmann::json header;
  uint64_t records = 0;
};

// A chosen copy whose checksum, computed as its cells were read, is not its
// trailer's: the merge starts again without it (rare, so the simple way).
struct DamagedCopy : std::runtime_error {
  DamagedCopy(fs::path f, const std::string& why) : std::runtime_error(why), file(std::move(f)) {}
  fs::path file;
};

// What a header that does not fit says: a damaged file when its bytes are
// damaged (the checksum says so), otherwise what is wrong with it.
std::string header_problem(const fs::path& file, const std::string& otherwise) {
  const FramedInfo checked = verify_framed_checksum(file);
  return checked.valid ? otherwise : checked.why;
}

class ShardCollector {
 public:
  ShardCollector(const std::vector<fs::path>& run_dirs, const SweepManifest& m, SweepMerge& merge,
                 const std::map<fs::path, std::string>& damaged)
      : run_dirs_(run_dirs), m_(m), merge_(merge), found_damaged_(damaged) {}

  // The copy of (phase, shard) to read; nullopt when none is committed.
  // Only the frame is read here: the checksum is checked as the cells are.
  std::optional<ChosenShard> choose(int phase, int shard) {
    std::optional<ChosenShard> chosen;
    std::vector<fs::path> differing;
    for (const fs::path& dir : run_dirs_) {
      for (const fs::path& file : copies(dir, phase, shard)) {
        if (const auto it = found_damaged_.find(file); it != found_damaged_.end()) {
          merge_.damaged.push_back({phase, shard, it->second, {file}});
          continue;
        }
        const FramedInfo frame = read_frame(file);
        if (!frame.valid) {
          merge_.damaged.push_back({phase, shard, frame.why, {file}});
          continue;
        }
        const nlohmann::json h = header_of(frame, file);
        std::string why;
        if (!h.is_object())
          why = header_problem(file, "its header is not the header of a sweep shard");
        else if (!names_this_shard(h, phase, shard))
          why = header_problem(file, "its header names another shard or sweep");
        if (why.empty()) {
          require_cell_format(h, file);
          why = record_size_problem(frame, kCellRecordBytes);
        }
        if (!why.empty()) {
          merge_.damaged.push_back({phase, shard, why, {file}});
          continue;
        }
        if (!chosen) {
          chosen = ChosenShard{file, dir, h, frame.records};
        } else if (same_bytes(chosen->file, file)) {
          ++merge_.identical_copies;
        } else if (const FramedInfo checked = verify_framed_checksum(file); !checked.valid) {
          // Other bytes because they are damaged: not another result. (The
          // chosen copy's checksum is checked as it is read.)
          merge_.damaged.push_back({phase, shard, checked.why, {file}});
        } else {
          differing.push_back(file);
        }
      }
    }
    if (chosen && !differing.empty()) {
      differing.insert(differing.begin(), chosen->file);
      merge_.nondeterministic.push_back(
          {phase, shard,
           "computed more than once with different results (the first copy is merged)", differing});
    }
    return chosen;
  }

 private:
  // The committed copy, then the differing ones kept beside it.
  std::vector<fs::path> copies(const fs::path& dir, int phase, int shard) const {
    const fs::path canonical = shard_file(dir, phase, shard, m_.shards);
    std::vector<fs::path> out;
    std::error_code ec;
    if (fs::exists(canonical, ec)) out.push_back(canonical);
    if (fs::is_directory(phase_dir(dir, phase), ec)) {
      std::vector<fs::path> extra;
      const std::string prefix = canonical.filename().string() + ".differs-";
      for (const auto& e : fs::directory_iterator(phase_dir(dir, phase)))
        if (e.path().filename().string().rfind(prefix, 0) == 0) extra.push_back(e.path());
      std::sort(extra.begin(), extra.end());
      out.insert(out.end(), extra.begin(), extra.end());
    }
    return out;
  }

  // The header as JSON; null when it does not parse and the file is damaged
  // (a header that does not parse in an undamaged file is bad input).
  static nlohmann::json header_of(const FramedInfo& frame, const fs::path& file) {
    try {
      return parse_header(frame.header, file);
    } catch (const InputError&) {
      if (!verify_framed_checksum(file).valid) return nullptr;
      throw;
    }
  }

  bool names_this_shard(const nlohmann::json& h, int phase, int shard) const {
    return h.value("kind", "") == "sweep-shard" && h.value("fingerprint", "") == m_.fingerprint &&
           h.value("phase", -1) == phase && h.value("shard", -1) == shard &&
           h.value("shards", -1) == m_.shards;
  }

  const std::vector<fs::path>& run_dirs_;
  const SweepManifest& m_;
  SweepMerge& merge_;
  const std::map<fs::path, std::string>& found_damaged_;
};

// Reads one phase's cells in task order from the shards that own them, one
// block of records at a time, checking each file's checksum in the same pass.
class PhaseReader {
 public:
  explicit PhaseReader(const std::vector<std::optional<ChosenShard>>& shards) {
    for (const auto& s : shards) {
      files_.push_back(s ? s->file : fs::path());
      readers_.push_back(s ? std::make_unique<FramedRecordReader>(s->file, kCellRecordBytes)
                           : nullptr);
    }
  }
  // The cell of `task` into `out`; false when its shard is missing.
  bool cell(const sweep::CellTask& task, sweep::CellResult& out) {
    const auto owner = static_cast<size_t>(shard_of(task.key, static_cast<int>(readers_.size())));
    FramedRecordReader* reader = readers_[owner].get();
    if (!reader) return false;
    const unsigned char* record = reader->next();
    if (!record) fail(owner, "ends before the cells its shard owns");
    if (!decode_cell(record, out)) fail(owner, "holds a record that is not a cell");
    if (!(out.key == task.key) || out.x_m != task.x_m || out.y_m != task.y_m)
      fail(owner, "holds a cell this sweep does not have: " + describe(out.key, out.x_m, out.y_m) +
                      " where the sweep has " + describe(task.key, task.x_m, task.y_m));
    return true;
  }
  void finish() {
    for (size_t k = 0; k < readers_.size(); ++k) {
      if (!readers_[k]) continue;
      if (readers_[k]->next()) fail(k, "holds more cells than its shard owns");
      if (!readers_[k]->checksum_matches())
        throw DamagedCopy(files_[k], readers_[k]->checksum_problem());
    }
  }

 private:
  // A record that is not what the sweep computes: a damaged copy when its
  // checksum says so (the merge then reads another copy or reports the shard
  // missing), else a file of another sweep.
  [[noreturn]] void fail(size_t k, const std::string& what) {
    if (!readers_[k]->checksum_matches())
      throw DamagedCopy(files_[k], readers_[k]->checksum_problem());
    throw InputError(files_[k].string(), what);
  }
  static std::string describe(const sweep::CellKey& k, double x_m, double y_m) {
    return "level " + std::to_string(k.level) + " cell (" + std::to_string(k.ix) + ", " +
           std::to_string(k.iy) + ") at (" + sweep::format_double(x_m) + ", " +
           sweep::format_double(y_m) + ")";
  }

  std::vector<fs::path> files_;
  std::vector<std::unique_ptr<FramedRecordReader>> readers_;
};

// Every shard's header must agree on what the estimator declared and did:
// a create() that failed in one shard only is nondeterminism too.
void check_headers(const std::vector<std::optional<ChosenShard>>& shards, int phase,
                   std::optional<nlohmann::json>& reference, SweepMerge& merge) {
  for (size_t k = 0; k < shards.size(); ++k) {
    if (!shards[k]) continue;
    nlohmann::json h = shards[k]->header;
    const nlohmann::json what = {{"capabilities", h["capabilities"]},
                                 {"estimator_name", h.value("estimator_name", "")},
                                 {"estimator_version", h.value("estimator_version", "")},
                                 {"times", h["times"]},
                                 {"trigger_level", h["trigger_level"]},
                                 {"create_failure", h["create_failure"]}};
    if (!reference) {
      reference = what;
    } else if (*reference != what) {
      merge.nondeterministic.push_back({phase,
                                        static_cast<int>(k),
                                        "the estimator declared or did otherwise than in another "
                                        "shard: " +
                                            what.dump(),
                                        {shards[k]->file}});
    }
  }
}

}  // namespace

std::vector<fs::path> find_run_dirs(const std::vector<fs::path>& inputs,
                                    const std::string& marker) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::path& in : inputs) {
    if (fs::exists(in / marker, ec)) {
      out.push_back(in);
      continue;
    }
    if (!fs::is_directory(in, ec)) throw InputError(in.string(), "no such folder");
    std::vector<fs::path> subs;
    for (const auto& e : fs::directory_iterator(in))
      if (e.is_directory() && fs::exists(e.path() / marker, ec)) subs.push_back(e.path());
    std::sort(subs.begin(), subs.end());
    out.insert(out.end(), subs.begin(), subs.end());
  }
  return out;
}

namespace {

SweepMerge merge_once(const std::vector<fs::path>& inputs, bool partial,
                      const std::map<fs::path, std::string>& found_damaged,
                      Clock::time_point start) {
  SweepMerge merge;
  merge.run_dirs = find_run_dirs(inputs, "run.json");
  if (merge.run_dirs.empty())
    throw InputError(inputs.empty() ? std::string("merge") : inputs.front().string(),
                     "holds no sharded sweep (no run.json here or in a subfolder)");
  merge.manifest = read_manifest(manifest_path(merge.run_dirs.front()));
  const SweepManifest& m = merge.manifest;
  for (const fs::path& dir : merge.run_dirs) {
    const SweepManifest other = read_manifest(manifest_path(dir));
    if (other.fingerprint != m.fingerprint || other.shards != m.shards)
      throw InputError(dir.string(), "holds another sweep (or shard count) than " +
                                         merge.run_dirs.front().string());
  }
  const auto area = sweep::sweep_area(m.scenario, m.options);
  sweep::SweepResult& r = merge.result;
  r.grid = sweep::SweepGrid::make(area[0], area[1], area[2], area[3], m.options.spacing_m,
                                  m.options.refine_levels);
  r.fingerprint = m.fingerprint;
  int last_phase = 0;
  for (const fs::path& dir : merge.run_dirs)
    last_phase = std::max(last_phase, latest_planned_phase(dir, r.grid.max_level));

  ShardCollector collector(merge.run_dirs, m, merge, found_damaged);
  std::optional<nlohmann::json> reference;
  std::vector<ResourceSummary> timing;
  sweep::LeafIndex leaves(r.grid);
  std::vector<sweep::CellTask> tasks;  // of the phase being read (phase > 0)
  for (int phase = 0; phase <= last_phase; ++phase) {
    merge.phase = phase;
    std::vector<std::optional<ChosenShard>> shards;
    for (int k = 0; k < m.shards; ++k) {
      shards.push_back(collector.choose(phase, k));
      if (!shards.back()) merge.missing.push_back(k);
    }
    if (!merge.missing.empty() && !partial) {
      merge.state = SweepMerge::State::kIncomplete;
      return merge;
    }
    check_headers(shards, phase, reference, merge);
    for (const auto& s : shards) {
      if (!s) continue;
      const fs::path res =
          s->file.parent_path() /
          resources_file(s->run_dir, phase, s->header["shard"].get<int>(), m.shards).filename();
      try {
        timing.push_back(summary_from_json(reports::read_json(res).at("resources")));
      } catch (const std::exception&) {
        // Timing lost with a task killed after its commit: the cells are whole.
      }
    }
    PhaseReader reader(shards);
    uint64_t records = 0;
    for (const auto& s : shards) records += s ? s->records : 0;
    r.cells.reserve(r.cells.size() + records);
    sweep::CellResult cell;
    auto take = [&](const sweep::CellTask& t) {
      if (reader.cell(t, cell)) {
        leaves.set(cell.key, static_cast<int64_t>(r.cells.size()));
        r.cells.push_back(cell);
      }
    };
    if (phase == 0) {
      const int64_t n = static_cast<int64_t>(r.grid.nx) * r.grid.ny;
      for (int64_t i = 0; i < n; ++i) take(sweep::base_task(r.grid, i));
    } else {
      for (const sweep::CellTask& t : tasks) take(t);
    }
    reader.finish();
    r.levels_run = phase + 1;
    if (!merge.missing.empty()) {  // --partial: what the shards there computed, nothing further
      merge.state = SweepMerge::State::kPartial;
      break;
    }
    if (phase == r.grid.max_level) {
      merge.state = SweepMerge::State::kComplete;
      break;
    }
    tasks = sweep::refine_tasks(r.grid, phase, r.cells, leaves);
    if (tasks.empty()) {
      merge.state = SweepMerge::State::kComplete;
      break;
    }
    if (phase == last_phase) {
      for (const fs::path& dir : merge.run_dirs) {
        ensure_directory(phase_dir(dir, phase + 1));
        write_task_plan(plan_file(dir, phase + 1), m.fingerprint, phase + 1, tasks);
      }
      merge.state = SweepMerge::State::kNextPhase;
      merge.next_tasks = tasks.size();
      return merge;
    }
  }
  r.complete = merge.state == SweepMerge::State::kComplete;
  r.computed_cells = r.cells.size();
  if (reference) {
    r.capabilities = (*reference)["capabilities"].get<std::string>();
    r.estimator_identity = {(*reference)["estimator_name"].get<std::string>(),
                            (*reference)["estimator_version"].get<std::string>()};
    r.times_description = (*reference)["times"].get<std::string>();
    r.trigger_level = (*reference)["trigger_level"].get<double>();
    const nlohmann::json& cf = (*reference)["create_failure"];
    if (!cf.is_null()) {
      sweep::CreateFailure f;
      f.verdict =
          sweep::parse_verdict(cf["verdict"].get<std::string>()).value_or(sweep::Verdict::kCrash);
      f.reason = cf["reason"].get<std::string>();
      r.create_failure = f;
    }
  }
  r.resources = combine_resources(timing, m.options.resources);
  merge.regions = sweep::find_regions(r.grid, r.cells);
  r.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  return merge;
}

}  // namespace

SweepMerge merge_sweep(const std::vector<fs::path>& inputs, bool partial) {
  const Clock::time_point start = Clock::now();
  // Each pass that finds a damaged copy leaves it out of the next; a pass
  // without one is the merge.
  std::map<fs::path, std::string> found_damaged;
  for (;;) {
    try {
      return merge_once(inputs, partial, found_damaged, start);
    } catch (const DamagedCopy& d) {
      found_damaged[d.file] = d.what();
    }
  }
}

namespace {

const char* state_name(SweepMerge::State s) {
  switch (s) {
    case SweepMerge::State::kNextPhase:
      return "next-phase";
    case SweepMerge::State::kComplete:
      return "complete";
    case SweepMerge::State::kIncomplete:
      return "incomplete";
    case SweepMerge::State::kPartial:
      return "partial";
  }
  return "?";
}

nlohmann::json issues_json(const std::vector<ShardIssue>& issues) {
  nlohmann::json out = nlohmann::json::array();
  for (const ShardIssue& i : issues) {
    nlohmann::json files = nlohmann::json::array();
    for (const fs::path& f : i.files) files.push_back(f.string());
    out.push_back({{"phase", i.phase}, {"shard", i.shard}, {"what", i.what}, {"files", files}});
  }
  return out;
}

}  // namespace

void write_merge_outputs(const fs::path& out, const SweepMerge& merge) {
  ensure_directory(out);
  const bool report =
      merge.state == SweepMerge::State::kComplete || merge.state == SweepMerge::State::kPartial;
  nlohmann::json dirs = nlohmann::json::array();
  for (const fs::path& d : merge.run_dirs) dirs.push_back(d.string());
  nlohmann::json status = {{"kind", "sweep"},
                           {"state", state_name(merge.state)},
                           {"phase", merge.phase},
                           {"shards", merge.manifest.shards},
                           {"missing_shards", merge.missing},
                           {"missing_array", array_list(merge.missing)},
                           {"identical_copies", merge.identical_copies},
                           {"nondeterministic", issues_json(merge.nondeterministic)},
                           {"damaged", issues_json(merge.damaged)},
                           {"run_dirs", dirs},
                           {"fingerprint", merge.manifest.fingerprint}};
  if (merge.state == SweepMerge::State::kNextPhase) {
    status["next_phase"] = merge.phase + 1;
    status["next_phase_tasks"] = merge.next_tasks;
  }
  if (report) {
    const sweep::SweepReportInputs in{merge.manifest.scenario, merge.manifest.options,
                                      merge.manifest.estimator, merge.result, merge.regions};
    sweep::write_sweep_report(out, in);
    if (merge.state == SweepMerge::State::kPartial) {
      // Marked where a reader of the results looks: summary.json.
      nlohmann::json summary = reports::read_json(out / "summary.json");
      summary["partial"] = {{"phase", merge.phase},
                            {"missing_shards", merge.missing},
                            {"missing_array", array_list(merge.missing)},
                            {"shards", merge.manifest.shards}};
      reports::write_json(out / "summary.json", summary);
    }
  }
  reports::write_json(out / "merge.json", status);
}

}  // namespace lblcheck::scale
