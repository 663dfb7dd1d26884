/*
 * The C example plugin (estimators/examples/) with a planted defect, written
 * as a real one would be: a "simplified" solver entry that drops the
 * beacons' turnaround delay, as if every transponder replied at once. The
 * example's own solver is compiled under another name
 * (-Dsimple_lbl_solve=simple_lbl_solve_as_shipped) and this wrapper takes its
 * place, so the plugin is the example in every other respect.
 *
 * Where it shows: any layout whose turnaround is not zero. The paper's square
 * has none, so the exact fixes pass; the battery's "the turnaround delay is
 * honoured" fails, and the property run's cases with a turnaround.
 */
#include <stddef.h>

#include "simple_lbl_solver.h"

simple_lbl_result simple_lbl_solve_as_shipped(const simple_lbl_problem* problem,
                                              const double* twtt_s, const double* depth_m,
                                              const simple_lbl_point* start, simple_lbl_point* out,
                                              char* reason, size_t reason_len);

simple_lbl_result simple_lbl_solve(const simple_lbl_problem* problem, const double* twtt_s,
                                   const double* depth_m, const simple_lbl_point* start,
                                   simple_lbl_point* out, char* reason, size_t reason_len) {
  simple_lbl_problem instant = *problem;
  int b;
  for (b = 0; b < SIMPLE_LBL_MAX_BEACONS; ++b)
    instant.turnaround_s[b] = 0.0; /* the defect: the reply delay is forgotten */
  return simple_lbl_solve_as_shipped(&instant, twtt_s, depth_m, start, out, reason, reason_len);
}
