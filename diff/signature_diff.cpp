#include "diff/signature_diff.h"

#include <algorithm>
#include <map>

namespace lblcheck::diff {
namespace {

std::map<std::string, const FuzzFailure*> by_signature(const FuzzFolder& f) {
  std::map<std::string, const FuzzFailure*> out;
  for (const FuzzFailure& x : f.failures) out.emplace(x.signature, &x);
  return out;
}

}  // namespace

int FuzzDiff::count(const std::string& status) const {
  return static_cast<int>(
      std::count_if(changes.begin(), changes.end(),
                    [&](const SignatureChange& c) { return c.status == status; }));
}

FuzzDiff diff_fuzz(const FuzzFolder& before, const FuzzFolder& after) {
  const auto b = by_signature(before), a = by_signature(after);
  FuzzDiff out;
  for (const char* status : {"new", "still"}) {
    for (const auto& [sig, failure] : a) {
      const bool known = b.count(sig) > 0;
      if (known == (std::string(status) == "still")) out.changes.push_back({status, *failure});
    }
  }
  for (const auto& [sig, failure] : b)
    if (a.count(sig) == 0) out.changes.push_back({"gone", *failure});
  return out;
}

}  // namespace lblcheck::diff
