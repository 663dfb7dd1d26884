// cells.partial: the sweep's results streamed to disk in task order as they
// complete (appended and flushed), so an interrupted sweep resumes without
// recomputing or losing a cell. The first line names the sweep's fingerprint;
// a torn last line (a kill mid-write) is dropped and recomputed.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/cell_result.h"
#include "sweep/cell_sink.h"

namespace lblcheck::sweep {

class PartialLog : public CellSink {
 public:
  // resume = false: starts a new log (truncating any old one). resume = true:
  // loads the records of an existing log written for the same fingerprint
  // (InputError when it was written for another sweep) and appends after them.
  PartialLog(std::filesystem::path path, const std::string& fingerprint, bool resume);
  ~PartialLog() override;
  PartialLog(const PartialLog&) = delete;
  PartialLog& operator=(const PartialLog&) = delete;

  const std::vector<CellResult>& loaded() const { return loaded_; }
  void append(const CellResult& cell) override;  // buffered
  void flush() override;                         // to the OS; throws InputError on a write error

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  uint64_t device_ = 0, inode_ = 0;  // of the file opened: a removed folder is detected
  std::string buffer_;
  std::vector<CellResult> loaded_;
};

}  // namespace lblcheck::sweep
