// Measures of one fix that every check shares: whether it is a usable
// position, its error against the truth, whether two fixes are the same
// bit for bit, and how many replies a ping carries.
#pragma once

#include "core/ping.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance {

bool usable_fix(const FixOutcome& f);  // OK with a finite position
// NO_FIX or INVALID_INPUT: the estimator declined to give a position.
bool declined(const FixOutcome& f);
// Same kind, flags and presence of a position, and the bit-identical
// position: the same inputs must give the identical doubles.
bool identical(const FixOutcome& a, const FixOutcome& b);
// Same kind and presence of a position, the positions within tol_m: what
// an invariance (reset, translation, start time) asks of two fixes.
bool same_fix(const FixOutcome& a, const FixOutcome& b, double tol_m);
// NaN when the fix holds no position.
double horizontal_error_m(const FixOutcome& f, const Vec3& truth_end_m);
// 3-D error: with a depth reading the truth's z is that depth, and a fix
// that puts the vehicle elsewhere in z is wrong however good x and y are.
double position_error_m(const FixOutcome& f, const Vec3& truth_end_m);
int reply_count(const Ping& ping);

}  // namespace lblcheck::conformance
