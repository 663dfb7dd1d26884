#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = test_support::fresh_scratch_dir("core_" + name);
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicFile, WritesContentAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("write");
  write_file_atomic(dir / "a.txt", "hello\n");
  EXPECT_EQ(slurp(dir / "a.txt"), "hello\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, UncommittedStreamLeavesTargetUntouched) {
  const fs::path dir = fresh_dir("uncommitted");
  write_file_atomic(dir / "b.txt", "old");
  {
    AtomicOfstream out(dir / "b.txt");
    out.stream() << "new, half-written";
  }  // destroyed without commit: an interrupted writer
  EXPECT_EQ(slurp(dir / "b.txt"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, MissingFolderIsAnInputErrorNamingThePath) {
  const fs::path target = fresh_dir("missing") / "no" / "such" / "c.txt";
  try {
    write_file_atomic(target, "x");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, EnsureDirectoryCreatesParents) {
  const fs::path dir = fresh_dir("ensure") / "x" / "y";
  ensure_directory(dir);
  EXPECT_TRUE(fs::is_directory(dir));
}

}  // namespace
}  // namespace lblcheck
