#include "replies/reply_source_factory.h"

#include <cmath>
#include <filesystem>

#include "core/errors.h"
#include "replies/internal/analytic_reply_sources.h"
#include "replies/internal/arrivals_reply_source.h"
#include "replies/internal/grt_reply_source.h"
#include "replies/internal/reply_table_source.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

void require_trigger_level(double level) {
  if (!std::isfinite(level) || level <= 0.0) {
    throw InputError::option("trigger", "trigger level must be a finite number > 0 (volts), got " +
                                            std::to_string(level));
  }
}

}  // namespace

std::unique_ptr<ReplySource> make_reply_source(const std::string& kind_spec,
                                               const Scenario& scenario, double trigger_level) {
  if (kind_spec == "exact") return make_exact_reply_source(scenario);
  if (kind_spec == "image") {
    require_trigger_level(trigger_level);
    if (!scenario.water.sound_speed.is_constant()) {
      throw InputError::option("times",
                               "image times need a constant sound speed (the image method is "
                               "isovelocity); use grt for a depth-dependent profile");
    }
    return make_image_reply_source(scenario, trigger_level);
  }
  if (kind_spec == "grt") {
    require_trigger_level(trigger_level);
    return make_grt_reply_source(scenario, trigger_level);
  }
  if (kind_spec.rfind("table:", 0) == 0) {
    if (kind_spec.size() == 6) throw InputError::option("times", "table: needs a file, table:FILE");
    return make_table_reply_source(std::filesystem::path(kind_spec.substr(6)), scenario);
  }
  if (kind_spec.rfind("arr:", 0) == 0) {
    require_trigger_level(trigger_level);
    return make_arrivals_reply_source(kind_spec.substr(4), scenario, trigger_level);
  }
  throw InputError::option("times", "unknown reply-time source '" + kind_spec +
                                        "' (expected exact, image, grt, table:FILE or arr:FILE)");
}

}  // namespace lblcheck
