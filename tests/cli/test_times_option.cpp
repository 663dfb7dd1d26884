// --times registered once: every reply-time source in its help, arr: among
// them, and the default shown.
#include <gtest/gtest.h>

#include <string>

#include "cli/times_option.h"

namespace lblcheck::cli {
namespace {

TEST(TimesOption, HelpListsEverySourceAndArrivalsForms) {
  CLI::App app{"test"};
  std::string times = "exact";
  add_times_option(app, times);
  const std::string help = app.help();
  for (const char* kind : {"exact", "image", "grt", "table:FILE", "arr:FILE.arr", "arr:B1=F1.arr",
                           "arr:DIR", "TEXT=exact"})
    EXPECT_NE(help.find(kind), std::string::npos) << kind << "\n" << help;
  app.parse("--times arr:bellhop/lblcheck_B1.arr", false);
  EXPECT_EQ(times, "arr:bellhop/lblcheck_B1.arr");
}

}  // namespace
}  // namespace lblcheck::cli
