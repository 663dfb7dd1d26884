#include "acoustics/internal/grt_general.h"

#include <algorithm>
#include <cmath>

#include "acoustics/grt_parallel.h"
#include "acoustics/internal/grt_geometry.h"
#include "acoustics/internal/ray_tube.h"
#include "acoustics/ray_fan.h"
#include "acoustics/ray_trace.h"

namespace lblcheck {

GeneralGrtResult grt_contributions_general(const Waveguide& water, const Vec3& source_end_m,
                                           const std::vector<Vec3>& receivers_end_m,
                                           const GrtOptions& options, int threads) {
  constexpr const char* kWhere = "grt (general path)";
  options.require_valid(kWhere);
  const LayeredWater layered = make_layered_water(water);
  require_in_water(layered, source_end_m, kWhere, "source_end_m");
  double max_range_m = 1.0;
  for (const Vec3& r : receivers_end_m)
    max_range_m =
        std::max(max_range_m, std::hypot(r.x() - source_end_m.x(), r.y() - source_end_m.y()));
  std::vector<ReceiverView> views;
  for (const Vec3& r : receivers_end_m)
    views.push_back(
        view_receiver(layered, source_end_m, r, max_range_m, options.max_bounces, kWhere));

  const RayFan fan = make_fan(options.fan, options.spacing_rad());
  RayLimits limits;
  limits.max_reflections = options.max_bounces + 1;  // as GrtModel
  limits.min_amplitude_fraction = options.min_amplitude_fraction;
  limits.max_range_m =
      trace_range_m(max_range_m, layered.depth_m, options.max_bounces, options.q_max_rad());
  const double q_max = options.q_max_rad();
  const double omega0 = options.solid_angle_per_ray_sr();

  // One work item per (row, azimuth) ray; each keeps its own contributions.
  std::vector<std::pair<int, int>> rays;
  for (int k = 0; k < static_cast<int>(fan.rows.size()); ++k)
    for (int m = 0; m < fan.rows[static_cast<size_t>(k)].azimuth_count; ++m) rays.push_back({k, m});
  // Per ray: its contributions (receiver, image slot, arrival) and the
  // weights it adds to each (receiver, image) circle of reach.
  struct Hit {
    size_t rx, image;
    Arrival a;
  };
  struct RayResult {
    std::vector<Hit> hits;
    std::vector<std::pair<size_t, double>> weights;  // (rx * n_images + image, W dOmega/Omega0)
  };
  const size_t n_images = 2 * static_cast<size_t>(options.max_bounces) + 1;
  std::vector<RayResult> found(rays.size());
  parallel_for(rays.size(), threads, [&](size_t i) {
    const FanRow& row = fan.rows[static_cast<size_t>(rays[i].first)];
    const double azimuth = rays[i].second * row.azimuth_step_rad;
    // Traced anew for every azimuth: nothing here assumes the medium is the
    // same in every direction.
    const RayPath ray = trace_ray(layered, source_end_m.z(), row.declination_rad, limits);
    for (size_t rx = 0; rx < views.size(); ++rx) {
      const ReceiverView& v = views[rx];
      const double dphi = azimuth - v.azimuth_rad;
      const double along = v.range_m * std::cos(dphi), side = v.range_m * std::sin(dphi);
      for (size_t j = 0; j < v.images.size(); ++j) {
        const ReceiverImage& im = v.images[j];
        const RayApproach ca = closest_approach(ray, along, im.z_unf_m);
        if (!ca.found) continue;
        const double miss = std::hypot(ca.miss_m, side);
        const double q = std::atan2(miss, ca.s_m);
        if (q > q_max) continue;
        const double w = options.weight(q);
        if (w < options.min_weight) continue;
        const double cell = row.cell_solid_angle_sr / omega0;
        found[i].weights.push_back({rx * n_images + j, w * cell});
        const RayNode* in_copy = node_in_copy(ray, ca.segment, im.copy, layered.depth_m);
        if (in_copy == nullptr || in_copy->bounces() > options.max_bounces) continue;
        // Every ray carries its own ray tube, taken at its closest point and
        // carried to the receiver on the wavefront's curvatures (exact for
        // the spherical wavefronts of isovelocity water, as in GrtModel).
        const RayTube tube = ray_tube_at_range(ray, ca.rho_m);
        Arrival a;
        a.time_s = ca.t_s + wavefront_delay_s(ca.s_m, ca.c_mps, tube.mu_in_plane, ca.miss_m,
                                              tube.mu_across, side, a.path_m);
        const double spreading = tube.valid ? tube.amplitude * ca.s_m / a.path_m : 1.0 / a.path_m;
        a.amplitude = in_copy->amplitude * w * cell * spreading;
        a.surface_bounces = in_copy->surface_bounces;
        a.bottom_bounces = in_copy->bottom_bounces;
        found[i].hits.push_back({rx, j, a});
      }
    }
  });
  GeneralGrtResult out;
  out.rays_traced = rays.size();
  out.contributions.resize(views.size());
  // Summed in ray order: the same totals whatever the thread count.
  std::vector<double> weight_sum(views.size() * n_images, 0.0);
  for (const RayResult& r : found)
    for (const auto& [slot, w] : r.weights) weight_sum[slot] += w;
  for (const RayResult& r : found) {
    for (const Hit& h : r.hits) {
      Arrival a = h.a;
      // Normalised per receiver image: without an eigen-ray, the circle of
      // reach of an image is the set of rays whose own miss puts them in it.
      const double sum = weight_sum[h.rx * n_images + h.image];
      if (options.normalize_weights && sum > 0.0) a.amplitude /= sum;
      out.contributions[h.rx].push_back(a);
    }
  }
  for (auto& list : out.contributions)
    std::stable_sort(list.begin(), list.end(),
                     [](const Arrival& a, const Arrival& b) { return a.time_s < b.time_s; });
  return out;
}

}  // namespace lblcheck
