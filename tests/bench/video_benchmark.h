#pragma once
// video.encode_overhead: frames per second into a 1920x1080 H.264 file (render + RGBA to
// yuv420p + encode + mux, viewer/video) over the headless screenshot rate (render + PNG
// file) at the same size, the same scene and camera, in the same process and run.

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

void runVideoBenchmark(const BenchConfig& config, Report& report);

}  // namespace nb::bench
