// nubuck-operators: the built-in operator host. The viewer starts it; it connects as an
// ordinary client (role: operator host), registers the built-in operators and runs them.
#include <malloc.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "nb/ops/operator_host.h"
#include "nb/session.h"

namespace {

std::atomic<bool> gStop{false};

void requestStop(int) {
    gStop.store(true);
}

// The host builds and drops large arrays on every run (a snapshot of 100,000 points, its
// point set, the kernel's points, the result graph). With glibc's defaults each array over
// the dynamic mmap threshold is a fresh mapping, faulted in page by page and unmapped on
// free: most of the time of decoding a snapshot or building a graph went into page faults.
// Keep freed memory in the heap for the next run instead.
void keepFreedMemory() {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // the largest glibc accepts
    mallopt(M_TRIM_THRESHOLD, 512 << 20);  // give memory back only beyond this much free
    mallopt(M_TOP_PAD, 16 << 20);          // grow the heap in steps of 16 MiB
}

void usage(std::ostream& out) {
    out << "usage: nubuck-operators [--viewer ENDPOINT] [--mesh-dir DIR] [--stay | "
           "--exit-after-loss SECONDS]\n"
           "  --viewer ENDPOINT  the viewer to connect to (default: $NUBUCK_VIEWER, else "
        << nb::kDefaultEndpoint
        << ")\n"
           "  --mesh-dir DIR     where relative paths of Load Mesh and Save Mesh lead\n"
           "                     (default: $NUBUCK_MESH_DIR, else the working directory)\n"
           "  --stay             keep waiting for a viewer after losing it\n"
           "  --exit-after-loss SECONDS\n"
           "                     exit this long after the viewer went away (default 10)\n";
}

}  // namespace

int main(int argc, char** argv) {
    keepFreedMemory();
    nb::ConnectOptions options;
    options.clientName = "nubuck-operators";
    options.role = nb::ClientRole::OperatorHost;
    options.waitForViewer = false;  // connect in the background; the viewer may start later
    std::filesystem::path meshFolder;
    if (const char* dir = std::getenv("NUBUCK_MESH_DIR"); dir != nullptr && *dir != '\0') {
        meshFolder = dir;
    }
    bool stay = false;
    double exitAfterLossSecs = 10.0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--viewer" && i + 1 < argc) {
            options.endpoint = argv[++i];
        } else if (arg == "--mesh-dir" && i + 1 < argc) {
            meshFolder = argv[++i];
        } else if (arg == "--stay") {
            stay = true;
        } else if (arg == "--exit-after-loss" && i + 1 < argc) {
            char* end = nullptr;
            exitAfterLossSecs = std::strtod(argv[++i], &end);
            if (end == argv[i] || *end != '\0' || !(exitAfterLossSecs > 0.0) ||
                exitAfterLossSecs > 86400.0) {
                std::cerr << "nubuck-operators: --exit-after-loss needs seconds in (0, 86400]\n";
                return 2;
            }
        } else if (arg == "--help" || arg == "-h") {
            usage(std::cout);
            return 0;
        } else {
            std::cerr << "nubuck-operators: unknown argument '" << arg << "'\n";
            usage(std::cerr);
            return 2;
        }
    }
    std::error_code ec;
    if (meshFolder.empty()) {
        meshFolder = std::filesystem::current_path(ec);
    }
    if (!std::filesystem::is_directory(meshFolder, ec)) {
        std::cerr << "nubuck-operators: mesh folder '" << meshFolder.string()
                  << "' is not a directory\n";
        return 2;
    }
    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);

    nb::Session session = nb::Session::connect(options);
    nb::ops::OperatorHost host(session);
    host.addBuiltinOperators(meshFolder);
    const auto code =
        host.run(gStop, stay ? std::nullopt : std::optional(std::chrono::milliseconds(10000)));
    session.close();
    return code;
}
