#pragma once
// The figures measured against a real `nubuck` viewer process (headless, no operators,
// ipc endpoint in a private directory) with real libnbclient sessions: the full graph
// (time and wire bytes), the one-vertex move, and the viewer's memory per triangle.

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

// Metrics 1-3 (one viewer process).
void runGraphBenchmarks(const BenchConfig& config, Report& report);
// Metric 5 (a fresh viewer process, so its memory is not mixed with other runs).
void runMemoryBenchmark(const BenchConfig& config, Report& report);

}  // namespace nb::bench
