#pragma once
// The timeline's figures: a viewer history (viewer/core/history.h) of a world built by
// delaunay3_demo-like insertions, one checkpoint each, in this process: how long seeks
// take against applying the same changes forward, one step back, and the memory held.

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

void runHistoryBenchmarks(const BenchConfig& config, Report& report);

}  // namespace nb::bench
