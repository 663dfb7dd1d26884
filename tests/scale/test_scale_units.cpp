// The exactly-once pieces: framed files (commit, duplicate, torn, damaged),
// shard assignment and the sbatch --array lists merge prints.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "core/errors.h"
#include "scale/framed_file.h"
#include "scale/shard_spec.h"
#include "tests/scale/scale_test_files.h"

namespace {

namespace fs = std::filesystem;
using namespace lblcheck::scale;

fs::path scratch(const std::string& name) {
  return lblcheck::test_support::scale_scratch("scale_units_" + name);
}

CommitResult write_framed(const fs::path& path, const std::vector<std::string>& lines) {
  FramedWriter w(path, "# header");
  for (const auto& l : lines) w.line(l);
  return w.commit();
}

TEST(FramedFile, CommitsOnceAndAcceptsAnIdenticalCopyOnce) {
  const fs::path dir = scratch("commit");
  const fs::path f = dir / "a.cells";
  EXPECT_EQ(write_framed(f, {"1 2", "3 4"}).outcome, CommitOutcome::kCommitted);
  const FramedInfo info = verify_framed_file(f);
  ASSERT_TRUE(info.valid) << info.why;
  EXPECT_EQ(info.records, 2u);
  EXPECT_EQ(info.header, "# header");
  EXPECT_EQ(write_framed(f, {"1 2", "3 4"}).outcome, CommitOutcome::kIdentical);
  const CommitResult other = write_framed(f, {"1 2", "3 5"});
  EXPECT_EQ(other.outcome, CommitOutcome::kDiffers);
  EXPECT_NE(other.path, f);
  EXPECT_TRUE(verify_framed_file(other.path).valid);
  // The first copy stays in place, untouched.
  FramedReader r(f);
  EXPECT_EQ(r.next().value(), "1 2");
  EXPECT_EQ(r.next().value(), "3 4");
  EXPECT_FALSE(r.next().has_value());
  // No temporary files are left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(FramedFile, AShardWithoutRecordsIsCommittedToo) {
  const fs::path dir = scratch("empty");
  write_framed(dir / "e.cells", {});
  const FramedInfo info = verify_framed_file(dir / "e.cells");
  ASSERT_TRUE(info.valid) << info.why;
  EXPECT_EQ(info.records, 0u);
  EXPECT_EQ(info.header, "# header");
}

TEST(FramedFile, AnUncommittedWriterLeavesNothing) {
  const fs::path dir = scratch("abandon");
  {
    FramedWriter w(dir / "b.cells", "# header");
    w.line("x");
    w.flush();
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(FramedFile, TornAndDamagedFilesAreNotCommitted) {
  const fs::path dir = scratch("torn");
  const fs::path f = dir / "c.cells";
  write_framed(f, {"1 2", "3 4"});
  std::string text;
  {
    std::ifstream in(f);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // A killed task: the trailer never written.
  std::ofstream(dir / "torn.cells") << text.substr(0, text.find("# end"));
  EXPECT_FALSE(verify_framed_file(dir / "torn.cells").valid);
  // A flipped digit in a record: the checksum no longer matches.
  std::string damaged = text;
  damaged[damaged.find("3 4")] = '7';
  std::ofstream(dir / "damaged.cells") << damaged;
  const FramedInfo d = verify_framed_file(dir / "damaged.cells");
  EXPECT_FALSE(d.valid);
  EXPECT_NE(d.why.find("damaged"), std::string::npos) << d.why;
  // No file at all.
  EXPECT_FALSE(verify_framed_file(dir / "missing.cells").valid);
}

TEST(ShardSpec, ParsesKOfNAndRefusesWhatIsNot) {
  const ShardId s = parse_shard("2/7", "--shard");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 7);
  for (const char* bad : {"7/7", "-1/3", "3", "a/b", "1/0", "1/3x"})
    EXPECT_THROW(parse_shard(bad, "--shard"), lblcheck::InputError) << bad;
}

TEST(ShardSpec, EveryCellHasOneOwnerAndTheSharesAreEven) {
  for (int n : {1, 3, 7}) {
    std::vector<int> counts(n, 0);
    for (int64_t ix = 0; ix < 100; ++ix)
      for (int64_t iy = 0; iy < 100; ++iy) {
        const int k = shard_of({0, ix, iy}, n);
        ASSERT_GE(k, 0);
        ASSERT_LT(k, n);
        ++counts[k];
        EXPECT_EQ(shard_of({0, ix, iy}, n), k);  // a function of the cell alone
      }
    for (int c : counts) EXPECT_NEAR(c, 10000.0 / n, 5 * std::sqrt(10000.0 / n)) << n;
  }
  // Levels are assigned independently: the children of one leaf spread out.
  std::set<int> owners;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) owners.insert(shard_of({1, 30 + a, 60 + b}, 7));
  EXPECT_GE(owners.size(), 3u);
}

TEST(ShardSpec, ArrayListsAreSbatchSyntax) {
  EXPECT_EQ(array_list({2, 5, 6}), "2,5-6");
  EXPECT_EQ(array_list({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(array_list({4}), "4");
  EXPECT_EQ(array_list({1, 3, 5, 6, 7, 9}), "1,3,5-7,9");
  EXPECT_EQ(array_list({}), "");
}

}  // namespace
