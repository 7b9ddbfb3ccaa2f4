// nubuck-replay: sends a recording (NUBUCK_RECORD=<file> when a client ran, see
// nb/recording.h) to a viewer again, as the recorded client did.
//
//   nubuck-replay FILE [--speed X | --instant] [--no-steps] [--viewer ENDPOINT] [--stay]
//
// --speed 2 plays twice as fast, --instant as fast as the viewer takes it; --no-steps
// leaves out the step checkpoints instead of waiting at them again; --stay keeps the
// replayed entities in the viewer until it closes (by default they stay there too, marked
// as of a disconnected client, once nubuck-replay exits).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "nb/nb.h"

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: nubuck-replay FILE [--speed X | --instant] [--no-steps] "
                 "[--viewer ENDPOINT] [--stay]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string file, endpoint;
    nb::ReplayOptions options;
    bool stay = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--speed" && hasValue) {
            char* end = nullptr;
            options.speed = std::strtod(argv[++i], &end);
            if (end == argv[i] || *end != '\0' || !(options.speed > 0.0)) {
                std::fprintf(stderr, "nubuck-replay: --speed wants a positive number\n");
                return 2;
            }
        } else if (arg == "--instant") {
            options.speed = 0.0;
        } else if (arg == "--no-steps") {
            options.steps = false;
        } else if (arg == "--viewer" && hasValue) {
            endpoint = argv[++i];
        } else if (arg == "--stay") {
            stay = true;
        } else if (arg == "--help" || arg == "-h") {
            usage();
            return 0;
        } else if (file.empty() && !arg.empty() && arg[0] != '-') {
            file = arg;
        } else {
            return usage();
        }
    }
    if (file.empty()) {
        return usage();
    }
    const nb::Result<std::string> name = nb::recordingClientName(file);
    if (!name) {
        std::fprintf(stderr, "nubuck-replay: %s\n", name.error().message.c_str());
        return 1;
    }
    nb::ConnectOptions connect;
    connect.endpoint = endpoint;
    connect.clientName = name.value();
    // Never record the replay itself (it could be the very file being read).
    ::unsetenv("NUBUCK_RECORD");
    nb::Result<nb::Session> session = nb::Session::tryConnect(connect);
    if (!session) {
        std::fprintf(stderr, "nubuck-replay: %s\n", session.error().message.c_str());
        return 1;
    }
    const nb::Result<nb::ReplayStats> stats = session.value().tryReplay(file, options);
    if (!stats) {
        std::fprintf(stderr, "nubuck-replay: %s\n", stats.error().message.c_str());
        return 1;
    }
    std::printf("nubuck-replay: %zu messages of %.1f s from %s (%s)%s\n", stats->messages,
                stats->recordedSeconds, file.c_str(), name.value().c_str(),
                stats->aborted ? ", aborted at a checkpoint" : "");
    while (stay && session.value().isConnected()) {
        session.value().processEvents(std::chrono::milliseconds{200});
    }
    return 0;
}
