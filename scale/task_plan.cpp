#include "scale/task_plan.h"

#include <charconv>

#include "core/errors.h"
#include "scale/shard_sweep.h"

namespace lblcheck::scale {

void write_task_plan(const std::filesystem::path& path, const std::string& fingerprint, int phase,
                     const std::vector<sweep::CellTask>& tasks) {
  FramedWriter w(path, shard_header({{"kind", "sweep-plan"},
                                     {"fingerprint", fingerprint},
                                     {"phase", phase},
                                     {"tasks", tasks.size()}}));
  for (const sweep::CellTask& t : tasks)
    w.line(std::to_string(t.key.ix) + " " + std::to_string(t.key.iy));
  const CommitResult c = w.commit();
  if (c.outcome == CommitOutcome::kDiffers) {
    throw InputError(path.string(),
                     "a plan with other tasks is already there (kept the new one as " +
                         c.path.string() + "): the folder holds cells of other inputs");
  }
}

TaskPlanReader::TaskPlanReader(const std::filesystem::path& path, const std::string& fingerprint,
                               const sweep::SweepGrid& grid)
    : path_(path), grid_(grid) {
  const FramedInfo info = verify_framed_file(path);
  if (!info.valid) {
    std::error_code ec;
    throw InputError(path.string(), std::filesystem::exists(path, ec)
                                        ? info.why
                                        : "no plan for this phase yet: merge the phase before it "
                                          "first (lblcheck merge -o OUT DIR)");
  }
  const nlohmann::json h = parse_header(info.header, path);
  if (h.value("kind", "") != "sweep-plan" || h.value("fingerprint", "") != fingerprint)
    throw InputError(path.string(), "is the plan of another sweep");
  phase_ = h.at("phase").get<int>();
  tasks_ = info.records;
  reader_.emplace(path);
}

std::optional<sweep::CellTask> TaskPlanReader::next() {
  const auto line = reader_->next();
  if (!line) return std::nullopt;
  const size_t sp = line->find(' ');
  sweep::CellKey k{phase_, 0, 0};
  const char* b = line->data();
  const char* e = b + line->size();
  if (sp == std::string::npos || std::from_chars(b, b + sp, k.ix).ec != std::errc() ||
      std::from_chars(b + sp + 1, e, k.iy).ec != std::errc() || !grid_.contains(k)) {
    throw InputError(path_.string(), "damaged task '" + *line + "'");
  }
  return sweep::CellTask{k, grid_.x_centre(k), grid_.y_centre(k)};
}

}  // namespace lblcheck::scale
