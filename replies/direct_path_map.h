// Where the direct path fails a beacon's reply over the receiver area: no
// direct eigen-ray at all (shadowed: refraction bends every direct ray
// away), or one that exists but is out-triggered (the reply time comes from
// a later, bounced arrival: a range too long) or missed (nothing reaches
// the level). What makes a site's multipath outliers, per beacon.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "replies/reply_table.h"

namespace lblcheck {

enum class DirectStatus { kDirect, kMissed, kOutTriggered, kShadowed };

// "direct", "missed", "out_triggered", "shadowed" (the CSV's vocabulary).
const char* direct_status_name(DirectStatus status);

// Shadowed when no direct eigen-ray exists, whatever triggered; otherwise
// from the reply.
DirectStatus direct_status(bool direct_eigen_ray, const BeaconReply& reply);

// Whether a direct eigen-ray joins each beacon to each node of the grid:
// exists[beacon][iy * nx + ix]. The image model's water (a flat or tilted
// plane bottom, a flat surface, one speed) is convex and straight-rayed, so
// the straight line is always one; GRT's refracted direct rays are searched
// (GrtModel::eigen_rays). Throws InputError for any other model.
std::vector<std::vector<bool>> direct_eigen_rays(const Scenario& scenario, const std::string& model,
                                                 const TableGrid& grid);

}  // namespace lblcheck
