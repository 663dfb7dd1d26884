#include "exact_eigenrays.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace lblcheck::test {
namespace {

struct Layer {
  double top, bottom, c_top, g;
  double c(double z) const { return c_top + g * (z - top); }
};

// The profile split at the receiver depth, so that every crossing of it is
// a layer boundary.
std::vector<Layer> layers_of(const ExactWater& w, double receiver_z_m) {
  std::vector<double> z = w.z_m, c = w.c_mps;
  if (z.size() == 1) {
    z = {0.0, w.depth_m};
    c = {c[0], c[0]};
  }
  std::vector<Layer> out;
  for (size_t i = 1; i < z.size(); ++i) {
    const double g = (c[i] - c[i - 1]) / (z[i] - z[i - 1]);
    const double top = std::max(0.0, z[i - 1]), bottom = std::min(w.depth_m, z[i]);
    if (!(bottom > top)) continue;
    const double c_top = c[i - 1] + g * (top - z[i - 1]);
    if (receiver_z_m > top && receiver_z_m < bottom) {
      out.push_back({top, receiver_z_m, c_top, g});
      out.push_back({receiver_z_m, bottom, c_top + g * (receiver_z_m - top), g});
    } else {
      out.push_back({top, bottom, c_top, g});
    }
  }
  return out;
}

using Branch = std::tuple<int, int, int, int>;  // surface, bottom, turns, direction

struct Crossing {
  double range_m, time_s, sin_t;
};

class Shooter {
 public:
  Shooter(const ExactWater& w, double zs, double zr, double max_range_m, int max_bounces)
      : w_(w),
        layers_(layers_of(w, zr)),
        zs_(zs),
        zr_(zr),
        max_range_(max_range_m),
        max_bounces_(max_bounces) {}

  double c_at(double z) const {
    for (const Layer& l : layers_)
      if (z <= l.bottom) return l.c(z);
    return layers_.back().c(z);
  }

  // Every crossing of the receiver depth before max_range, by branch.
  std::map<Branch, Crossing> shoot(double theta0) const {
    std::map<Branch, Crossing> out;
    const double p = std::cos(theta0) / c_at(zs_);
    int dir = theta0 > 0.0 ? 1 : -1;
    double z = zs_, rho = 0.0, t = 0.0;
    int surface = 0, bottom = 0, turns = 0;
    // The layer the ray is in: below z when heading down, above when up.
    const auto layer_index = [&](double depth, int d) {
      for (size_t i = 0; i < layers_.size(); ++i) {
        const Layer& l = layers_[i];
        if (d > 0 ? (depth >= l.top && depth < l.bottom) : (depth > l.top && depth <= l.bottom))
          return static_cast<int>(i);
      }
      return -1;
    };
    for (int step = 0; step < 100000 && rho <= max_range_; ++step) {
      if (z <= 0.0 && dir < 0) {
        if (surface + bottom == max_bounces_) break;
        ++surface;
        dir = 1;
      } else if (z >= w_.depth_m && dir > 0) {
        if (surface + bottom == max_bounces_) break;
        ++bottom;
        dir = -1;
      }
      const int li = layer_index(z, dir);
      if (li < 0) break;
      const Layer& l = layers_[static_cast<size_t>(li)];
      const double c_a = l.c(z);
      const double z_far = dir > 0 ? l.bottom : l.top;
      const double c_far = l.c(z_far);
      const double s_a = dir * std::sqrt(std::max(0.0, 1.0 - p * p * c_a * c_a));
      if (p * c_far >= 1.0) {
        // Turns inside the layer where c = 1/p and comes back to z.
        const double a = std::abs(s_a);
        rho += 2.0 * a / (p * std::abs(l.g));
        t += 2.0 * std::atanh(a) / std::abs(l.g);
        dir = -dir;
        ++turns;
      } else {
        const double s_b = dir * std::sqrt(1.0 - p * p * c_far * c_far);
        if (l.g == 0.0) {
          const double dz = std::abs(z_far - z);
          rho += dz * p * c_a / std::abs(s_a);
          t += dz / (c_a * std::abs(s_a));
        } else {
          rho += (s_a - s_b) / (p * l.g);
          t += (std::atanh(s_a) - std::atanh(s_b)) / l.g;
        }
        z = z_far;
        if (z == zr_ && rho <= max_range_)
          out[{surface, bottom, turns, dir}] = Crossing{rho, t, s_b};
        continue;
      }
      if (z == zr_ && rho <= max_range_)
        out[{surface, bottom, turns, dir}] = Crossing{rho, t, dir * std::abs(s_a)};
    }
    return out;
  }

