// End-to-end, the shard files as the merge meets them: a copy damaged after
// its commit (its checksum, checked as the cells are read, disagrees) is
// left out and another copy merged, or the shard is reported missing; a
// shard of text records from an earlier lblcheck is refused by the merge and
// by a shard that would commit beside it, naming the file and what to do.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/json_io.h"
#include "scale/framed_file.h"
#include "scale/run_layout.h"
#include "scale/shard_record.h"
#include "scale/shard_sweep.h"
#include "tests/scale/scale_test_files.h"
#include "tests/support/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using lblcheck::test_support::run_cli;
using lblcheck::test_support::RunResult;
namespace scale = lblcheck::scale;
using lblcheck::test_support::file_bytes;

fs::path scratch(const std::string& name) {
  return lblcheck::test_support::scale_scratch("scale_files_" + name);
}

const std::string kArgs = "--spacing-m 10 --refine-levels 0 --estimator builtin:reference";

void run_shard(int k, int n, const fs::path& run) {
  const RunResult r = run_cli("sweep " + kArgs + " --shard " + std::to_string(k) + "/" +
                                  std::to_string(n) + " -o " + run.string(),
                              true);
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

// Flips one bit of record `record`, byte `byte` of a committed shard file:
// the frame stays whole, only the checksum can tell.
void flip(const fs::path& file, uint64_t record, size_t byte) {
  std::string bytes = file_bytes(file);
  const size_t at = bytes.find('\n') + 1 + record * scale::kCellRecordBytes + byte;
  ASSERT_LT(at, bytes.size());
  bytes[at] = static_cast<char>(bytes[at] ^ 0x04);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

nlohmann::json merge_status(const fs::path& out) {
  return lblcheck::reports::read_json(out / "merge.json");
}

TEST(ShardFiles, ADamagedCopyIsLeftOutAndAnIntactCopyMerged) {
  const fs::path dir = scratch("damaged_copy");
  const fs::path run = dir / "run", again = dir / "again", out = dir / "out";
  for (int k : {0, 1}) run_shard(k, 2, run);
  run_shard(1, 2, again);  // the same shard, computed again elsewhere
  // A bit of an error value (byte 48: err_m) of the copy read first.
  const fs::path damaged = scale::shard_file(run, 0, 1, 2);
  flip(damaged, 7, 48);
  const RunResult m =
      run_cli("merge -o " + out.string() + " " + run.string() + " " + again.string(), true);
  EXPECT_EQ(m.exit_code, 0) << m.output;
  const nlohmann::json status = merge_status(out);
  EXPECT_EQ(status["state"], "complete");
  ASSERT_EQ(status["damaged"].size(), 1u) << status.dump(1);
  EXPECT_EQ(status["damaged"][0]["files"][0], damaged.string());
  EXPECT_NE(status["damaged"][0]["what"].get<std::string>().find("does not match its bytes"),
            std::string::npos);
  // Not nondeterminism: the differing bytes were damage, not another result.
  EXPECT_TRUE(status["nondeterministic"].empty()) << status.dump(1);
  EXPECT_NE(m.output.find("not a committed shard (ignored)"), std::string::npos) << m.output;
  ASSERT_EQ(run_cli("sweep " + kArgs + " -o " + (dir / "single").string()).exit_code, 0);
  EXPECT_TRUE(file_bytes(dir / "single/cells.csv") == file_bytes(out / "cells.csv"));
}

TEST(ShardFiles, ADamagedSecondCopyIsDamageNotNondeterminism) {
  const fs::path dir = scratch("damaged_second");
  const fs::path run = dir / "run", again = dir / "again", out = dir / "out";
  for (int k : {0, 1}) run_shard(k, 2, run);
  run_shard(1, 2, again);
  // The copy compared with the one merged, not the one merged.
  const fs::path damaged = scale::shard_file(again, 0, 1, 2);
  flip(damaged, 11, 60);
  const RunResult m =
      run_cli("merge -o " + out.string() + " " + run.string() + " " + again.string(), true);
  EXPECT_EQ(m.exit_code, 0) << m.output;
  EXPECT_EQ(m.output.find("NONDETERMINISM"), std::string::npos) << m.output;
  const nlohmann::json status = merge_status(out);
  EXPECT_EQ(status["state"], "complete");
  EXPECT_TRUE(status["nondeterministic"].empty()) << status.dump(1);
  ASSERT_EQ(status["damaged"].size(), 1u) << status.dump(1);
  EXPECT_EQ(status["damaged"][0]["files"][0], damaged.string());
}

TEST(ShardFiles, ADamagedOnlyCopyIsAMissingShard) {
  const fs::path dir = scratch("damaged_only");
  const fs::path run = dir / "run", out = dir / "out";
  for (int k : {0, 1, 2}) run_shard(k, 3, run);
  // A bit of a cell's column (byte 0: ix): the record is not the cell the
  // sweep has there, and the checksum says why.
  flip(scale::shard_file(run, 0, 2, 3), 3, 0);
  const RunResult m = run_cli("merge -o " + out.string() + " " + run.string(), true);
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find("--array=2"), std::string::npos) << m.output;
  const nlohmann::json status = merge_status(out);
  EXPECT_EQ(status["state"], "incomplete");
  EXPECT_EQ(status["missing_array"], "2");
  ASSERT_EQ(status["damaged"].size(), 1u);
  EXPECT_NE(status["damaged"][0]["what"].get<std::string>().find("damaged"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "cells.csv"));
  // --partial merges the two intact shards.
  const RunResult p = run_cli("merge --partial -o " + out.string() + " " + run.string(), true);
  EXPECT_EQ(p.exit_code, 1) << p.output;
  EXPECT_EQ(merge_status(out)["state"], "partial");
}

// Rewrites a committed shard as an earlier lblcheck wrote it: the same
// header without the format entries, then one text line per cell.
void rewrite_as_text(const fs::path& file) {
  std::string text_header;
  std::vector<std::string> lines;
  {
    scale::FramedRecordReader r(file, scale::kCellRecordBytes);
    nlohmann::json h = scale::parse_header(r.header(), file);
    h.erase("format");
    h.erase("record_bytes");
    text_header = scale::shard_header(h);
    lblcheck::sweep::CellResult c;
    while (const unsigned char* rec = r.next()) {
      ASSERT_TRUE(scale::decode_cell(rec, c));
      lines.push_back(lblcheck::sweep::format_cell_record(c));
    }
    ASSERT_TRUE(r.checksum_matches());
  }
  fs::remove(file);
  scale::FramedWriter w(file, text_header);
  for (const std::string& l : lines) w.line(l);
  ASSERT_EQ(w.commit().outcome, scale::CommitOutcome::kCommitted);
  ASSERT_TRUE(scale::verify_framed_file(file).valid);
}

TEST(ShardFiles, AShardOfTextRecordsIsRefusedSayingWhatToDo) {
  const fs::path dir = scratch("text_format");
  const fs::path run = dir / "run", out = dir / "out";
  for (int k : {0, 1}) run_shard(k, 2, run);
  const fs::path old = scale::shard_file(run, 0, 1, 2);
  rewrite_as_text(old);
  const RunResult m = run_cli("merge -o " + out.string() + " " + run.string(), true);
  EXPECT_EQ(m.exit_code, 2) << m.output;
  EXPECT_NE(m.output.find(old.string()), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("text records (format 1"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("delete " + scale::phase_dir(run, 0).string()), std::string::npos)
      << m.output;
  // The shard run again beside it stops before computing: its copy would
  // differ in every byte and read as nondeterminism.
  const RunResult again = run_cli("sweep " + kArgs + " --shard 1/2 -o " + run.string(), true);
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("text records (format 1"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("NONDETERMINISM"), std::string::npos) << again.output;
  // Done as the message says, the run merges.
  fs::remove_all(scale::phase_dir(run, 0));
  for (int k : {0, 1}) run_shard(k, 2, run);
  EXPECT_EQ(run_cli("merge -o " + out.string() + " " + run.string()).exit_code, 0);
}

}  // namespace
