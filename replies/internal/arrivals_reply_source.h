// The `arr:...` reply-time source: Bellhop's eigen-rays (its ASCII arrivals
// files, replies/bellhop_arrivals.h) through lblcheck's own tone-burst
// synthesis and trigger, as the image and grt sources time theirs. How files
// are matched to beacons, and how the receiver grid is interpolated, is in
// docs/bellhop.md ("In") and replies/arrivals_grid.h.
#pragma once

#include <memory>
#include <string>

#include "replies/reply_source.h"

namespace lblcheck {

// `files`: what follows `arr:` --
//   FILE.arr               one file for every beacon: each beacon's depth is
//                          one of its source depths (range-independent water
//                          with a flat bottom is the same about every source);
//   B1=FILE1.arr,B2=...    one file per beacon, every beacon named once;
//   DIR                    a folder: DIR/lblcheck_<ID>.arr for every beacon
//                          (what `bellhop.exe DIR/lblcheck_<ID>` writes after
//                          `lblcheck export-bellhop -o DIR`).
// Throws InputError::option("times", ...) for a spec that does not match
// the scenario's beacons or a file whose frequency or source depths do not
// match the scenario, and the reader's InputError (file, line, field) for a
// malformed file. Vehicles outside a file's receiver grid get no reply.
std::unique_ptr<ReplySource> make_arrivals_reply_source(const std::string& files,
                                                        const Scenario& scenario,
                                                        double trigger_level);

}  // namespace lblcheck
