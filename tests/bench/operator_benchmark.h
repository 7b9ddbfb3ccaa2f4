#pragma once
// The operator figures (issue 4): the real operator host process (`nubuck-operators`)
// against the real viewer core, run in this process so the benchmark can send what the
// viewer's panel and menus send (widget events, invoke) and watch the world directly.
//   operators.random_points_overhead  count spin box -> the world holds the new points,
//                                     over the bare CGAL generator (Random_points_in_cube_3)
//   operators.convex_hull_overhead    Convex Hull invoked on the selected points -> hull in
//                                     the world, over the bare CGAL hull (convex_hull_3)

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

void runOperatorBenchmarks(const BenchConfig& config, Report& report);

}  // namespace nb::bench
