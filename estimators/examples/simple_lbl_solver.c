#include "simple_lbl_solver.h"

#include <math.h>
#include <stdio.h>

#define MAX_ITERATIONS 50
#define STEP_TOLERANCE_M 1e-10
/* Default residual RMS above which the replies fit no position: far above
 * timing noise (10 us is 1.5 cm of range), far below a late reply's metres. */
#define DEFAULT_MAX_RESIDUAL_RMS_M 0.5

/* Solves the n x n system a x = b (n <= 3) by Gaussian elimination with
 * partial pivoting; returns 0 when singular. */
static int solve_small(int n, double a[3][3], double b[3], double x[3]) {
  int i, j, k;
  for (k = 0; k < n; ++k) {
    int pivot = k;
    for (i = k + 1; i < n; ++i) {
      if (fabs(a[i][k]) > fabs(a[pivot][k])) pivot = i;
    }
    if (fabs(a[pivot][k]) < 1e-12) return 0;
    if (pivot != k) {
      double t;
      for (j = 0; j < n; ++j) {
        t = a[k][j];
        a[k][j] = a[pivot][j];
        a[pivot][j] = t;
      }
      t = b[k];
      b[k] = b[pivot];
      b[pivot] = t;
    }
    for (i = k + 1; i < n; ++i) {
      const double f = a[i][k] / a[k][k];
      for (j = k; j < n; ++j) a[i][j] -= f * a[k][j];
      b[i] -= f * b[k];
    }
  }
  for (i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (j = i + 1; j < n; ++j) s -= a[i][j] * x[j];
    x[i] = s / a[i][i];
  }
  return 1;
}

/* RMS of range minus distance over the replies used, at p (centred frame). */
static double residual_rms_m(const simple_lbl_problem* problem, const int* used,
                             const double* range_m, const double centre[2], const double p[3]) {
  double sum_m2 = 0.0;
  int i, n = 0;
  for (i = 0; i < problem->num_beacons; ++i) {
    double dx, dy, dz, e;
    if (!used[i]) continue;
    dx = p[0] - (problem->beacons[i].x_m - centre[0]);
    dy = p[1] - (problem->beacons[i].y_m - centre[1]);
    dz = p[2] - problem->beacons[i].z_m;
    e = range_m[i] - sqrt(dx * dx + dy * dy + dz * dz);
    sum_m2 += e * e;
    ++n;
  }
  return n > 0 ? sqrt(sum_m2 / n) : 0.0;
}

simple_lbl_result simple_lbl_solve(const simple_lbl_problem* problem, const double* twtt_s,
                                   const double* depth_m, const simple_lbl_point* start,
                                   simple_lbl_point* out, char* reason, size_t reason_len) {
  double range_m[SIMPLE_LBL_MAX_BEACONS];
  int used[SIMPLE_LBL_MAX_BEACONS];
  int i, iteration, replies = 0;
  const int unknowns = 2; /* x and y: z is the depth reading */
  double p[3], centre[2];

  if (depth_m == NULL) {
    /* Without a depth reading a layout of beacons at one depth has a mirror
     * root above and below it, and Gauss-Newton finds either: decline. */
    snprintf(reason, reason_len, "no depth reading: this solver works at a known depth only");
    return SIMPLE_LBL_TOO_FEW;
  }
  if (!(problem->sound_speed_mps > 0.0) || !isfinite(*depth_m)) {
    snprintf(reason, reason_len, "non-finite depth or non-positive sound speed");
    return SIMPLE_LBL_BAD_INPUT;
  }
  for (i = 0; i < problem->num_beacons; ++i) {
    used[i] = !isnan(twtt_s[i]);
    if (used[i] && !(isfinite(twtt_s[i]) && twtt_s[i] > problem->turnaround_s[i])) {
      snprintf(reason, reason_len, "round-trip time %g s for beacon %d: not a reply", twtt_s[i],
               i + 1);
      return SIMPLE_LBL_BAD_INPUT;
    }
    range_m[i] = 0.5 * (twtt_s[i] - problem->turnaround_s[i]) * problem->sound_speed_mps;
    replies += used[i];
  }
  /* One reply more than the unknowns: with only as many, two circles
   * cross at two places and nothing tells which is the vehicle. */
  if (replies < unknowns + 1) {
    snprintf(reason, reason_len, "%d replies, %d needed", replies, unknowns + 1);
    return SIMPLE_LBL_TOO_FEW;
  }

  if (start != NULL) {
    p[0] = start->x_m;
    p[1] = start->y_m;
  } else {
    /* The beacons' centroid. */
    p[0] = p[1] = 0.0;
    for (i = 0; i < problem->num_beacons; ++i) {
      p[0] += problem->beacons[i].x_m / problem->num_beacons;
      p[1] += problem->beacons[i].y_m / problem->num_beacons;
    }
  }
  p[2] = *depth_m;
  /* Iterate about the beacons' centroid: at UTM-size coordinates (millions
   * of metres) the squares of absolute positions lose the centimetres. */
  centre[0] = centre[1] = 0.0;
  for (i = 0; i < problem->num_beacons; ++i) {
    centre[0] += problem->beacons[i].x_m / problem->num_beacons;
    centre[1] += problem->beacons[i].y_m / problem->num_beacons;
  }
  p[0] -= centre[0];
  p[1] -= centre[1];

  for (iteration = 0; iteration < MAX_ITERATIONS; ++iteration) {
    double jtj[3][3] = {{0}}, jtr[3] = {0}, step[3] = {0};
    double step_norm = 0.0;
    int r, c;
    for (i = 0; i < problem->num_beacons; ++i) {
      double d[3], dist, residual;
      if (!used[i]) continue;
      d[0] = p[0] - (problem->beacons[i].x_m - centre[0]);
      d[1] = p[1] - (problem->beacons[i].y_m - centre[1]);
      d[2] = p[2] - problem->beacons[i].z_m;
      dist = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (dist < 1e-9) continue;
      residual = range_m[i] - dist;
      for (r = 0; r < unknowns; ++r) {
        for (c = 0; c < unknowns; ++c) jtj[r][c] += d[r] / dist * d[c] / dist;
        jtr[r] += d[r] / dist * residual;
      }
    }
    if (!solve_small(unknowns, jtj, jtr, step)) {
      snprintf(reason, reason_len, "singular geometry at iteration %d", iteration);
      return SIMPLE_LBL_NO_CONVERGE;
    }
    for (r = 0; r < unknowns; ++r) {
      p[r] += step[r];
      step_norm += step[r] * step[r];
    }
    if (sqrt(step_norm) < STEP_TOLERANCE_M) {
      const double rms_m = residual_rms_m(problem, used, range_m, centre, p);
      const double max_rms_m = problem->max_residual_rms_m > 0.0 ? problem->max_residual_rms_m
                                                                 : DEFAULT_MAX_RESIDUAL_RMS_M;
      if (!(rms_m <= max_rms_m)) {
        snprintf(reason, reason_len, "replies inconsistent: residual RMS %.3g m at the best fit",
                 rms_m);
        return SIMPLE_LBL_INCONSISTENT;
      }
      out->x_m = p[0] + centre[0];
      out->y_m = p[1] + centre[1];
      out->z_m = p[2];
      snprintf(reason, reason_len, "converged in %d iterations, %d replies", iteration + 1,
               replies);
      return SIMPLE_LBL_OK;
    }
  }
  snprintf(reason, reason_len, "no convergence in %d iterations", MAX_ITERATIONS);
  return SIMPLE_LBL_NO_CONVERGE;
}
