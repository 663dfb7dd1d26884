#include "scale/shard_sweep.h"

#include <unistd.h>

#include <chrono>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/option_problem.h"
#include "reports/json_io.h"
#include "scale/resource_merge.h"
#include "scale/run_layout.h"
#include "scale/shard_record.h"
#include "scale/task_plan.h"
#include "sweep/cell_engine.h"

namespace lblcheck::scale {

namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kHeaderPrefix = "# lblcheck ";
// Tasks held at once: enough to keep every worker busy between the
// threads' start-ups, small enough to bound a shard's memory.
constexpr size_t kChunkTasks = 65536;

class ShardSink : public sweep::CellSink {
 public:
  explicit ShardSink(FramedWriter& w) : w_(w) {}
  void append(const sweep::CellResult& cell) override {
    encode_cell(cell, record_);
    w_.record(record_.data(), record_.size());
  }
  void flush() override { w_.flush(); }

 private:
  FramedWriter& w_;
  CellRecord record_{};
};

// A copy committed by an lblcheck of another format would differ from this
// one in every byte: refused before the work, not reported as
// nondeterminism after it.
void refuse_other_format(const std::filesystem::path& committed) {
  std::error_code ec;
  if (!std::filesystem::exists(committed, ec)) return;
  const FramedInfo frame = read_frame(committed);
  if (!frame.valid) return;
  require_cell_format(parse_header(frame.header, committed), committed);
}

}  // namespace

std::string shard_header(const nlohmann::json& meta) {
  return kHeaderPrefix + meta.dump();
}

nlohmann::json parse_header(const std::string& line, const std::filesystem::path& file) {
  const std::string prefix = kHeaderPrefix;
  if (line.rfind(prefix, 0) != 0) throw InputError(file.string(), "not an lblcheck shard file");
  try {
    return nlohmann::json::parse(line.substr(prefix.size()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), std::string("damaged header: ") + e.what());
  }
}

int latest_planned_phase(const std::filesystem::path& run, int max_level) {
  int latest = 0;
  std::error_code ec;
  for (int p = 1; p <= max_level; ++p)
    if (std::filesystem::exists(plan_file(run, p), ec)) latest = p;
  return latest;
}

ShardSweepResult run_sweep_shard(const SweepManifest& manifest,
                                 const sweep::ClientFactory& make_client, const ShardId& shard,
                                 std::optional<int> phase, const std::filesystem::path& run_dir,
                                 const sweep::SweepControl& control) {
  const Clock::time_point start = Clock::now();
  const sweep::SweepOptions& options = manifest.options;
  require_no_problem(options.validate());
  const auto area = sweep::sweep_area(manifest.scenario, options);
  const sweep::SweepGrid grid = sweep::SweepGrid::make(area[0], area[1], area[2], area[3],
                                                       options.spacing_m, options.refine_levels);
  commit_manifest(run_dir, manifest);
  ShardSweepResult result;
  result.phase = phase ? *phase : latest_planned_phase(run_dir, grid.max_level);
  if (result.phase < 0 || result.phase > grid.max_level) {
    throw InputError::option("phase", "must be 0.." + std::to_string(grid.max_level) +
                                          " (the base grid, then one phase per refinement level)");
  }
  const std::filesystem::path file = shard_file(run_dir, result.phase, shard.index, shard.count);
  refuse_other_format(file);
  std::optional<TaskPlanReader> plan;
  if (result.phase > 0) plan.emplace(plan_file(run_dir, result.phase), manifest.fingerprint, grid);

  sweep::CellEngine engine(manifest.scenario, options, make_client, control);
  result.create_failure = engine.create_failure();
  nlohmann::json create_failure = nullptr;
  if (engine.create_failure())
    create_failure = {{"verdict", to_string(engine.create_failure()->verdict)},
                      {"reason", engine.create_failure()->reason}};
  ensure_directory(phase_dir(run_dir, result.phase));
  // Only what determines the cells goes into the file, so two copies of a
  // shard agree byte for byte unless a cell does.
  nlohmann::json header = {{"kind", "sweep-shard"},
                           {"fingerprint", manifest.fingerprint},
                           {"phase", result.phase},
                           {"shard", shard.index},
                           {"shards", shard.count},
                           {"capabilities", engine.capabilities()},
                           {"estimator_name", engine.estimator_identity().name},
                           {"estimator_version", engine.estimator_identity().version},
                           {"times", engine.times_description()},
                           {"trigger_level", engine.trigger_level()},
                           {"create_failure", create_failure}};
  header.update(cell_format_json());
  FramedWriter writer(file, shard_header(header));
  ShardSink sink(writer);

  const int64_t base_count = static_cast<int64_t>(grid.nx) * grid.ny;
  int64_t next_base = 0;
  auto next_chunk = [&](std::vector<sweep::CellTask>& chunk) {
    chunk.clear();
    while (chunk.size() < kChunkTasks) {
      sweep::CellTask t;
      if (plan) {
        const auto task = plan->next();
        if (!task) break;
        t = *task;
      } else {
        if (next_base >= base_count) break;
        t = sweep::base_task(grid, next_base++);
      }
      if (shard_of(t.key, shard.count) == shard.index) chunk.push_back(t);
    }
    return !chunk.empty();
  };
  std::vector<sweep::CellTask> chunk;
  std::vector<sweep::CellResult> out;
  bool complete = true;
  while (next_chunk(chunk)) {
    engine.set_base_done(result.cells);
    sweep::SweepProgress progress;
    progress.level = result.phase;
    progress.level_total = chunk.size();
    out.clear();
    if (!engine.run(chunk, 0, out, &sink, progress, start)) {
      complete = false;
      break;
    }
    result.cells += out.size();
  }
  result.resources = engine.resources(options.resources);
  result.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  if (!complete) return result;  // the writer removes its temporary file
  result.commit = writer.commit();
  result.complete = true;
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  nlohmann::json timing = summary_to_json(result.resources);
  reports::write_json(resources_file(run_dir, result.phase, shard.index, shard.count),
                      {{"resources", timing}, {"host", host}, {"elapsed_s", result.elapsed_s}});
  return result;
}

}  // namespace lblcheck::scale
