#include "estimators/builtin_registry.h"

#include <algorithm>
#include <array>

#include "estimators/internal/builtin_tables.h"

namespace lblcheck {
namespace {

struct BuiltinEntry {
  std::string_view name;
  const lblcheck_estimator_api* (*table)();
};

constexpr std::array<BuiltinEntry, 2> kBuiltins{{
    {"paper-like", &estimators::paper_like_estimator_api},
    {"reference", &estimators::reference_estimator_api},
}};

}  // namespace

const lblcheck_estimator_api* find_builtin(std::string_view name) {
  for (const BuiltinEntry& entry : kBuiltins)
    if (entry.name == name) return entry.table();
  return nullptr;
}

std::vector<std::string> builtin_names() {
  std::vector<std::string> names;
  for (const BuiltinEntry& entry : kBuiltins) names.emplace_back(entry.name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace lblcheck
