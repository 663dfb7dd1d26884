// The resources of a sharded run: each shard's figures (timing, written
// beside its committed file, never part of the result) and their
// combination over the shards. The exact order statistics would need every
// latency; the combination keeps counts exact (fixes, deadline misses) and
// takes the worst shard for the rest (median, p99, max, growth per fix),
// an upper bound that cannot hide a slow or leaking shard.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "transport/resource_meter.h"

namespace lblcheck::scale {

nlohmann::json summary_to_json(const ResourceSummary& s);
ResourceSummary summary_from_json(const nlohmann::json& j);  // throws nlohmann::json::exception

ResourceSummary combine_resources(const std::vector<ResourceSummary>& shards,
                                  const ResourceLimits& limits);

}  // namespace lblcheck::scale
