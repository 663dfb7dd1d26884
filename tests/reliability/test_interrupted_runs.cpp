// Interrupted runs: a disk that fills while cells.partial streams ends the
// sweep with exit 2 and a message (never std::terminate), and --resume then
// finishes it; a figure that does not fit is an error, not a truncated PNG;
// an output folder removed mid-run is detected; a run killed while writing
// leaves a temporary file the next run removes; Ctrl-C ends a run whose
// estimator hangs within a second, and a second Ctrl-C ends it at once; an
// empty cells.partial is a fresh start.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "lblcheck_test_plugins.h"
#include "tests/reliability/fault_log.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/text_file.h"

namespace lblcheck::reliability {
namespace {

namespace fs = std::filesystem;
using test_support::run_cli;
using test_support::RunResult;

using test_support::contains;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A small tmpfs (root only: skipped otherwise), unmounted at the end.
class SmallDisk {
 public:
  SmallDisk(const std::string& name, const std::string& size) {
    dir_ = test_support::fresh_scratch_dir(name);
    fs::create_directories(dir_);
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const fs::path& dir() const { return dir_; }
  // Leaves about `free_bytes` free.
  void fill_leaving(uintmax_t free_bytes) {
    const fs::space_info space = fs::space(dir_);
    const uintmax_t fill = space.available > free_bytes ? space.available - free_bytes : 0;
    std::ofstream(dir_ / "filler", std::ios::binary) << std::string(fill, 'x');
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

const std::string kSweep = "sweep --estimator builtin:reference --spacing-m 2 --refine-levels 0";

TEST(InterruptedRuns, ADiskFullWhileCellsStreamIsAnErrorThenResumeFinishes) {
  tried(Fault::kInterruption);
  SmallDisk disk("full_disk", "8m");
  if (!disk.mounted()) GTEST_SKIP() << "needs root to mount a small tmpfs";
  disk.fill_leaving(24 * 1024);
  const fs::path out = disk.dir() / "out";
  const RunResult full = run_cli(kSweep + " -o " + out.string(), true);
  EXPECT_EQ(full.exit_code, 2) << full.output;
  EXPECT_TRUE(contains(full.output, "No space left on device")) << full.output;
  EXPECT_TRUE(contains(full.output, "--resume")) << full.output;
  // Space again: the sweep resumes from the cells that reached the disk.
  fs::remove(disk.dir() / "filler");
  const RunResult resumed = run_cli(kSweep + " --resume -o " + out.string(), true);
  EXPECT_NE(resumed.exit_code, 2) << resumed.output;
  EXPECT_TRUE(fs::exists(out / "cells.csv")) << resumed.output;
}

TEST(InterruptedRuns, AFigureThatDoesNotFitIsAnErrorAndNoTruncatedPng) {
  tried(Fault::kInterruption);
  // Sizes of a mission's outputs, measured on a roomy disk first.
  const fs::path roomy = test_support::fresh_scratch_dir("roomy_mission");
  const std::string mission = "mission --estimator builtin:reference --max-duration-s 30 -o ";
  ASSERT_EQ(run_cli(mission + roomy.string()).exit_code, 0);
  const uintmax_t text_bytes =
      fs::file_size(roomy / "pings.csv") + fs::file_size(roomy / "summary.json");
  const uintmax_t png_bytes = fs::file_size(roomy / "trajectory.png");
  SmallDisk disk("png_disk", "2m");
  if (!disk.mounted()) GTEST_SKIP() << "needs root to mount a small tmpfs";
  disk.fill_leaving(text_bytes + 3 * 4096 + png_bytes / 2);
  const RunResult r = run_cli(mission + (disk.dir() / "out").string(), true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "trajectory.png")) << r.output;
  EXPECT_FALSE(fs::exists(disk.dir() / "out" / "trajectory.png")) << "no truncated figure";
}

TEST(InterruptedRuns, AnOutputFolderRemovedMidRunIsDetected) {
  tried(Fault::kInterruption);
  const fs::path dir = test_support::fresh_scratch_dir("removed_out");
  const fs::path out = dir / "out";
  fs::create_directories(dir);
  const pid_t pid =
      test_support::spawn_cli({"sweep", "--estimator", test_plugins::kSlowFix, "--spacing-m", "5",
                               "--refine-levels", "0", "-o", out.string()},
                              (dir / "log.txt").string());
  ASSERT_GT(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(out / "cells.partial") && seconds_since(t0) < 30) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  fs::remove_all(out);
  const int code = test_support::wait_cli(pid);
  const std::string log = read_text(dir / "log.txt");
  EXPECT_EQ(code, 2) << log;
  EXPECT_TRUE(contains(log, "removed")) << log;
}

TEST(InterruptedRuns, AStaleTemporaryFromAKilledRunIsRemoved) {
  tried(Fault::kInterruption);
  const fs::path out = test_support::fresh_scratch_dir("stale_tmp");
  fs::create_directories(out);
  // pid 4194305 is above Linux's largest pid: no process has it.
  const fs::path stale = out / ".cells.csv.tmp.4194305";
  std::ofstream(stale) << "half a table";
  const RunResult r = run_cli(
      "sweep --estimator builtin:reference --spacing-m 25 --refine-levels 0 -o " + out.string(),
      true);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(out / "cells.csv"));
}

TEST(InterruptedRuns, AnEmptyPartialIsAFreshStart) {
  tried(Fault::kFile);
  const fs::path out = test_support::fresh_scratch_dir("empty_partial");
  fs::create_directories(out);
  std::ofstream(out / "cells.partial").flush();
  const RunResult r =
      run_cli("sweep --estimator builtin:reference --spacing-m 25 --refine-levels 0 --resume -o " +
                  out.string(),
              true);
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Starts a sweep whose estimator hangs in reset() (a 60 s fix deadline),
// waits until the estimator is hung, and sends `signals` SIGINTs.
int interrupt_hung_sweep(const std::string& name, int signals, double* elapsed_s) {
  const fs::path dir = test_support::fresh_scratch_dir(name);
  fs::create_directories(dir);
  const pid_t pid = test_support::spawn_cli(
      {"sweep", "--estimator", test_plugins::kHangInReset, "--fix-timeout-s", "60", "--spacing-m",
       "25", "--refine-levels", "0", "-o", (dir / "out").string()},
      (dir / "log.txt").string());
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < signals; ++i) {
    kill(pid, SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  *elapsed_s = seconds_since(t0);
  return status;
}

TEST(InterruptedRuns, CtrlCEndsARunWhoseEstimatorHangsAndASecondEndsItAtOnce) {
  tried(Fault::kInterruption, 2);
  double once_s = 0.0;
  const int once = interrupt_hung_sweep("sigint_once", 1, &once_s);
  EXPECT_TRUE(WIFEXITED(once)) << "a first Ctrl-C ends the run cleanly";
  EXPECT_LT(once_s, 10.0) << "not the 60 s fix deadline";
  double twice_s = 0.0;
  const int twice = interrupt_hung_sweep("sigint_twice", 2, &twice_s);
  EXPECT_TRUE(WIFEXITED(twice) || (WIFSIGNALED(twice) && WTERMSIG(twice) == SIGINT));
  EXPECT_LT(twice_s, 10.0);
}

}  // namespace
}  // namespace lblcheck::reliability
