// nubuck-bench: Nubuck's benchmark program. Measures the figures of the performance goals
// against baselines taken in the same run (absolute times are not comparable between runs
// on a shared machine), prints a table and, with --json, writes every figure.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "adapter_benchmark.h"
#include "bench_config.h"
#include "bench_report.h"
#include "child_process.h"
#include "classroom_benchmark.h"
#include "event_benchmark.h"
#include "frame_benchmark.h"
#include "history_benchmark.h"
#include "operator_benchmark.h"
#include "raw_zmq_baseline.h"
#include "video_benchmark.h"
#include "viewer_benchmarks.h"

namespace nb::bench {
namespace {

const char* const kUsage =
    "Usage: nubuck-bench [options]\n"
    "\n"
    "Measures Nubuck against baselines taken in the same run and prints a table.\n"
    "\n"
    "Options:\n"
    "  --size full|small  full (default): the issue's sizes (1,000,000-vertex graph,\n"
    "                     1,000,000-triangle mesh); small: about 10,000 vertices, for a\n"
    "                     quick check (under a minute)\n"
    "  --json <file>      also write every figure (name, value, unit, baseline, goal) as JSON\n"
    "  --only <list>      comma-separated subset of: graph, events, memory, frame, operators,\n"
    "                     classroom, history, video, adapters\n"
    "  --viewer <path>    the viewer binary (default: $NUBUCK_VIEWER_BINARY, else nubuck\n"
    "                     next to this program)\n"
    "  --verbose          say what is being measured on standard error\n"
    "  --help             show this text\n"
    "\n"
    "Exit status: 0 when every selected figure was measured (goals do not affect it),\n"
    "1 when some could not be measured, 2 for a bad command line.\n";

std::string besideSelf(const std::string& self, const char* name) {
    return (std::filesystem::path(self).parent_path() / name).string();
}

int run(int argc, char** argv) {
    BenchConfig config;
    std::string jsonPath;
    std::string helperMode;
    std::string helperEndpoint;
    std::set<std::string> only;
    const std::set<std::string> known = {"graph",     "events",  "memory", "frame",   "operators",
                                         "classroom", "history", "video",  "adapters"};
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "nubuck-bench: %s needs a value\n", arg.c_str());
                return nullptr;
            }
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (arg == "--size") {
            const char* v = value();
            if (!v)
                return 2;
            config.sizeName = v;
            if (config.sizeName != "full" && config.sizeName != "small") {
                std::fprintf(stderr, "nubuck-bench: --size wants full or small, got '%s'\n", v);
                return 2;
            }
        } else if (arg == "--json") {
            const char* v = value();
            if (!v)
                return 2;
            jsonPath = v;
        } else if (arg == "--only") {
            const char* v = value();
            if (!v)
                return 2;
            std::stringstream list(v);
            std::string item;
            while (std::getline(list, item, ',')) {
                if (!known.count(item)) {
                    std::fprintf(stderr, "nubuck-bench: unknown part '%s' in --only\n",
                                 item.c_str());
                    return 2;
                }
                only.insert(item);
            }
        } else if (arg == "--viewer") {
            const char* v = value();
            if (!v)
                return 2;
            config.viewerBinary = v;
        } else if (arg == "--verbose") {
            config.verbose = true;
        } else if (arg == "--helper") {
            const char* v = value();
            if (!v)
                return 2;
            helperMode = v;
        } else if (arg == "--endpoint") {
            const char* v = value();
            if (!v)
                return 2;
            helperEndpoint = v;
        } else {
            std::fprintf(stderr, "nubuck-bench: unknown option '%s'\n%s", arg.c_str(), kUsage);
            return 2;
        }
    }
    if (!helperMode.empty()) {
        if (helperEndpoint.empty()) {
            std::fprintf(stderr, "nubuck-bench: --helper needs --endpoint\n");
            return 2;
        }
        if (helperMode == "raw-sink")
            return runRawSink(helperEndpoint);
        if (helperMode == "raw-echo")
            return runRawEcho(helperEndpoint);
        if (helperMode == "event-client")
            return runEventClient(helperEndpoint);
        std::fprintf(stderr, "nubuck-bench: unknown helper '%s'\n", helperMode.c_str());
        return 2;
    }

    config.selfBinary = testsupport::selfExecutable();
    if (config.viewerBinary.empty()) {
        const char* env = std::getenv("NUBUCK_VIEWER_BINARY");
        config.viewerBinary = env && *env ? env : besideSelf(config.selfBinary, "nubuck");
    }
    const char* ops = std::getenv("NUBUCK_OPERATORS_BINARY");
    config.operatorsBinary = ops && *ops ? ops : besideSelf(config.selfBinary, "nubuck-operators");
    config.relayBinary = besideSelf(config.selfBinary, "nubuck-relay");
    if (config.sizeName == "small") {
        config.graphVertices = 10000;
        config.moveSmallVertices = 1000;
        config.moveLargeVertices = 10000;
        config.moveRepeats = 50;
        config.eventRoundTrips = 50;
        config.meshTriangles = 20000;
        config.frames = 3;
        config.graphRepeats = 2;
        config.dynamicTriangles = 20000;
        config.dynamicUpdates = 3;
        config.classroomVertices = 10000;
        config.classroomStudents = 4;
        config.classroomMoves = 5;
        config.classroomBrowsers = 2;
        config.classroomWebVertices = 10000;
        config.historyCheckpoints = 1000;
        config.adapterFaces = 20000;
        config.videoTriangles = 20000;
        config.videoFrames = 5;
    }
    auto selected = [&](const char* part) { return only.empty() || only.count(part) > 0; };
    auto say = [&](const char* what) {
        if (config.verbose)
            std::fprintf(stderr, "nubuck-bench: %s\n", what);
    };

    Report report;
    report.setContext("size", config.sizeName);
    report.setContext("viewer", config.viewerBinary);
    report.setContext("transport", "ipc");
    if (selected("graph")) {
        say("full graph and one-vertex moves against a viewer process");
        runGraphBenchmarks(config, report);
    }
    if (selected("events")) {
        say("event round trip");
        runEventBenchmark(config, report);
    }
    if (selected("memory")) {
        say("viewer memory per triangle");
        runMemoryBenchmark(config, report);
    }
    if (selected("frame")) {
        say("faces-only frame time");
        runFrameBenchmark(config, report);
    }
    if (selected("video")) {
        say("video: H.264 frames against headless screenshots");
        runVideoBenchmark(config, report);
    }
    if (selected("classroom")) {
        say("classroom: a presenter, students and relays");
        runClassroomBenchmarks(config, report);
    }
    if (selected("history")) {
        say("timeline: seeks in a history of insertions");
        runHistoryBenchmarks(config, report);
    }
    if (selected("adapters")) {
        say("CGAL adapters: a Surface_mesh mirrored into a graph");
        runAdapterBenchmarks(config, report);
    }
    if (selected("operators")) {
        say("operator host: spin box and Convex Hull to the world");
        runOperatorBenchmarks(config, report);
    }

    report.printTable(stdout);
    std::fflush(stdout);
    if (!jsonPath.empty()) {
        std::string error;
        if (!report.writeJson(jsonPath, error)) {
            std::fprintf(stderr, "nubuck-bench: %s\n", error.c_str());
            return 1;
        }
    }
    // The operator figures need the operator host, which a build may leave out; anything
    // else missing is a failure of this run.
    const bool haveOperators = std::filesystem::exists(config.operatorsBinary);
    for (const Figure& f : report.figures()) {
        if (!f.value && (haveOperators || f.name.rfind("operators.", 0) != 0))
            return 1;
    }
    return 0;
}

}  // namespace
}  // namespace nb::bench

int main(int argc, char** argv) {
    return nb::bench::run(argc, argv);
}
