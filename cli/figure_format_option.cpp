#include "cli/figure_format_option.h"

#include "reports/plot.h"

namespace lblcheck::cli {

void add_svg_flag(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_option_no_throw("--svg") == nullptr) {
      sub->add_flag_callback(
          "--svg", [] { reports::set_svg_beside_png(true); },
          "also write every figure as SVG beside its PNG (FILE.svg; for papers)");
    }
    add_svg_flag(*sub);
  }
}

}  // namespace lblcheck::cli
