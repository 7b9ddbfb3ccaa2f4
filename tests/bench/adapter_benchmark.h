#pragma once
// The CGAL adapters' figures: SurfaceMeshAdapter's first update of a Surface_mesh against a
// bare copy of the same mesh's points and face vertex indices (Epick), the exact kernel
// against the inexact one, and an update after 1% of the vertices moved against 1% of the
// first update. In this process, no viewer.

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

void runAdapterBenchmarks(const BenchConfig& config, Report& report);

}  // namespace nb::bench
