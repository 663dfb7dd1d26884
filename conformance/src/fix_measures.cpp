// The measures of one fix (fix_measures.h).
#include "lblcheck/conformance/fix_measures.h"
#include "core/nan.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace lblcheck::conformance {
namespace {}  // namespace

bool declined(const FixOutcome& f) {
  return f.kind == FixKind::kNoFix || f.kind == FixKind::kInvalidInput;
}

bool usable_fix(const FixOutcome& f) {
  return f.kind == FixKind::kOk && f.has_position();
}

bool identical(const FixOutcome& a, const FixOutcome& b) {
  if (a.kind != b.kind || a.pos_end_m.has_value() != b.pos_end_m.has_value() ||
      a.flags != b.flags) {
    return false;
  }
  if (!a.pos_end_m) return true;
  for (int i = 0; i < 3; ++i) {
    const double x = (*a.pos_end_m)[i], y = (*b.pos_end_m)[i];
    // Bit for bit, not by value.
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    if (std::memcmp(&x, &y, sizeof x) != 0 && !(std::isnan(x) && std::isnan(y))) {
      return false;
    }
  }
  return true;
}

bool same_fix(const FixOutcome& a, const FixOutcome& b, double tol_m) {
  if (a.kind != b.kind || a.pos_end_m.has_value() != b.pos_end_m.has_value()) return false;
  return !a.pos_end_m || (*a.pos_end_m - *b.pos_end_m).norm() <= tol_m;
}

double horizontal_error_m(const FixOutcome& f, const Vec3& truth_end_m) {
  if (!f.has_position()) {
    return kNaN;
  }
  return (*f.pos_end_m - truth_end_m).head<2>().norm();
}

double position_error_m(const FixOutcome& f, const Vec3& truth_end_m) {
  if (!f.has_position()) {
    return kNaN;
  }
  return (*f.pos_end_m - truth_end_m).norm();
}

int reply_count(const Ping& ping) {
  int n = 0;
  for (const double t : ping.twtt_s) {
    n += Ping::is_reply(t) ? 1 : 0;
  }
  return n;
}

}  // namespace lblcheck::conformance
