// nubuck-replay: sends a recording (NUBUCK_RECORD=<file> when a client ran, see
// nb/recording.h) to a viewer again, as the recorded client did.
//
//   nubuck-replay FILE [--speed X | --instant] [--no-steps] [--viewer ENDPOINT] [--stay]
//   nubuck-replay FILE --video OUT.mp4|OUT.webm [--size WxH] [--fps N]
//
// --speed 2 plays twice as fast, --instant as fast as the viewer takes it; --no-steps
// leaves out the step checkpoints instead of waiting at them again; --stay keeps the
// replayed entities in the viewer until it closes (by default they stay there too, marked
// as of a disconnected client, once nubuck-replay exits).
//
// --video renders the recording into a video file instead, offline and without a display:
// the viewer (`nubuck --headless --video`, found through NUBUCK_VIEWER_BINARY or beside
// this program) plays it by the video's frame clock and checks the video arguments before
// any work.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "nb/nb.h"

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: nubuck-replay FILE [--speed X | --instant] [--no-steps] "
                 "[--viewer ENDPOINT] [--stay]\n"
                 "       nubuck-replay FILE --video OUT.mp4|OUT.webm [--size WxH] [--fps N]\n"
                 "\n"
                 "--video renders the recording into a video file (.mp4: H.264, .webm: VP9)\n"
                 "offline, without a display, frame i at i/fps after the first message, by\n"
                 "'nubuck --headless --video' ($NUBUCK_VIEWER_BINARY, else nubuck beside this\n"
                 "program); --size (even, default 1280x960) and --fps (1..240, default 30).\n");
    return 2;
}

// The viewer binary: $NUBUCK_VIEWER_BINARY, else `nubuck` beside this program.
std::string viewerBinary() {
    if (const char* env = std::getenv("NUBUCK_VIEWER_BINARY"); env && *env)
        return env;
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : (self.parent_path() / "nubuck").string();
}

// Hands the recording to `nubuck --headless --video`, which takes over this process (its
// progress, messages and exit code are this program's).
int renderVideo(const std::string& file, const std::vector<std::string>& videoArguments) {
    const std::string viewer = viewerBinary();
    if (viewer.empty() || ::access(viewer.c_str(), X_OK) != 0) {
        std::fprintf(stderr,
                     "nubuck-replay: --video needs the viewer 'nubuck' (%s not found or not "
                     "executable); set NUBUCK_VIEWER_BINARY to its path\n",
                     viewer.empty() ? "nubuck beside nubuck-replay" : viewer.c_str());
        return 1;
    }
    std::vector<std::string> arguments{viewer, "--headless"};
    arguments.insert(arguments.end(), videoArguments.begin(), videoArguments.end());
    arguments.push_back(file);
    std::vector<char*> argv;
    for (std::string& a : arguments)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(viewer.c_str(), argv.data());
    std::fprintf(stderr, "nubuck-replay: cannot run %s: %s\n", viewer.c_str(),
                 std::strerror(errno));
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    std::string file, endpoint;
    nb::ReplayOptions options;
    bool stay = false;
    std::vector<std::string> videoArguments;  // --video, --size, --fps for the viewer
    bool live = false;                        // an option of a replay into a viewer
    bool video = false;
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
            live = true;
        } else if (arg == "--instant") {
            options.speed = 0.0;
            live = true;
        } else if (arg == "--no-steps") {
            options.steps = false;
            live = true;
        } else if (arg == "--viewer" && hasValue) {
            endpoint = argv[++i];
            live = true;
        } else if (arg == "--stay") {
            stay = true;
            live = true;
        } else if ((arg == "--video" || arg == "--size" || arg == "--fps") && hasValue) {
            video = video || arg == "--video";
            videoArguments.push_back(arg);
            videoArguments.push_back(argv[++i]);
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
    if (!videoArguments.empty() && !video) {
        std::fprintf(stderr, "nubuck-replay: --size and --fps are options of --video\n");
        return 2;
    }
    if (video && live) {
        std::fprintf(stderr,
                     "nubuck-replay: --video renders offline: --speed, --instant, "
                     "--no-steps, --viewer and --stay do not apply\n");
        return 2;
    }
    if (video) {
        return renderVideo(file, videoArguments);
    }
    const nb::Result<std::string> name = nb::tryRecordingClientName(file);
    if (!name) {
        std::fprintf(stderr, "nubuck-replay: %s\n", name.error().message.c_str());
        return 1;
    }
    nb::ConnectOptions connect;
    connect.endpoint = endpoint;
    connect.clientName = name.value();
    // Never record the replay itself (it could be the very file being read).
    connect.recordFromEnvironment = false;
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
