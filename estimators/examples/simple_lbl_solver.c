#include "simple_lbl_solver.h"

#include <math.h>
#include <stdio.h>

#define MAX_ITERATIONS 50
#define STEP_TOLERANCE_M 1e-10
/* Default residual RMS above which the replies fit no position: far above
 * timing noise (10 us is 1.5 cm of range), far below a late reply's metres. */
#define DEFAULT_MAX_RESIDUAL_RMS_M 0.5
/* Two roots fit equally well when the worse one's residual RMS is within
 * this factor of the better one's, plus a floor for rounding: exact replies
 * tell a root that misses by a millimetre from one that fits; noisy ones
 * leave two roots with residuals of the noise's size. */
#define EQUAL_FIT_FACTOR 1.25
#define EQUAL_FIT_FLOOR_M 1e-4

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

/* The closed-form start: at a known depth each reply gives the horizontal
 * range rho_i^2 = r_i^2 - (z - z_i)^2, and each circle's equation minus
 * their mean is linear in (x, y) (centred frame). Solved in least squares it
 * is exact for exact replies from 3+ beacons not on a line, so Gauss-Newton
 * starts in the answer's basin instead of wherever the centroid or a prior
 * happens to be. Returns 0 for (nearly) collinear beacons. */
static int closed_form_start(const simple_lbl_problem* problem, const int* used,
                             const double* range_m, const double centre[2], double z_m,
                             double p[3]) {
  double mean_x = 0.0, mean_y = 0.0, mean_q = 0.0, ata[3][3] = {{0}}, atb[3] = {0}, x[3] = {0};
  double trace, det;
  int i, n = 0;
  for (i = 0; i < problem->num_beacons; ++i) {
    double bx, by, dz;
    if (!used[i]) continue;
    bx = problem->beacons[i].x_m - centre[0];
    by = problem->beacons[i].y_m - centre[1];
    dz = z_m - problem->beacons[i].z_m;
    mean_x += bx;
    mean_y += by;
    mean_q += range_m[i] * range_m[i] - dz * dz - bx * bx - by * by;
    ++n;
  }
  mean_x /= n;
  mean_y /= n;
  mean_q /= n;
  for (i = 0; i < problem->num_beacons; ++i) {
    double bx, by, dz, a0, a1, rhs;
    if (!used[i]) continue;
    bx = problem->beacons[i].x_m - centre[0];
    by = problem->beacons[i].y_m - centre[1];
    dz = z_m - problem->beacons[i].z_m;
    /* |p - b_i|^2 = rho_i^2 minus the mean: -2 (b_i - mean) . p = q_i - mean(q) */
    a0 = -2.0 * (bx - mean_x);
    a1 = -2.0 * (by - mean_y);
    rhs = range_m[i] * range_m[i] - dz * dz - bx * bx - by * by - mean_q;
    ata[0][0] += a0 * a0;
    ata[0][1] += a0 * a1;
    ata[1][0] += a1 * a0;
    ata[1][1] += a1 * a1;
    atb[0] += a0 * rhs;
    atb[1] += a1 * rhs;
  }
  /* Nearly on a line: the normal matrix's smaller eigenvalue is tiny against
   * its trace, and the solve would amplify the replies' noise. */
  trace = ata[0][0] + ata[1][1];
  det = ata[0][0] * ata[1][1] - ata[0][1] * ata[1][0];
  if (!(trace > 0.0) || !(det > 1e-4 * trace * trace)) return 0;
  if (!solve_small(2, ata, atb, x)) return 0;
  p[0] = x[0];
  p[1] = x[1];
  p[2] = z_m;
  return isfinite(p[0]) && isfinite(p[1]);
}

/* The line the used beacons lie closest to (their principal axis), as a
 * point m on it and a unit direction u, in the centred frame. */
static void beacon_line(const simple_lbl_problem* problem, const int* used, const double centre[2],
                        double m[2], double u[2]) {
  double sxx = 0.0, sxy = 0.0, syy = 0.0, angle;
  int i, n = 0;
  m[0] = m[1] = 0.0;
  for (i = 0; i < problem->num_beacons; ++i) {
    if (!used[i]) continue;
    m[0] += problem->beacons[i].x_m - centre[0];
    m[1] += problem->beacons[i].y_m - centre[1];
    ++n;
  }
  m[0] /= n;
  m[1] /= n;
  for (i = 0; i < problem->num_beacons; ++i) {
    double bx, by;
    if (!used[i]) continue;
    bx = problem->beacons[i].x_m - centre[0] - m[0];
    by = problem->beacons[i].y_m - centre[1] - m[1];
    sxx += bx * bx;
    sxy += bx * by;
    syy += by * by;
  }
  angle = 0.5 * atan2(2.0 * sxy, sxx - syy);
  u[0] = cos(angle);
  u[1] = sin(angle);
}

