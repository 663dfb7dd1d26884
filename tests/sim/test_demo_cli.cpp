// `lblcheck demo` end to end: exit 1 for paper-like's defect, one index.html
// that names the ESTIMATOR_DEFECT region containing (50, 50), and the
// sub-reports it links.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

TEST(DemoCli, PaperLikeDemoFindsTheCentralDefectAndLinksEveryReport) {
  const fs::path d = fs::temp_directory_path() / "lblcheck_test_demo";
  fs::remove_all(d);
  const std::string cmd = std::string(LBLCHECK_CLI) + " demo -o " + d.string() + " > /dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 1);
  std::ifstream in(d / "index.html");
  const std::string html(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(html.find("ESTIMATOR_DEFECT region R"), std::string::npos);
  EXPECT_NE(html.find("containing the centre (50, 50)"), std::string::npos);
  EXPECT_NE(html.find("sweep/index.html"), std::string::npos);
  EXPECT_NE(html.find("mission-exact/pings.csv"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "sweep" / "regions.json"));
  EXPECT_TRUE(fs::exists(d / "mission-exact" / "trajectory.png"));
  for (const char* level : {"0.005", "0.01", "0.013"}) {
    EXPECT_TRUE(fs::exists(d / ("mission-table-" + std::string(level)) / "summary.json")) << level;
  }
}

}  // namespace
