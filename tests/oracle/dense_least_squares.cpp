// Dense grid + Levenberg-Marquardt polish (see dense_least_squares.h).
#include "tests/oracle/dense_least_squares.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace lblcheck::dense_ls {
namespace {

// The ping reduced to replying beacons about their centroid.
struct Reduced {
  int dims = 3;
  Vec3 origin_m = Vec3::Zero();
  std::vector<Vec3> beacons_m;
  std::vector<double> ranges_m;
  double depth_m = 0.0;  // centred
};

Reduced reduce(const LblConfig& config, const Ping& ping) {
  Reduced out;
  out.dims = ping.depth_m ? 2 : 3;
  for (size_t i = 0; i < config.beacons.size(); ++i) {
    if (std::isnan(ping.twtt_s[i])) continue;
    out.beacons_m.push_back(config.beacons[i].pos_end_m);
    out.ranges_m.push_back(0.5 * (ping.twtt_s[i] - config.turnaround_s) * config.sound_speed_mps);
  }
  for (const Vec3& b : out.beacons_m) out.origin_m += b / double(out.beacons_m.size());
  for (Vec3& b : out.beacons_m) b -= out.origin_m;
  if (ping.depth_m) out.depth_m = *ping.depth_m - out.origin_m.z();
  return out;
}

Vec3 at_depth(const Reduced& r, Vec3 p) {
  if (r.dims == 2) p.z() = r.depth_m;
  return p;
}

double cost(const Reduced& r, const Vec3& p) {
  double sum = 0.0;
  for (size_t i = 0; i < r.beacons_m.size(); ++i) {
    const double e = (p - r.beacons_m[i]).norm() - r.ranges_m[i];
    sum += e * e;
  }
  return sum;
}

// Levenberg-Marquardt on the solved coordinates, with a cost-decrease test.
Vec3 polish(const Reduced& r, Vec3 p) {
  const int d = r.dims;
  const size_t n = r.beacons_m.size();
  double lambda = 1e-3, c = cost(r, p);
  for (int it = 0; it < 500; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jte = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < n; ++i) {
      const Vec3 diff = p - r.beacons_m[i];
      const double dist = diff.norm();
      if (!(dist > 0.0)) continue;
      Eigen::Vector3d g = diff / dist;
      if (d == 2) g.z() = 0.0;
      jtj += g * g.transpose();
      jte += g * (dist - r.ranges_m[i]);
    }
    if (d == 2) jtj(2, 2) = 1.0;
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::Matrix3d a = jtj;
      a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-12);
      const Eigen::Vector3d step = -a.ldlt().solve(jte);
      const Vec3 q = at_depth(r, p + step);
      const double cq = cost(r, q);
      if (cq < c) {
        const double gain = c - cq;
        p = q;
        improved = true;
        lambda = std::max(lambda / 3.0, 1e-12);
        if (gain <= 1e-15 * c || step.norm() < 1e-12) return p;
        c = cq;
      } else {
        lambda *= 4.0;
      }
    }
    if (!improved) return p;
  }
  return p;
}

}  // namespace

double cost_m2(const LblConfig& config, const Ping& ping, const Vec3& pos_end_m) {
  const Reduced r = reduce(config, ping);
  return cost(r, at_depth(r, pos_end_m - r.origin_m));
}

DenseMinimum dense_minimum(const LblConfig& config, const Ping& ping, const Vec3& bound_pos_end_m,
                           int cells_per_axis) {
  const Reduced r = reduce(config, ping);
  const int d = r.dims;
  const double reach_m = std::sqrt(cost(r, at_depth(r, bound_pos_end_m - r.origin_m)));
  Vec3 lo = Vec3::Constant(-1e300), hi = Vec3::Constant(1e300);
  for (size_t i = 0; i < r.beacons_m.size(); ++i) {
    double radius = r.ranges_m[i] + reach_m;
    if (d == 2) {
      const double dz = r.depth_m - r.beacons_m[i].z();
      radius = std::sqrt(std::max(0.0, radius * radius - dz * dz));
    }
    lo = lo.cwiseMax(r.beacons_m[i] - Vec3::Constant(radius));
    hi = hi.cwiseMin(r.beacons_m[i] + Vec3::Constant(radius));
  }
  // A hair wider: the bound is tight at a minimiser on its edge.
  const Vec3 pad = 1e-6 * (hi - lo) + Vec3::Constant(1e-6);
  lo -= pad;
  hi += pad;
  const int m = cells_per_axis + 1;  // points per axis
  const int mz = d == 2 ? 1 : m;
  const auto point = [&](int ix, int iy, int iz) {
    Vec3 p(lo.x() + (hi.x() - lo.x()) * ix / cells_per_axis,
           lo.y() + (hi.y() - lo.y()) * iy / cells_per_axis,
           lo.z() + (hi.z() - lo.z()) * iz / cells_per_axis);
    return at_depth(r, p);
  };
  std::vector<double> grid(size_t(m) * m * mz);
  const auto idx = [&](int ix, int iy, int iz) { return (size_t(iz) * m + iy) * m + ix; };
  for (int iz = 0; iz < mz; ++iz)
    for (int iy = 0; iy < m; ++iy)
      for (int ix = 0; ix < m; ++ix) grid[idx(ix, iy, iz)] = cost(r, point(ix, iy, iz));
  // Seeds: grid points no costlier than any neighbour.
  std::vector<std::pair<double, Vec3>> seeds;
  for (int iz = 0; iz < mz; ++iz)
    for (int iy = 0; iy < m; ++iy)
      for (int ix = 0; ix < m; ++ix) {
        const double c = grid[idx(ix, iy, iz)];
        bool local = true;
        for (int dz = (d == 3 ? -1 : 0); dz <= (d == 3 ? 1 : 0) && local; ++dz)
          for (int dy = -1; dy <= 1 && local; ++dy)
            for (int dx = -1; dx <= 1 && local; ++dx) {
              const int jx = ix + dx, jy = iy + dy, jz = iz + dz;
              if (jx < 0 || jy < 0 || jz < 0 || jx >= m || jy >= m || jz >= mz) continue;
              if (grid[idx(jx, jy, jz)] < c) local = false;
            }
        if (local) seeds.push_back({c, point(ix, iy, iz)});
      }
  std::sort(seeds.begin(), seeds.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  if (seeds.size() > 24) seeds.resize(24);
  DenseMinimum best;
  best.cost_m2 = 1e300;
  for (const auto& [c, p] : seeds) {
    const Vec3 q = polish(r, p);
    const double cq = cost(r, q);
    ++best.seeds_polished;
    if (cq < best.cost_m2) {
      best.cost_m2 = cq;
      best.pos_end_m = q + r.origin_m;
    }
  }
  return best;
}

}  // namespace lblcheck::dense_ls
