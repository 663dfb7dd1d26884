// The paper's study figures as data, for the commands that draw one of them
// (signal, trigger-study, interp-error) and for the demo page, which draws
// them all: the received signal with its arrivals and trigger levels
// (Figure 4), a trigger level's range-error map per beacon (Figures 8 to
// 10's cause) and the bilinear interpolation error per beacon (Figure 11).
#pragma once

#include <string>
#include <vector>

#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "replies/interp_error.h"
#include "replies/reply_table.h"
#include "replies/trigger_study.h"
#include "reports/plot.h"
#include "scenarios/scenario.h"

namespace lblcheck {

// The beacons as circles, for the maps.
reports::Series beacon_marks(const std::vector<Beacon>& beacons);

// One marker per arrival time; arrivals at the same instant (the pairs at
// mid-water) share it, labelled with their bounce count and whether they
// cancel ("direct", "3b cancels", "2b pair").
std::vector<reports::RefLine> arrival_markers(const Arrivals& arrivals);

// V(t) of `signal` between source and receiver, the arrivals and the
// scenario's trigger levels (+ and -).
reports::LinePlot signal_plot(const Scenario& scenario, const Vec3& source_end_m,
                              const Vec3& receiver_end_m, const Arrivals& arrivals,
                              const SampledSignal& signal);

// The signal between two points over its default window (from just before
// the first arrival to the end of the last burst): the figure and the reply
// at each of the scenario's trigger levels. Throws InputError for points
// outside the water.
struct SignalStudy {
  Arrivals arrivals;
  reports::LinePlot plot;
  std::vector<TriggerResult> replies;  // scenario.trigger_levels order
};
SignalStudy study_signal(const Scenario& scenario, const Vec3& source_end_m,
                         const Vec3& receiver_end_m);

// Reply range minus true range over the receiver area for one trigger level
// and beacon; blank where nothing triggered.
reports::Heatmap trigger_range_error_map(const TriggerStudyResult& result,
                                         const TriggerStudyCell& cell,
                                         const std::vector<Beacon>& beacons);

// The direct path's fate over the receiver area for one trigger level and
// beacon (result.direct_eigen_ray filled): direct, missed, out-triggered,
// shadowed (replies/direct_path_map.h), one colour each.
reports::Heatmap direct_status_map(const TriggerStudyResult& result, const TriggerStudyCell& cell,
                                   const std::vector<Beacon>& beacons);

// Interpolated minus exact range for one beacon, on the fine grid (log scale
// for an exact table, whose errors are all upward).
reports::Heatmap interp_error_map(const InterpErrorResult& result, const InterpErrorMap& map,
                                  const ReplyTable& table);

// A text as a file-name part: letters, digits and '-' kept, the rest '_'.
std::string file_name_part(const std::string& text);

}  // namespace lblcheck
