#pragma once
// Metric 4: a viewer event's round trip. The viewer core runs in this process, so the
// benchmark can raise the event itself (ViewerCore::sendEvent); a real libnbclient client
// runs in a child process (this program in helper mode "event-client") and answers each
// widget event with a one-vertex diff. The clock stops when the world shows the diff.

#include <string>

#include "bench_config.h"
#include "bench_report.h"

namespace nb::bench {

void runEventBenchmark(const BenchConfig& config, Report& report);

// Helper mode "event-client": connects to `endpoint`, creates a mesh, registers an
// operator with a panel (spin box 1, button 2) and answers spin box events by moving
// vertex 0 to (value, 0, 0); button 2 makes it log its total handler time and quit.
int runEventClient(const std::string& endpoint);

}  // namespace nb::bench
