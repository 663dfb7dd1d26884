// Property cases per second, in-process against builtin:reference (goal:
// >= 50,000/s). One iteration = one generated genome checked against
// one property, exactly as `lblcheck fuzz` does it (generation, case
// construction, configure, fix, judgement); items/s is cases/s.
#include <benchmark/benchmark.h>

#include "fuzz/fuzz_runner.h"
#include "lblcheck/conformance/properties.h"

namespace {

using namespace lblcheck;
using namespace lblcheck::fuzz;

void BM_PropertyCases(benchmark::State& state) {
  const auto client = open_estimator("builtin:reference", {});
  const std::vector<Property> props = {Property::kExact, Property::kReplyCount, Property::kBadInput,
                                       Property::kDeterminism};
  const std::vector<Property> chosen =
      state.range(0) == 0 ? props : std::vector<Property>{static_cast<Property>(state.range(0))};
  uint64_t i = 0;
  int64_t failed = 0;
  for (auto _ : state) {
    const Property p = chosen[i % chosen.size()];
    const PropertyResult r = check_property(p, *client, random_genome(case_seed(1, i)), {});
    failed += r.status == CaseStatus::kFail;
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(i));
  state.counters["failed"] = static_cast<double>(failed);
}
// 0: properties 1, 4, 6, 7 round-robin; N: property N alone.
BENCHMARK(BM_PropertyCases)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(5)->Arg(6)->Arg(7)->Arg(8);

}  // namespace

BENCHMARK_MAIN();
