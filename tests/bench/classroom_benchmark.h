#pragma once
// The classroom figures: a presenter viewer process publishing a lecture to student
// viewer processes (`nubuck --headless --no-render --join`), directly and through two
// `nubuck-relay` processes, over CURVE on loopback TCP.

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

void runClassroomBenchmarks(const BenchConfig& config, Report& report);

}  // namespace nb::bench