/* One Gauss-Newton run from p (centred frame; z stays the depth reading),
 * each step halved while it makes the fit worse. */
typedef struct attempt {
  simple_lbl_result result;
  double p[3];
  double rms_m;
  int iterations;
  int singular; /* the normal equations were singular at the last iteration */
} attempt;

static attempt iterate_from(const simple_lbl_problem* problem, const int* used,
                            const double* range_m, const double centre[2], const double start[3]) {
  const int unknowns = 2; /* x and y: z is the depth reading */
  attempt a;
  int i, iteration;
  a.p[0] = start[0];
  a.p[1] = start[1];
  a.p[2] = start[2];
  a.rms_m = residual_rms_m(problem, used, range_m, centre, a.p);
  a.result = SIMPLE_LBL_NO_CONVERGE;
  a.iterations = 0;
  a.singular = 0;
  for (iteration = 0; iteration < MAX_ITERATIONS; ++iteration) {
    double jtj[3][3] = {{0}}, jtr[3] = {0}, step[3] = {0}, trial[3];
    double step_norm = 0.0, trial_rms = 0.0;
    int r, c, halvings;
    a.iterations = iteration + 1;
    for (i = 0; i < problem->num_beacons; ++i) {
      double d[3], dist, residual;
      if (!used[i]) continue;
      d[0] = a.p[0] - (problem->beacons[i].x_m - centre[0]);
      d[1] = a.p[1] - (problem->beacons[i].y_m - centre[1]);
      d[2] = a.p[2] - problem->beacons[i].z_m;
      dist = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (dist < 1e-9) continue;
      residual = range_m[i] - dist;
      for (r = 0; r < unknowns; ++r) {
        for (c = 0; c < unknowns; ++c) jtj[r][c] += d[r] / dist * d[c] / dist;
        jtr[r] += d[r] / dist * residual;
      }
    }
    if (!solve_small(unknowns, jtj, jtr, step)) {
      a.singular = 1;
      return a;
    }
    for (halvings = 0; halvings < 30; ++halvings) {
      trial[0] = a.p[0] + step[0];
      trial[1] = a.p[1] + step[1];
      trial[2] = a.p[2];
      trial_rms = residual_rms_m(problem, used, range_m, centre, trial);
      if (trial_rms <= a.rms_m) break;
      step[0] *= 0.5;
      step[1] *= 0.5;
    }
    for (r = 0; r < unknowns; ++r) step_norm += step[r] * step[r];
    a.p[0] = trial[0];
    a.p[1] = trial[1];
    a.rms_m = trial_rms;
    if (sqrt(step_norm) < STEP_TOLERANCE_M) {
      a.result = SIMPLE_LBL_OK;
      return a;
    }
  }
  return a;
}

