// The genome: seeded generation is deterministic, text round-trips, and
// shrinking moves towards the nominal paper geometry (not a range's edge).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "lblcheck/conformance/cases.h"
#include "lblcheck/conformance/genome.h"

using namespace lblcheck::conformance;

TEST(FuzzGenome, SameSeedSameGenomeDifferentSeedDifferent) {
  EXPECT_EQ(random_genome(42), random_genome(42));
  EXPECT_NE(random_genome(42), random_genome(43));
}

RC_GTEST_PROP(FuzzGenome, GenesStayInRangeAndTextRoundTrips, (uint64_t seed)) {
  const Genome g = random_genome(seed);
  RC_ASSERT(g.size() == static_cast<size_t>(kGeneCount));
  for (int i = 0; i < kGeneCount; ++i) {
    RC_ASSERT(g[i] >= gene_spec(i).lo);
    RC_ASSERT(g[i] <= gene_spec(i).hi);
  }
  Genome back;
  RC_ASSERT(genome_from_text(genome_to_text(g), &back));
  RC_ASSERT(back == g);
}

RC_GTEST_PROP(FuzzGenome, ShrinkCandidatesMoveOneGeneTowardsNominal, (uint64_t seed)) {
  const Genome g = random_genome(seed);
  const auto candidates = shrink_candidates(g);
  if (g != nominal_genome()) RC_ASSERT(candidates.front() == nominal_genome());
  for (const Genome& c : candidates) {
    if (c == nominal_genome()) continue;
    int changed = 0;
    for (int i = 0; i < kGeneCount; ++i) {
      if (c[i] == g[i]) continue;
      ++changed;
      RC_ASSERT(std::fabs(c[i] - gene_spec(i).nominal) < std::fabs(g[i] - gene_spec(i).nominal));
    }
    RC_ASSERT(changed == 1);
  }
}

TEST(FuzzGenome, NominalGenomeIsThePaperSquare) {
  EXPECT_TRUE(shrink_candidates(nominal_genome()).empty());
  const Case c = build_case(nominal_genome());
  ASSERT_EQ(c.config.beacons.size(), 4u);
  EXPECT_DOUBLE_EQ(c.config.beacons[2].pos_end_m.x(), 100.0);
  EXPECT_DOUBLE_EQ(c.config.beacons[2].pos_end_m.z(), 10.0);
  EXPECT_DOUBLE_EQ(c.config.sound_speed_mps, 1535.0);
  EXPECT_NEAR(c.truth_end_m.x(), 50.0, 1e-12);  // u = v = 0.5: the centre
}

TEST(FuzzGenome, MalformedTextIsRejected) {
  Genome g;
  EXPECT_FALSE(genome_from_text("", &g));
  EXPECT_FALSE(genome_from_text("1,2,x", &g));
  std::string text = genome_to_text(nominal_genome());
  EXPECT_TRUE(genome_from_text(text, &g));
  EXPECT_FALSE(genome_from_text(text + ",1", &g));
  EXPECT_FALSE(genome_from_text("nan" + text.substr(1), &g));
}
