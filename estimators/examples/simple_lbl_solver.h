/*
 * A small LBL position solver in plain C99, shared by the two examples
 * (example_plugin.c and vehicle_tcp_client.c). Gauss-Newton on the ranges
 * at a known depth (a ping without one is declined), started from the
 * closed-form least-squares position (and the prior, and their mirror images
 * across the beacons' line), each step halved while it makes the fit worse.
 * Of two roots that fit equally well it takes the one nearer the prior, and
 * without a prior declines. Deliberately simple: it is an example of the
 * interfaces, not a reference estimator; but it keeps the rules lblcheck's
 * conformance battery checks: one reply more than the unknowns, bad reply
 * times refused, replies that do not fit declined.
 *
 * Frame: x east, y north, z depth (positive down), metres.
 */
#ifndef SIMPLE_LBL_SOLVER_H
#define SIMPLE_LBL_SOLVER_H

#include <stddef.h>

#define SIMPLE_LBL_MAX_BEACONS 16

typedef struct simple_lbl_point {
  double x_m, y_m, z_m;
} simple_lbl_point;

typedef enum simple_lbl_result {
  SIMPLE_LBL_OK = 0,
  SIMPLE_LBL_TOO_FEW = 1,     /* not enough replies for the unknowns */
  SIMPLE_LBL_NO_CONVERGE = 2, /* singular geometry or no convergence */
  SIMPLE_LBL_BAD_INPUT = 3,   /* non-finite, negative or zero inputs */
  SIMPLE_LBL_INCONSISTENT = 4 /* the replies fit no position (an outlier) */
} simple_lbl_result;

typedef struct simple_lbl_problem {
  int num_beacons;
  simple_lbl_point beacons[SIMPLE_LBL_MAX_BEACONS];
  double sound_speed_mps;
  double turnaround_s[SIMPLE_LBL_MAX_BEACONS]; /* each transponder's own delay */
  double max_residual_rms_m;                   /* replies fitting worse are declined; 0: 0.5 m */
} simple_lbl_problem;

/*
 * twtt_s[i] is the round-trip time to beacon i, NaN for no reply; an
 * infinite time, or one not beyond the turnaround, is bad input. depth_m
 * fixes z (NULL: declined, SIMPLE_LBL_TOO_FEW). start (may be NULL) is the
 * prior: one more place to start from, and what picks between two roots
 * that fit equally well. Writes a short reason either way.
 */
simple_lbl_result simple_lbl_solve(const simple_lbl_problem* problem, const double* twtt_s,
                                   const double* depth_m, const simple_lbl_point* start,
                                   simple_lbl_point* out, char* reason, size_t reason_len);

#endif
