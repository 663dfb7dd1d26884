// plan.tasks: the tasks of a refinement phase (every leaf split by the
// previous level's merge, in the order a whole sweep computes them), one
// "ix iy" line per task at the phase's level, framed and checksummed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scale/framed_file.h"
#include "sweep/refinement.h"

namespace lblcheck::scale {

// Commits the plan of `phase`; a plan already there must be the same
// (InputError otherwise: the run folder was computed with other inputs).
void write_task_plan(const std::filesystem::path& path, const std::string& fingerprint, int phase,
                     const std::vector<sweep::CellTask>& tasks);

class TaskPlanReader {
 public:
  // Verifies the checksum and the fingerprint; throws InputError naming the file.
  TaskPlanReader(const std::filesystem::path& path, const std::string& fingerprint,
                 const sweep::SweepGrid& grid);
  std::optional<sweep::CellTask> next();
  int phase() const { return phase_; }
  uint64_t tasks() const { return tasks_; }

 private:
  std::filesystem::path path_;
  sweep::SweepGrid grid_;
  int phase_ = 0;
  uint64_t tasks_ = 0;
  std::optional<FramedReader> reader_;
};

}  // namespace lblcheck::scale
