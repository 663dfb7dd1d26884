// The properties, one function each (internal to fuzz/; check_property in
// properties.h dispatches to them). Each builds its pings from the genome
// and returns the first failing ping, a pass, or a discard.
#pragma once

#include "lblcheck/conformance/genome.h"
#include "lblcheck/conformance/properties.h"
#include "transport/estimator_client.h"

namespace lblcheck::conformance::detail {

PropertyResult check_exact(EstimatorClient& client, const Genome& g, const PropertyTolerances& tol);
PropertyResult check_beacon_order(EstimatorClient& client, const Genome& g,
                                  const PropertyTolerances& tol);
PropertyResult check_translation(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances& tol);
PropertyResult check_reply_count(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances& tol);
PropertyResult check_noise(EstimatorClient& client, const Genome& g, const PropertyTolerances& tol);
PropertyResult check_bad_input(EstimatorClient& client, const Genome& g,
                               const PropertyTolerances& tol);
PropertyResult check_determinism(EstimatorClient& client, const Genome& g,
                                 const PropertyTolerances& tol);
PropertyResult check_outlier(EstimatorClient& client, const Genome& g,
                             const PropertyTolerances& tol);
PropertyResult check_prior(EstimatorClient& client, const Genome& g, const PropertyTolerances& tol);
PropertyResult check_no_depth(EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol);
PropertyResult check_time_invariance(EstimatorClient& client, const Genome& g,
                                     const PropertyTolerances& tol);
PropertyResult check_sequence(EstimatorClient& client, const Genome& g,
                              const PropertyTolerances& tol);

}  // namespace lblcheck::conformance::detail
