// What the fuzzer checks: the conformance library's genomes, cases,
// properties and verdicts, one implementation with the fixed battery. They
// are named in fuzz:: too, so that the runner, the reproducers and the CLI
// read fuzz::Property and fuzz::Genome; fuzz/ adds generation, shrinking,
// signatures, the corpus and the report.
#pragma once

#include "lblcheck/conformance/cases.h"
#include "lblcheck/conformance/genome.h"
#include "lblcheck/conformance/properties.h"

namespace lblcheck::fuzz {
using namespace ::lblcheck::conformance;  // NOLINT(google-build-using-namespace)
}  // namespace lblcheck::fuzz
