// Two fuzz runs (or merged campaigns) compared by failure signature: the
// signatures only AFTER found (new), only BEFORE found (gone) and both.
#pragma once

#include <string>
#include <vector>

#include "diff/report_folder.h"

namespace lblcheck::diff {

struct SignatureChange {
  std::string status;   // "new" | "gone" | "still"
  FuzzFailure failure;  // AFTER's (BEFORE's when gone)
};

struct FuzzDiff {
  std::vector<SignatureChange> changes;  // new, then still, then gone; each by signature
  int count(const std::string& status) const;
  bool anything_new() const { return count("new") > 0; }
};

FuzzDiff diff_fuzz(const FuzzFolder& before, const FuzzFolder& after);

}  // namespace lblcheck::diff
