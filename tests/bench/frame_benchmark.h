#pragma once
// Metric 6: faces-only frame time of the real renderer (world -> scene sync -> renderer,
// in an EGL surfaceless context in this process) against the smallest GL program that
// draws the same triangles (BareTriangleBaseline), same context, same run.

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

void runFrameBenchmark(const BenchConfig& config, Report& report);

}  // namespace nb::bench
