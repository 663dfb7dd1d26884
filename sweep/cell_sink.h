// Where a sweep's finished cells go, in task order: the resume log of a
// whole sweep (cells.partial) or the committed file of one shard.
#pragma once

#include "sweep/cell_result.h"

namespace lblcheck::sweep {

class CellSink {
 public:
  virtual ~CellSink() = default;
  virtual void append(const CellResult& cell) = 0;  // buffered
  virtual void flush() = 0;                         // to the OS
};

}  // namespace lblcheck::sweep