  // Whether the speed is constant on both sides of depth z.
  bool level_ray_stays(double z) const {
    for (const Layer& l : layers_)
      if (z >= l.top && z <= l.bottom && l.g != 0.0) return false;
    return true;
  }

  double reflection(const Branch& b) const {
    return std::pow(w_.surface_reflection, std::get<0>(b)) *
           std::pow(w_.bottom_reflection, std::get<1>(b));
  }

 private:
  const ExactWater& w_;
  std::vector<Layer> layers_;
  double zs_, zr_, max_range_;
  int max_bounces_;
};

}  // namespace

std::vector<std::vector<ExactEigenRay>> exact_eigen_rays(const ExactWater& water, double source_z_m,
                                                         double receiver_z_m,
                                                         const std::vector<double>& ranges_m,
                                                         int max_bounces) {
  // Crossings are kept well beyond the last range, so that a branch is seen on
  // both sides of every range it reaches.
  const double max_range = *std::max_element(ranges_m.begin(), ranges_m.end()) * 2.0 + 10.0;
  const Shooter shooter(water, source_z_m, receiver_z_m, max_range, max_bounces);
  // Launch angles evenly spaced in asinh(tan(theta0)): dense near the
  // vertical, where many-bounce eigen-rays to short ranges leave.
  constexpr int kScan = 8000;
  const double tau_max = std::asinh(4000.0);
  std::vector<double> thetas(kScan + 1);
  std::vector<std::map<Branch, Crossing>> scan(kScan + 1);
  for (int i = 0; i <= kScan; ++i) {
    thetas[static_cast<size_t>(i)] = std::atan(std::sinh(-tau_max + 2.0 * tau_max * i / kScan));
    scan[static_cast<size_t>(i)] = shooter.shoot(thetas[static_cast<size_t>(i)]);
  }
  const double c_s = shooter.c_at(source_z_m), c_r = shooter.c_at(receiver_z_m);
  std::vector<std::vector<ExactEigenRay>> out(ranges_m.size());
  const auto range_on = [&](double theta, const Branch& b, double& range) {
    const auto found = shooter.shoot(theta);
    const auto it = found.find(b);
    if (it == found.end()) return false;
    range = it->second.range_m;
    return true;
  };
  // Where a branch exists on one side of a scan interval only, it ends inside
  // it (its ray grazes a boundary, or a layer stops turning it): its last ray
  // there, found once by bisection, closes the interval (range can change
  // fast near such an end).
  struct End {
    double theta;
    Crossing at;
  };
  std::vector<std::map<Branch, End>> ends(kScan);
  for (int i = 0; i < kScan; ++i) {
    for (const bool from_a : {true, false}) {
      const auto& here = scan[static_cast<size_t>(from_a ? i : i + 1)];
      const auto& there = scan[static_cast<size_t>(from_a ? i + 1 : i)];
      for (const auto& [branch, unused] : here) {
        if (there.count(branch) != 0) continue;
        double in = thetas[static_cast<size_t>(from_a ? i : i + 1)];
        double out_of = thetas[static_cast<size_t>(from_a ? i + 1 : i)];
        for (int k = 0; k < 200 && std::abs(out_of - in) > 1e-16; ++k) {
          const double mid = 0.5 * (in + out_of);
          double range = 0.0;
          (range_on(mid, branch, range) ? in : out_of) = mid;
        }
        ends[static_cast<size_t>(i)][branch] = End{in, shooter.shoot(in).at(branch)};
      }
    }
  }
  for (size_t j = 0; j < ranges_m.size(); ++j) {
    const double r = ranges_m[j];
    const auto solve = [&](const Branch& branch, double lo, double fa, double hi, double fb) {
      if (!((fa <= 0.0 && fb > 0.0) || (fa > 0.0 && fb <= 0.0))) return;
      const bool lo_below = fa <= 0.0;
      for (int it2 = 0; it2 < 200 && std::abs(hi - lo) > 1e-16; ++it2) {
        const double mid = 0.5 * (lo + hi);
        double range = 0.0;
        if (!range_on(mid, branch, range)) return;
        ((range - r <= 0.0) == lo_below ? lo : hi) = mid;
      }
      const double theta = 0.5 * (lo + hi);
      double r0 = 0.0;
      if (!range_on(theta, branch, r0)) return;
      const Crossing at = shooter.shoot(theta).at(branch);
      // Spreading from the derivative of range with launch angle at the
      // receiver's depth: centred difference on the same branch, one-sided
      // next to a branch's end.
      const double h = 1e-7;
      double r_plus = 0.0, r_minus = 0.0;
      const bool plus = range_on(theta + h, branch, r_plus);
      const bool minus = range_on(theta - h, branch, r_minus);
      double dr = 0.0;
      if (plus && minus)
        dr = std::abs(r_plus - r_minus) / (2.0 * h);
      else if (plus || minus)
        dr = std::abs((plus ? r_plus : r_minus) - r0) / h;
      else
        return;
      const double sin_r = std::max(std::abs(at.sin_t), 1e-300);
      ExactEigenRay e;
      e.time_s = at.time_s;
      e.launch_rad = theta;
      e.surface_bounces = std::get<0>(branch);
      e.bottom_bounces = std::get<1>(branch);
      e.turns = std::get<2>(branch);
      e.amplitude =
          shooter.reflection(branch) * std::sqrt(c_r * std::cos(theta) / (c_s * r * dr * sin_r));
      out[j].push_back(e);
    };
    for (int i = 0; i < kScan; ++i) {
      const auto& a = scan[static_cast<size_t>(i)];
      const auto& b = scan[static_cast<size_t>(i + 1)];
      const auto& e = ends[static_cast<size_t>(i)];
      const double ta = thetas[static_cast<size_t>(i)], tb = thetas[static_cast<size_t>(i + 1)];
      for (const auto& [branch, ca] : a) {
        const auto it = b.find(branch);
        if (it != b.end()) {
          solve(branch, ta, ca.range_m - r, tb, it->second.range_m - r);
        } else {
          const End& end = e.at(branch);
          solve(branch, ta, ca.range_m - r, end.theta, end.at.range_m - r);
        }
      }
      for (const auto& [branch, cb] : b) {
        if (a.count(branch) != 0) continue;
        const End& end = e.at(branch);
        solve(branch, end.theta, end.at.range_m - r, tb, cb.range_m - r);
      }
    }
    // A level ray at the source's depth in a layer of constant speed never
    // crosses that depth again: the direct path between equal depths there.
    if (source_z_m == receiver_z_m && shooter.level_ray_stays(source_z_m)) {
      ExactEigenRay e;
      e.time_s = r / c_s;
      e.amplitude = 1.0 / r;
      out[j].push_back(e);
    }
    std::sort(out[j].begin(), out[j].end(),
              [](const ExactEigenRay& x, const ExactEigenRay& y) { return x.time_s < y.time_s; });
  }
  return out;
}

}  // namespace lblcheck::test