simple_lbl_result simple_lbl_solve(const simple_lbl_problem* problem, const double* twtt_s,
                                   const double* depth_m, const simple_lbl_point* start,
                                   simple_lbl_point* out, char* reason, size_t reason_len) {
  double range_m[SIMPLE_LBL_MAX_BEACONS];
  int used[SIMPLE_LBL_MAX_BEACONS];
  int i, k, replies = 0, best = -1;
  const int unknowns = 2; /* x and y: z is the depth reading */
  double centre[2], line_m[2], line_u[2], starts[3][3], max_rms_m;
  int n_starts = 0;
  attempt tries[3];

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
  max_rms_m =
      problem->max_residual_rms_m > 0.0 ? problem->max_residual_rms_m : DEFAULT_MAX_RESIDUAL_RMS_M;

  /* Iterate about the beacons' centroid: at UTM-size coordinates (millions
   * of metres) the squares of absolute positions lose the centimetres. */
  centre[0] = centre[1] = 0.0;
  for (i = 0; i < problem->num_beacons; ++i) {
    centre[0] += problem->beacons[i].x_m / problem->num_beacons;
    centre[1] += problem->beacons[i].y_m / problem->num_beacons;
  }
  /* Where to start: the closed form, and the prior when there is one (of
   * two roots that both fit, the one nearer the prior is taken, as
   * declared). Beacons nearly on a line have no closed form: without a prior
   * the search then starts off that line, as far as the vehicle is from the
   * beacons on average. The first start's mirror image across the line is
   * tried too, where a second root lies when the beacons are close to one:
   * two roots that both fit are then seen, and without a prior declined. */
  beacon_line(problem, used, centre, line_m, line_u);
  if (closed_form_start(problem, used, range_m, centre, *depth_m, starts[n_starts])) ++n_starts;
  if (start != NULL) {
    starts[n_starts][0] = start->x_m - centre[0];
    starts[n_starts][1] = start->y_m - centre[1];
    starts[n_starts][2] = *depth_m;
    ++n_starts;
  } else if (n_starts == 0) {
    double offset_m = 0.0;
    for (i = 0; i < problem->num_beacons; ++i) {
      const double dz = *depth_m - problem->beacons[i].z_m;
      if (used[i]) offset_m += sqrt(fmax(range_m[i] * range_m[i] - dz * dz, 1.0)) / replies;
    }
    starts[n_starts][0] = line_m[0] - line_u[1] * offset_m;
    starts[n_starts][1] = line_m[1] + line_u[0] * offset_m;
    starts[n_starts][2] = *depth_m;
    ++n_starts;
  }
  {
    const double dx = starts[0][0] - line_m[0], dy = starts[0][1] - line_m[1];
    const double along = dx * line_u[0] + dy * line_u[1];
    starts[n_starts][0] = line_m[0] + 2.0 * along * line_u[0] - dx;
    starts[n_starts][1] = line_m[1] + 2.0 * along * line_u[1] - dy;
    starts[n_starts][2] = *depth_m;
    ++n_starts;
  }
  for (k = 0; k < n_starts; ++k) {
    tries[k] = iterate_from(problem, used, range_m, centre, starts[k]);
    if (tries[k].result == SIMPLE_LBL_OK && tries[k].rms_m <= max_rms_m &&
        (best < 0 || tries[k].rms_m < tries[best].rms_m))
      best = k;
  }
  /* Another root that fits as well as the best (EQUAL_FIT_*) is a
   * second answer: the prior picks between them, or without one the ping
   * is declined. One that fits clearly worse is a local minimum. */
  for (k = 0; best >= 0 && k < n_starts; ++k) {
    if (k == best || tries[k].result != SIMPLE_LBL_OK ||
        !(tries[k].rms_m <= EQUAL_FIT_FACTOR * tries[best].rms_m + EQUAL_FIT_FLOOR_M) ||
        hypot(tries[k].p[0] - tries[best].p[0], tries[k].p[1] - tries[best].p[1]) <= 0.1)
      continue;
    if (start == NULL) {
      snprintf(reason, reason_len,
               "two positions fit the replies (the beacons are nearly on a line): declined");
      return SIMPLE_LBL_NO_CONVERGE;
    }
    {
      const double sx = start->x_m - centre[0], sy = start->y_m - centre[1];
      if (hypot(tries[k].p[0] - sx, tries[k].p[1] - sy) <
          hypot(tries[best].p[0] - sx, tries[best].p[1] - sy))
        best = k;
    }
  }
  if (best < 0) {
    /* Report the attempt that came closest. */
    int closest = 0;
    for (k = 1; k < n_starts; ++k)
      if (tries[k].rms_m < tries[closest].rms_m) closest = k;
    if (tries[closest].result == SIMPLE_LBL_OK) {
      snprintf(reason, reason_len, "replies inconsistent: residual RMS %.3g m at the best fit",
               tries[closest].rms_m);
      return SIMPLE_LBL_INCONSISTENT;
    }
    if (tries[closest].singular) {
      snprintf(reason, reason_len, "singular geometry at iteration %d", tries[closest].iterations);
    } else {
      snprintf(reason, reason_len, "no convergence in %d iterations", MAX_ITERATIONS);
    }
    return SIMPLE_LBL_NO_CONVERGE;
  }
  out->x_m = tries[best].p[0] + centre[0];
  out->y_m = tries[best].p[1] + centre[1];
  out->z_m = tries[best].p[2];
  snprintf(reason, reason_len, "converged in %d iterations, %d replies", tries[best].iterations,
           replies);
  return SIMPLE_LBL_OK;
}
