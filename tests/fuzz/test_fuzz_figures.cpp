// The fuzz report's figures as data: a stem per property run at its failing
// cases, a circle at its distinct signatures; the signatures found against
// cases run as a staircase ending at the run's case count.
#include <gtest/gtest.h>

#include "fuzz/fuzz_figures.h"

namespace lblcheck::fuzz {
namespace {

FailureRecord failure(Property p, uint64_t case_index, bool from_corpus = false) {
  FailureRecord f;
  f.property = p;
  f.case_index = case_index;
  f.from_corpus = from_corpus;
  return f;
}

TEST(FuzzFigures, FailuresPerPropertyHaveAStemAndASignatureCountEach) {
  FuzzOptions o;
  o.properties = {Property::kExact, Property::kNoise, Property::kPrior};
  FuzzReport r;
  r.stats[Property::kExact].failed = 42;
  r.stats[Property::kPrior].failed = 7;
  r.failures = {failure(Property::kExact, 5), failure(Property::kExact, 90),
                failure(Property::kPrior, 30)};
  const reports::LinePlot plot = failures_per_property_plot(o, r);
  ASSERT_EQ(plot.series.size(), 3u);
  const reports::Series& tops = plot.series[1];
  const reports::Series& distinct = plot.series[2];
  ASSERT_EQ(tops.x.size(), 3u);
  EXPECT_EQ(tops.x[0], static_cast<int>(Property::kExact));
  EXPECT_EQ(tops.y, (std::vector<double>{42, 0, 7}));
  EXPECT_EQ(distinct.y, (std::vector<double>{2, 0, 1}));
  EXPECT_EQ(plot.y_min, 0.0);
}

TEST(FuzzFigures, SignaturesOverCasesClimbAtEachNewFindAndLeaveTheCorpusOut) {
  FuzzReport r;
  r.cases = 1000;
  r.failures = {failure(Property::kPrior, 300), failure(Property::kExact, 20),
                failure(Property::kNoise, 0, /*from_corpus=*/true)};
  const reports::LinePlot plot = signatures_over_cases_plot(r);
  ASSERT_EQ(plot.series.size(), 1u);
  const reports::Series& s = plot.series[0];
  EXPECT_EQ(s.x, (std::vector<double>{0, 20, 20, 300, 300, 1000}));
  EXPECT_EQ(s.y, (std::vector<double>{0, 0, 1, 1, 2, 2}));
}

}  // namespace
}  // namespace lblcheck::fuzz
