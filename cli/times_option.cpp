#include "cli/times_option.h"

namespace lblcheck::cli {

std::string arrivals_times_help() {
  return "arr:FILE.arr (Bellhop's ASCII arrivals through lblcheck's synthesis and trigger; "
         "arr:B1=F1.arr,B2=F2.arr,... one file per beacon, arr:DIR the files "
         "DIR/lblcheck_<BEACON>.arr; docs/bellhop.md)";
}

CLI::Option* add_times_option(CLI::App& command, std::string& times) {
  return command
      .add_option("--times", times,
                  "reply times: exact | image | grt | table:FILE | " + arrivals_times_help())
      ->capture_default_str();
}

}  // namespace lblcheck::cli
