#include "replies/model_comparison.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "acoustics/grt_model.h"
#include "acoustics/grt_parallel.h"
#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "core/errors.h"

namespace lblcheck {

SignalDifference signal_difference(const Arrivals& model, const Arrivals& reference,
                                   const ToneBurst& tone) {
  SignalDifference out;
  if (model.empty() && reference.empty()) return out;
  double t0 = INFINITY, t1 = -INFINITY;
  for (const Arrivals* list : {&model, &reference})
    for (const Arrival& a : *list) {
      t0 = std::min(t0, a.time_s);
      t1 = std::max(t1, a.time_s + tone.duration_s);
    }
  const SampledSignal m = sample_signal(model, tone, t0, t1);
  const SampledSignal r = sample_signal(reference, tone, t0, t1);
  const size_t n = std::min(m.voltage.size(), r.voltage.size());
  double sum = 0.0, sum2 = 0.0, ref2 = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double d = m.voltage[i] - r.voltage[i];
    sum += d;
    sum2 += d * d;
    ref2 += r.voltage[i] * r.voltage[i];
  }
  const double mean = sum / n;
  out.std = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  out.rms_reference = std::sqrt(ref2 / n);
  out.samples = n;
  return out;
}

std::vector<ModelStdRow> compare_models(const ModelComparisonSetup& setup) {
  constexpr const char* kWhere = "compare-models";
  if (!setup.water.sound_speed.is_constant())
    throw InputError(kWhere, "sound_speed",
                     "the image method, the reference here, needs a constant sound speed");
  require_usable_tone(setup.tone, kWhere);
  if (setup.beacons.empty()) throw InputError(kWhere, "beacons", "no beacons to compare from");
  if (setup.receivers_end_m.empty())
    throw InputError(kWhere, "receiver_grid", "no receivers to compare at");
  // One traced fan per beacon, reused for every receiver.
  std::vector<std::unique_ptr<GrtModel>> models;
  for (const Beacon& b : setup.beacons) {
    double range = 1.0;
    for (const Vec3& r : setup.receivers_end_m)
      range = std::max(range, std::hypot(r.x() - b.pos_end_m.x(), r.y() - b.pos_end_m.y()));
    models.push_back(std::make_unique<GrtModel>(setup.water, b.pos_end_m, range, setup.grt));
  }
  const size_t n_b = setup.beacons.size();
  std::vector<ModelStdRow> rows(setup.receivers_end_m.size() * n_b);
  parallel_for(rows.size(), setup.threads, [&](size_t i) {
    const size_t rx = i / n_b, b = i % n_b;
    const Vec3& receiver = setup.receivers_end_m[rx];
    const Vec3& source = setup.beacons[b].pos_end_m;
    const Arrivals image = image_arrivals(setup.water, source, receiver, setup.grt.max_bounces);
    const Arrivals grt = models[b]->arrivals(receiver);
    const SignalDifference d = signal_difference(grt, image, setup.tone);
    ModelStdRow& row = rows[i];
    row.receiver = static_cast<int>(rx) + 1;
    row.beacon = static_cast<int>(b) + 1;
    row.x_m = receiver.x();
    row.y_m = receiver.y();
    row.range_m = (receiver - source).norm();
    row.std = d.std;
    row.std_rel = d.std_rel();
  });
  return rows;
}

}  // namespace lblcheck
