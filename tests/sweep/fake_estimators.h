// In-test estimators with defects planted exactly where a test wants them:
// a correct solver (the oracle itself) that refuses, crashes or errs inside
// a disc. They let the engine tests control the ground truth precisely.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "oracle/multilateration.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep::testing {

struct PlantedDisc {
  double cx_m = 50, cy_m = 50, radius_m = 0;  // radius 0: no defect
  FixKind inside = FixKind::kNoFix;           // kOk: a wrong fix, offset by 1 m east
};

class DiscDefectEstimator final : public EstimatorClient {
 public:
  explicit DiscDefectEstimator(PlantedDisc disc) : disc_(disc) {}
  void configure(const LblConfig& config) override { config_ = config; }
  void reset() override {}
  FixOutcome fix(const Ping& ping) override {
    const OracleFix o = solve_fix(config_, ping);
    FixOutcome out;
    if (!o.usable) {
      out.kind = FixKind::kNoFix;
      return out;
    }
    out.kind = FixKind::kOk;
    out.pos_end_m = o.pos_end_m;
    if (std::hypot(o.pos_end_m.x() - disc_.cx_m, o.pos_end_m.y() - disc_.cy_m) < disc_.radius_m) {
      if (disc_.inside == FixKind::kOk) {
        out.pos_end_m->x() += 1.0;
      } else {
        out.kind = disc_.inside;
        out.pos_end_m.reset();
      }
    }
    return out;
  }
  std::string describe() const override { return "test:disc-defect"; }

 private:
  PlantedDisc disc_;
  LblConfig config_;
};

inline auto disc_factory(PlantedDisc disc) {
  return [disc] { return std::make_unique<DiscDefectEstimator>(disc); };
}

}  // namespace lblcheck::sweep::testing
