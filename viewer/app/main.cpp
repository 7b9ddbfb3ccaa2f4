// nubuck: the viewer process. Parses the command line, creates the host (the part that
// shows or renders the world) and runs the viewer core in the Qt event loop.

#include <QApplication>
#include <QCoreApplication>
#include <QFile>
#include <QGuiApplication>
#include <QSocketNotifier>
#include <QTimer>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/auxv.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <unistd.h>

#include "viewer/app/operator_host_process.h"
#include "viewer/core/lecture_keys.h"
#include "viewer/core/viewer_core.h"
#include "viewer/headless/headless_host.h"
#include "viewer/headless/recording_video.h"
#include "viewer/ui/main_window.h"
#include "viewer/video/video_options.h"
#include "viewer/web/lecture_web_server.h"

// The project version (CMakeLists.txt), the one the packages and the docs show.
#ifndef NUBUCK_VERSION
#error "NUBUCK_VERSION must be defined by the build (viewer/app/CMakeLists.txt)"
#endif

namespace nb::viewer {

namespace {

// Exit codes (also in --help).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

const char* const kUsage =
    "Usage: nubuck [options] [RECORDING] [MESH-FILE...]\n"
    "       nubuck --headless --video <file.mp4|file.webm> [--size WxH] [--fps N] RECORDING\n"
    "\n"
    "A RECORDING (NUBUCK_RECORD=run.nbrec of a client) opens in the window's timeline: its\n"
    "run, step by step, to go through back and forth. Each MESH-FILE (.obj .off .ply .geom)\n"
    "opens in a new mesh, as File > Open does.\n"
    "\n"
    "The Nubuck viewer: shows the meshes, animations and panels that algorithm clients\n"
    "send over ZeroMQ (protocol nubuck.v1).\n"
    "\n"
    "Options:\n"
    "  --listen <endpoint>      endpoint clients connect to (default tcp://127.0.0.1:47800;\n"
    "                           ipc://<path> works too). Beyond loopback it is encrypted\n"
    "                           (CURVE): clients need NUBUCK_VIEWER_KEY, which the log shows\n"
    "  --listen-key <file>      the key pair of an encrypted client endpoint (default: a\n"
    "                           fresh one per run; make one with --gen-key)\n"
    "  --headless               no window; run without a display\n"
    "  --no-render              with --headless: no renderer either (the world, queries and\n"
    "                           lectures only; screenshots answer with an error)\n"
    "  --screenshot <file.png>  render the world to <file.png> once a client has synced\n"
    "                           (after its SyncQuery), then exit; <file.svg>: an SVG\n"
    "                           drawing of the view, hidden lines removed\n"
    "  --size <W>x<H>           screenshot or video size in pixels (default 1280x960)\n"
    "  --video <file>           render the recording RECORDING (NUBUCK_RECORD=...) into a\n"
    "                           video offline, frame i at i/fps, then exit; .mp4: H.264,\n"
    "                           .webm: VP9 (the size must be even); needs no display\n"
    "  --fps <N>                the video's frame rate, 1..240 (default 30)\n"
    "  --timeout <seconds>      stop after this long; with --screenshot, fail (exit 1)\n"
    "                           when no client has synced by then\n"
    "  --no-operators           do not start the built-in operator host (nubuck-operators)\n"
    "  --grid                   draw the ground grid and the axes (the console's r_grid 1);\n"
    "                           headless: in every screenshot\n"
    "  --msaa <N>               multisampling of the view, screenshots and videos: N samples\n"
    "                           per pixel, 0 (off), 2, 4 (default), 8 or 16 (the console's\n"
    "                           r_msaa); at most what the GL offers\n"
    "  --quiet                  do not echo the log to standard error\n"
    "  --history-mib <N>        memory the timeline's history may hold (default 1024; the\n"
    "                           oldest steps go beyond it); 0 keeps no history\n"
    "  --reset-settings         forget the window's saved size, docks, console variables and\n"
    "                           recent files (kept in ~/.config/nubuck/nubuck.ini) and start\n"
    "                           from the defaults\n"
    "  --token <secret>         welcome only clients that send this access token (their\n"
    "                           NUBUCK_TOKEN); default: $NUBUCK_TOKEN, else anyone\n"
    "\n"
    "Lectures (a presenter's world shown live on students' viewers, CURVE-encrypted):\n"
    "  --lecture <tcp://HOST:PORT>  publish this viewer's world, camera and pointer as a\n"
    "                           lecture on PORT (snapshots on PORT + 1); the log shows the\n"
    "                           line students join with\n"
    "  --lecture-key <file>     the presenter's key pair (default: a fresh one per run)\n"
    "  --allow <file>           student public keys allowed to join, one per line; re-read\n"
    "                           when it changes\n"
    "  --no-secret              only students in --allow may join (no shared lecture secret)\n"
    "  --join <address>         show a lecture: tcp://HOST:PORT?key=<presenter key>\n"
    "                           [&secret=<lecture secret>], as the presenter's log prints it\n"
    "  --key <file>             this student's key pair (for a presenter's --allow list)\n"
    "  --gen-key <file>         write a new key pair to <file>, print its public key, exit\n"
    "  --web <[HOST:]PORT>      also serve the lecture to browsers: a page and a WebSocket\n"
    "                           on PORT (HOST default 0.0.0.0); the log shows the link\n"
    "  --web-cert <file>        with --web-key: HTTPS (PEM certificate and private key);\n"
    "  --web-key <file>         needed to serve browsers beyond this machine, unless\n"
    "  --web-insecure           plain HTTP is allowed explicitly (the lecture unencrypted)\n"
    "  --lecture-trace <file>   write each lecture update's number and the monotonic clock\n"
    "                           (ns) when it was published (--lecture) or applied (--join)\n"
    "\n"
    "  --help                   show this text and exit\n"
    "  --version                show the version and exit\n"
    "\n"
    "Exit status:\n"
    "  0  normal end (SIGINT/SIGTERM, or the screenshot or video was written)\n"
    "  1  failure (cannot listen on the endpoint, the screenshot failed or --timeout\n"
    "     passed before a client synced, the recording or the video failed)\n"
    "  2  invalid command line\n";

struct Options {
    std::string listen = "tcp://127.0.0.1:47800";
    bool headless = false;
    bool noRender = false;
    std::string screenshotPath;
    double timeoutSeconds = 0;  // 0: none
    std::size_t historyBytes = std::size_t(1) << 30;
    std::uint32_t width = 1280;
    std::uint32_t height = 960;
    bool operators = true;
    bool quiet = false;
    bool grid = false;
    int msaa = -1;  // -1: the default (4), or the window's saved r_msaa
    std::string token;
    std::string lecture;
    std::string lectureKey;
    std::string allow;
    bool noSecret = false;
    std::string join;
    std::string studentKey;
    std::string lectureTrace;
    std::string listenKey;
    std::string web;
    std::string webCert;
    std::string webKey;
    bool webInsecure = false;
    bool resetSettings = false;
    std::string videoPath;
    int fps = 30;
    std::string recordingPath;           // the .nbrec argument (with --video: the one argument)
    std::vector<std::string> meshPaths;  // the other arguments: mesh files to open
};

bool parseSize(const std::string& text, std::uint32_t& w, std::uint32_t& h) {
    unsigned long a = 0, b = 0;
    char x = 0;
    char rest = 0;
    if (std::sscanf(text.c_str(), "%lu%c%lu%c", &a, &x, &b, &rest) != 3 || (x != 'x' && x != 'X')) {
        return false;
    }
    if (a == 0 || b == 0 || a > 32768 || b > 32768)
        return false;
    w = std::uint32_t(a);
    h = std::uint32_t(b);
    return true;
}

// Returns -1 to go on, otherwise the exit code.
int parseArguments(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "nubuck: %s needs a value\n%s", name, kUsage);
                return nullptr;
            }
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return kExitOk;
        } else if (arg == "--version") {
            std::printf("nubuck %s (protocol nubuck.v1)\n", NUBUCK_VERSION);
            return kExitOk;
        } else if (arg == "--listen") {
            const char* v = value("--listen");
            if (!v)
                return kExitUsage;
            o.listen = v;
        } else if (arg == "--headless") {
            o.headless = true;
        } else if (arg == "--no-render") {
            o.noRender = true;
        } else if (arg == "--screenshot") {
            const char* v = value("--screenshot");
            if (!v)
                return kExitUsage;
            o.screenshotPath = v;
        } else if (arg == "--history-mib") {
            const char* v = value("--history-mib");
            if (!v)
                return kExitUsage;
            char* end = nullptr;
            const long long mib = std::strtoll(v, &end, 10);
            if (end == v || *end != '\0' || mib < 0 || mib > (1ll << 20)) {
                std::fprintf(stderr,
                             "nubuck: --history-mib wants a number of MiB from 0 to 1048576, "
                             "not '%s'\n",
                             v);
                return kExitUsage;
            }
            o.historyBytes = std::size_t(mib) << 20;
        } else if (arg == "--timeout") {
            const char* v = value("--timeout");
            if (!v)
                return kExitUsage;
            char* end = nullptr;
            o.timeoutSeconds = std::strtod(v, &end);
            if (end == v || *end != '\0' || !(o.timeoutSeconds > 0) || o.timeoutSeconds > 1e6) {
                std::fprintf(stderr, "nubuck: --timeout wants a number of seconds > 0, not '%s'\n",
                             v);
                return kExitUsage;
            }
        } else if (arg == "--size") {
            const char* v = value("--size");
            if (!v)
                return kExitUsage;
            if (!parseSize(v, o.width, o.height)) {
                std::fprintf(stderr, "nubuck: --size wants <W>x<H> (1..32768), got '%s'\n", v);
                return kExitUsage;
            }
        } else if (arg == "--no-operators") {
            o.operators = false;
        } else if (arg == "--grid") {
            o.grid = true;
        } else if (arg == "--msaa") {
            const char* v = value("--msaa");
            if (!v)
                return kExitUsage;
            const std::string_view n(v);
            if (n != "0" && n != "2" && n != "4" && n != "8" && n != "16") {
                std::fprintf(stderr,
                             "nubuck: --msaa wants the samples per pixel: 0 (off), 2, 4, 8 or 16, "
                             "not '%s'\n",
                             v);
                return kExitUsage;
            }
            o.msaa = std::atoi(v);
        } else if (arg == "--quiet") {
            o.quiet = true;
        } else if (arg == "--token") {
            const char* v = value("--token");
            if (!v)
                return kExitUsage;
            o.token = v;
        } else if (arg == "--lecture" || arg == "--lecture-key" || arg == "--allow" ||
                   arg == "--join" || arg == "--key" || arg == "--gen-key" ||
                   arg == "--listen-key" || arg == "--web" || arg == "--web-cert" ||
                   arg == "--web-key" || arg == "--video" || arg == "--lecture-trace") {
            const char* v = value(arg.c_str());
            if (!v)
                return kExitUsage;
            if (arg == "--gen-key") {
                std::string error;
                const CurveKeyPair keys = generateCurveKeyPair();
                if (!writeKeyFile(v, keys, &error)) {
                    std::fprintf(stderr, "nubuck: %s\n", error.c_str());
                    return kExitFailure;
                }
                std::printf("%s\n", keys.publicKey.c_str());
                return kExitOk;
            }
            std::string& target = arg == "--lecture"         ? o.lecture
                                  : arg == "--lecture-key"   ? o.lectureKey
                                  : arg == "--allow"         ? o.allow
                                  : arg == "--join"          ? o.join
                                  : arg == "--listen-key"    ? o.listenKey
                                  : arg == "--web"           ? o.web
                                  : arg == "--web-cert"      ? o.webCert
                                  : arg == "--web-key"       ? o.webKey
                                  : arg == "--video"         ? o.videoPath
                                  : arg == "--lecture-trace" ? o.lectureTrace
                                                             : o.studentKey;
            target = v;
        } else if (arg == "--no-secret") {
            o.noSecret = true;
        } else if (arg == "--web-insecure") {
            o.webInsecure = true;
        } else if (arg == "--reset-settings") {
            o.resetSettings = true;
        } else if (arg == "--fps") {
            const char* v = value("--fps");
            if (!v)
                return kExitUsage;
            char* end = nullptr;
            const long fps = std::strtol(v, &end, 10);
            if (end == v || *end != '\0' || fps < video::VideoOptions::kMinFps ||
                fps > video::VideoOptions::kMaxFps) {
                std::fprintf(stderr,
                             "nubuck: --fps wants a whole number of frames per second, "
                             "%d..%d, not '%s'\n",
                             video::VideoOptions::kMinFps, video::VideoOptions::kMaxFps, v);
                return kExitUsage;
            }
            o.fps = int(fps);
        } else if (!arg.empty() && arg[0] != '-' && arg.ends_with(".nbrec") &&
                   o.recordingPath.empty()) {
            o.recordingPath = arg;
        } else if (!arg.empty() && arg[0] != '-') {
            o.meshPaths.push_back(arg);
        } else {
            std::fprintf(stderr, "nubuck: unknown option '%s'\n%s", arg.c_str(), kUsage);
            return kExitUsage;
        }
    }
    return -1;
}

// The host of the plain core: no window and no renderer. Screenshots and the camera
// answer with the ViewerHost defaults (an error naming the missing renderer).
class CoreOnlyHost final : public ViewerHost {};

// Everything the process does around the chosen host: echoing the log, the screenshot
// of --screenshot after a client's sync. Forwards every call to the inner host.
class ProcessHost final : public ViewerHost {
public:
    ProcessHost(ViewerHost& inner, const Options& options) : _inner(inner), _options(options) {}

    void worldChanged() override { _inner.worldChanged(); }
    void logAppended(const LogEntry& entry) override {
        if (!_options.quiet) {
            std::fprintf(stderr, "nubuck: [%s] %s: %s\n", logLevelName(entry.level),
                         entry.source.c_str(), entry.text.c_str());
        }
        _inner.logAppended(entry);
    }
    void operatorsChanged() override { _inner.operatorsChanged(); }
    void panelChanged(OperatorKey op) override { _inner.panelChanged(op); }
    void widgetUpdated(const WidgetUpdate& update) override { _inner.widgetUpdated(update); }
    void connectionsChanged() override { _inner.connectionsChanged(); }
    bool stepCheckpointReached(const StepCheckpointInfo& c) override {
        return _inner.stepCheckpointReached(c);
    }
    void vertexEditorChanged(const VertexEditorSpec& e) override { _inner.vertexEditorChanged(e); }
    void clientDisconnected(SessionId s) override { _inner.clientDisconnected(s); }
    ScreenshotResult takeScreenshot(const ScreenshotRequest& r) override {
        return _inner.takeScreenshot(r);
    }
    VideoResult saveVideo(const VideoRequest& r, History& h) override {
        return _inner.saveVideo(r, h);
    }
    std::optional<CameraState> camera() const override { return _inner.camera(); }
    std::string setCamera(const CameraState& c, bool frame) override {
        return _inner.setCamera(c, frame);
    }

    void clientSynced(SessionId session) override {
        _inner.clientSynced(session);
        if (_options.screenshotPath.empty() || _screenshotTaken)
            return;
        _screenshotTaken = true;
        // Leave the frame handler first: the screenshot may render for a while.
        QTimer::singleShot(0, [this] {
            const std::string& path = _options.screenshotPath;
            const bool svg = path.size() >= 4 && path.compare(path.size() - 4, 4, ".svg") == 0;
            ScreenshotRequest request{_options.width, _options.height, path, false,
                                      svg ? ImageFormat::Svg : ImageFormat::Png};
            const ScreenshotResult result = _inner.takeScreenshot(request);
            if (!result.error.empty()) {
                std::fprintf(stderr, "nubuck: screenshot failed: %s\n", result.error.c_str());
                QCoreApplication::exit(kExitFailure);
                return;
            }
            if (!_options.quiet) {
                std::fprintf(stderr, "nubuck: wrote %s (%ux%u)\n", _options.screenshotPath.c_str(),
                             result.width, result.height);
            }
            QCoreApplication::exit(kExitOk);
        });
    }

    // Set once a client synced and --screenshot's image is being (or was) taken.
    bool screenshotStarted() const { return _screenshotTaken; }

private:
    ViewerHost& _inner;
    const Options& _options;
    bool _screenshotTaken = false;
};

// The application object and the host that shows or renders the world.
struct HostSetup {
    std::unique_ptr<QCoreApplication> app;
    std::unique_ptr<ViewerHost> host;
};

// The one place that decides how the world is shown: a window (QApplication + main
// window host), or with --headless an EGL host that renders screenshots without any
// display. When headless GL is unavailable the plain core still serves clients, and
// screenshot queries answer with an error naming the reason.
HostSetup createHost(int& argc, char** argv, const Options& options, ViewerCore& core) {
    HostSetup setup;
    if (options.headless && options.noRender) {
        setup.app = std::make_unique<QCoreApplication>(argc, argv);
        setup.host = std::make_unique<CoreOnlyHost>();
        return setup;
    }
    if (options.headless) {
        // Qt's offscreen platform needs no display and gives the fonts of the text
        // labels; the GL context comes from EGL (see HeadlessHost).
        qputenv("QT_QPA_PLATFORM", "offscreen");
        setup.app = std::make_unique<QGuiApplication>(argc, argv);
        std::string error;
        headless::HeadlessHostOptions hostOptions;
        hostOptions.grid = options.grid;
        if (options.msaa >= 0)
            hostOptions.samples = options.msaa;
        setup.host = headless::HeadlessHost::create(core.world(), hostOptions, error);
        if (!setup.host) {
            std::fprintf(
                stderr, "nubuck: headless rendering unavailable (%s); serving clients without it\n",
                error.c_str());
            setup.host = std::make_unique<CoreOnlyHost>();
        }
        return setup;
    }
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) {
        std::fprintf(
            stderr, "nubuck: no display (DISPLAY is not set); use --headless to run without one\n");
        return setup;
    }
    setup.app = std::make_unique<QApplication>(argc, argv);
    ui::MainWindowOptions windowOptions;
    windowOptions.settingsPath = ui::defaultSettingsPath();
    windowOptions.recordingToOpen = QString::fromStdString(options.recordingPath);
    for (const std::string& path : options.meshPaths)
        windowOptions.filesToOpen << QString::fromStdString(path);
    auto window = std::make_unique<ui::MainWindow>(core, windowOptions);
    if (options.grid)
        window->configVariables().set("r_grid", "1");  // over the saved settings
    if (options.msaa >= 0)
        window->configVariables().set("r_msaa", std::to_string(options.msaa));
    if (!window->restoredGeometry())
        window->resize(1280, 860);
    window->show();
    setup.host = std::move(window);
    return setup;
}

// Signals arrive on a pipe that the event loop watches, so the handler itself only
// writes one byte (async-signal-safe) and shutdown runs in the normal loop.
int gSignalPipe[2] = {-1, -1};

void onSignal(int) {
    const char byte = 1;
    [[maybe_unused]] const auto n = ::write(gSignalPipe[1], &byte, 1);
}

// Memory settings for big meshes, made before any thread or GL context exists.
// - glibc raises its mmap threshold each time a large mapped block is freed, so the
//   renderer's per-frame temporaries of a million-triangle mesh (tens of MB) soon come
//   from the heap and stay resident after they are freed (about 40 B per triangle from
//   the second frame on). A fixed threshold keeps large blocks mapped: freed, they go back.
// - Mesa's software rasterizer (llvmpipe, when there is no GPU) keeps its binned triangles
//   per rasterizer thread resident after a frame, over 200 B per drawn triangle; on one
//   thread it frees them, and on two cores a frame took as long (0.19 s vs 0.20 s).
//   GPU drivers ignore the variable, and a user's own LP_NUM_THREADS wins.
void configureMemory() {
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 256 * 1024);
#endif
    setenv("LP_NUM_THREADS", "0", 0);
}

// Big meshes are hundreds of MB of freshly touched memory, and with 4 KiB pages every
// first touch is a page fault: on virtual machines 10 us or more each, a large part of
// loading a million-triangle graph. Where the kernel gives transparent huge pages to the
// memory a program asks for ("madvise" mode, the common default), glibc asks for them
// when its `glibc.malloc.hugetlb` tunable is 1, but reads tunables only at start. With
// NUBUCK_HUGE_PAGES=1 the viewer therefore starts itself once more with the tunable
// added to GLIBC_TUNABLES (which the operator host it launches inherits): a 1M-vertex,
// 2M-face graph then loaded in 3.3 s instead of 4.4 s on a VM, but the resident size
// after the load varied more (126-164 instead of 127-140 B per triangle), so it is not
// the default. The restarted viewer finds NUBUCK_HUGE_PAGES=restarted, so it never
// restarts twice; skipped also when GLIBC_TUNABLES already names the tunable, where the
// kernel's mode is not "madvise", and in secure execution (glibc then ignores
// tunables). If the restart fails, the viewer runs on as it is.
void useHugePages(char** argv) {
#ifdef __GLIBC__
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    const char* wanted = std::getenv("NUBUCK_HUGE_PAGES");
    if (wanted == nullptr || std::strcmp(wanted, "1") != 0 || getauxval(AT_SECURE) != 0 ||
        (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr)) {
        return;
    }
    char mode[128] = {};
    if (FILE* f = std::fopen("/sys/kernel/mm/transparent_hugepage/enabled", "r")) {
        const std::size_t n = std::fread(mode, 1, sizeof mode - 1, f);
        mode[n] = '\0';
        std::fclose(f);
    }
    if (std::strstr(mode, "[madvise]") == nullptr) {
        return;  // "always" needs no asking, "never" gives nothing
    }
    std::string value = "glibc.malloc.hugetlb=1";
    if (tunables != nullptr && *tunables != '\0') {
        value = std::string(tunables) + ":" + value;
    }
    setenv("GLIBC_TUNABLES", value.c_str(), 1);
    setenv("NUBUCK_HUGE_PAGES", "restarted", 1);
    ::execv("/proc/self/exe", argv);
    setenv("NUBUCK_HUGE_PAGES", "1", 1);
    // Still here: the restart failed; go on with small pages.
#endif
}

// Whether clients reach `endpoint` only from this machine (ipc, inproc, tcp on loopback).
bool isLoopback(const std::string& endpoint) {
    if (endpoint.rfind("tcp://", 0) != 0) {
        return endpoint.rfind("ipc://", 0) == 0 || endpoint.rfind("inproc://", 0) == 0;
    }
    const std::string host = endpoint.substr(6, endpoint.rfind(':') - 6);
    return host.rfind("127.", 0) == 0 || host == "localhost" || host == "[::1]" || host == "lo";
}

// A client endpoint beyond loopback is encrypted: access tokens and geometry never cross
// a network in plain text. False (with a message) on a bad key file.
bool configureClientEncryption(const Options& options, ViewerCoreOptions& core) {
    if (isLoopback(options.listen)) {
        return true;
    }
    CurveKeyPair keys = generateCurveKeyPair();
    if (!options.listenKey.empty()) {
        std::string error;
        auto read = readKeyFile(options.listenKey, &error);
        if (!read) {
            std::fprintf(stderr, "nubuck: %s\n", error.c_str());
            return false;
        }
        keys = *read;
    }
    core.curveSecretKey = keys.secretKey;
    // The built-in operator host (a child process) connects with the key too.
    ::setenv("NUBUCK_VIEWER_KEY", hexOfCurveKey(keys.publicKey).c_str(), 1);
    std::fprintf(stderr,
                 "nubuck: %s is beyond loopback, so it is encrypted: clients connect with "
                 "NUBUCK_VIEWER_KEY=%s\n",
                 options.listen.c_str(), hexOfCurveKey(keys.publicKey).c_str());
    return true;
}

// --web: browsers watch the lecture this viewer presents. False (with a message) when the
// server cannot start.
bool startWeb(const Options& options, ViewerCore& core, std::unique_ptr<LectureWebServer>& web) {
    std::string error;
    const auto lecture = parseJoinAddress(core.lectureJoinLine(), &error);
    LectureGuard* guard = core.lectureGuard();
    if (!lecture || !guard) {
        std::fprintf(stderr, "nubuck: --web: the lecture did not start\n");
        return false;
    }
    LectureWebOptions webOptions = lectureWebOptions(*lecture, *guard);
    webOptions.listen = options.web;
    webOptions.certificatePath = options.webCert;
    webOptions.privateKeyPath = options.webKey;
    webOptions.insecure = options.webInsecure;
    web = std::make_unique<LectureWebServer>(webOptions);
    if (const Result<> started = web->start(); !started) {
        std::fprintf(stderr, "nubuck: --web: %s\n", started.error().c_str());
        web.reset();
        return false;
    }
    for (std::string& line : web->takeLog())
        core.logMessage(LogLevel::Warning, std::move(line));
    core.logMessage(LogLevel::Info,
                    "browsers watch the lecture at " + web->studentLink(lecture->secret));
    return true;
}

// --lecture / --join into the core's options; false (with a message) on bad keys.
bool configureLecture(Options& options, ViewerCoreOptions& core) {
    std::string error;
    if (!options.lecture.empty() && !options.join.empty()) {
        std::fprintf(stderr, "nubuck: --lecture and --join exclude each other\n");
        return false;
    }
    if (!options.lecture.empty()) {
        LectureOptions lecture;
        lecture.endpoint = options.lecture;
        lecture.allowlistPath = options.allow;
        lecture.useSecret = !options.noSecret;
        if (options.noSecret && options.allow.empty()) {
            std::fprintf(stderr, "nubuck: --no-secret needs --allow <file> of student keys\n");
            return false;
        }
        if (!options.lectureKey.empty()) {
            auto keys = readKeyFile(options.lectureKey, &error);
            if (!keys) {
                std::fprintf(stderr, "nubuck: %s\n", error.c_str());
                return false;
            }
            lecture.keys = *keys;
        }
        lecture.tracePath = options.lectureTrace;
        core.lecture = lecture;
    }
    if (!options.join.empty()) {
        JoinOptions join;
        auto address = parseJoinAddress(options.join, &error);
        if (!address) {
            std::fprintf(stderr, "nubuck: %s\n", error.c_str());
            return false;
        }
        if (address->serverKey.empty()) {
            std::fprintf(stderr,
                         "nubuck: the lecture address needs the presenter's key (?key=...)\n");
            return false;
        }
        join.address = *address;
        if (!options.studentKey.empty()) {
            auto keys = readKeyFile(options.studentKey, &error);
            if (!keys) {
                std::fprintf(stderr, "nubuck: %s\n", error.c_str());
                return false;
            }
            join.keys = *keys;
        }
        join.tracePath = options.lectureTrace;
        core.join = join;
        options.operators = false;  // a student's world is the presenter's: nothing to operate
    }
    return true;
}

// --video: the recording rendered offline into a video file, then exit. Every argument is
// checked before anything is read or rendered.
int runVideo(int& argc, char** argv, const Options& options) {
    headless::RecordingVideoOptions job;
    job.recordingPath = options.recordingPath;
    job.video.path = options.videoPath;
    job.video.widthPx = int(options.width);
    job.video.heightPx = int(options.height);
    job.video.fps = options.fps;
    if (options.msaa >= 0)
        job.samples = options.msaa;
    std::string error;
    if (options.recordingPath.empty()) {
        std::fprintf(stderr,
                     "nubuck: --video needs the recording to render (nubuck --video "
                     "out.mp4 run.nbrec)\n");
        return kExitUsage;
    }
    if (!options.screenshotPath.empty()) {
        std::fprintf(stderr, "nubuck: --video and --screenshot exclude each other\n");
        return kExitUsage;
    }
    if (!job.video.validate(error)) {
        std::fprintf(stderr, "nubuck: --video: %s\n", error.c_str());
        return kExitUsage;
    }
    // Qt's offscreen platform gives the fonts of text labels; GL comes from EGL.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    if (!options.quiet) {
        job.progress = [fps = options.fps](std::int64_t done, std::int64_t total) {
            // About once per second of video, and at the end.
            if (done % fps == 0 || done == total)
                std::fprintf(stderr, "nubuck: video frame %lld/%lld\n", (long long)done,
                             (long long)total);
            return true;
        };
    }
    headless::RecordingVideoStats stats;
    if (!headless::renderRecordingVideo(job, stats, error)) {
        std::fprintf(stderr, "nubuck: video failed: %s\n", error.c_str());
        return kExitFailure;
    }
    std::fprintf(
        stderr, "nubuck: wrote %s (%lld frames, %dx%d, %d fps, %.3f s of '%s', %zu messages)\n",
        options.videoPath.c_str(), (long long)stats.frames, job.video.widthPx, job.video.heightPx,
        job.video.fps, stats.durationSecs, stats.clientName.c_str(), stats.messages);
    return kExitOk;
}

// The options that only the window takes (mesh files, a recording): -1 when they fit.
int checkWindowOptions(const Options& options) {
    if (!options.meshPaths.empty() && (options.headless || !options.operators)) {
        std::fprintf(stderr,
                     "nubuck: mesh files (%s) open in the window, loaded by the operator host; "
                     "not with --headless or --no-operators\n%s",
                     options.meshPaths.front().c_str(), kUsage);
        return kExitUsage;
    }
    if (!options.recordingPath.empty() && options.headless) {
        std::fprintf(stderr,
                     "nubuck: a recording opens in the window's timeline; headless it is "
                     "rendered with --video (got '%s')\n%s",
                     options.recordingPath.c_str(), kUsage);
        return kExitUsage;
    }
    return -1;
}

// Removes the saved window settings (--reset-settings).
bool resetSettings() {
    const QString settings = ui::defaultSettingsPath();
    if (QFile::exists(settings) && !QFile::remove(settings)) {
        std::fprintf(stderr, "nubuck: cannot remove the settings %s\n",
                     settings.toLocal8Bit().constData());
        return false;
    }
    std::fprintf(stderr, "nubuck: settings reset (%s)\n", settings.toLocal8Bit().constData());
    return true;
}

// The core's endpoint, token, history, lecture and client encryption from the options.
bool configureCore(Options& options, ViewerCoreOptions& coreOptions) {
    coreOptions.endpoint = options.listen;
    if (options.token.empty()) {
        if (const char* env = std::getenv("NUBUCK_TOKEN"); env != nullptr) {
            options.token = env;
        }
    } else {
        // The built-in operator host (a child process) connects with the same token.
        ::setenv("NUBUCK_TOKEN", options.token.c_str(), 1);
    }
    coreOptions.accessToken = options.token;
    coreOptions.historyBytes = options.historyBytes;
    if (!configureLecture(options, coreOptions) ||
        !configureClientEncryption(options, coreOptions)) {
        return false;
    }
    if (!options.web.empty() && options.lecture.empty()) {
        std::fprintf(stderr, "nubuck: --web serves a lecture: it needs --lecture\n");
        return false;
    }
    return true;
}

// SIGINT and SIGTERM end the event loop through a pipe (the handler only writes a byte).
bool installSignalPipe() {
    if (::pipe(gSignalPipe) != 0) {
        std::fprintf(stderr, "nubuck: cannot create the signal pipe: %s\n", std::strerror(errno));
        return false;
    }
    ::fcntl(gSignalPipe[0], F_SETFD, FD_CLOEXEC);
    ::fcntl(gSignalPipe[1], F_SETFD, FD_CLOEXEC);
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
    return true;
}

// --timeout: the run ends (or fails for want of a screenshot) after that many seconds.
void armTimeout(const Options& options, ProcessHost& host) {
    if (options.timeoutSeconds > 0) {
        QTimer::singleShot(int(options.timeoutSeconds * 1000), [&options, &host] {
            if (host.screenshotStarted())
                return;  // it ends the run itself
            if (options.screenshotPath.empty()) {
                QCoreApplication::exit(kExitOk);
                return;
            }
            std::fprintf(stderr,
                         "nubuck: no client synced within --timeout %g s: no screenshot written to "
                         "%s\n",
                         options.timeoutSeconds, options.screenshotPath.c_str());
            QCoreApplication::exit(kExitFailure);
        });
    }
}

int run(int argc, char** argv) {
    useHugePages(argv);
    configureMemory();
    Options options;
    if (const int code = parseArguments(argc, argv, options); code >= 0) {
        return code;
    }
    if (!options.videoPath.empty()) {
        if (!options.meshPaths.empty() && options.recordingPath.empty()) {
            options.recordingPath = options.meshPaths.front();  // checked as a recording
            options.meshPaths.erase(options.meshPaths.begin());
        }
        if (!options.meshPaths.empty()) {
            std::fprintf(stderr, "nubuck: --video renders one recording (got '%s' too)\n",
                         options.meshPaths.front().c_str());
            return kExitUsage;
        }
        return runVideo(argc, argv, options);
    }
    if (const int code = checkWindowOptions(options); code >= 0) {
        return code;
    }
    if (options.resetSettings && !resetSettings()) {
        return kExitFailure;
    }
    ViewerCoreOptions coreOptions;
    if (!configureCore(options, coreOptions)) {
        return kExitUsage;
    }
    ViewerCore core(coreOptions);

    HostSetup setup = createHost(argc, argv, options, core);
    if (!setup.host) {
        return kExitFailure;
    }
    ProcessHost host(*setup.host, options);
    core.setHost(&host);

    std::string error;
    if (!core.start(&error)) {
        std::fprintf(stderr, "nubuck: %s\n", error.c_str());
        return kExitFailure;
    }

    if (!installSignalPipe()) {
        return kExitFailure;
    }
    QSocketNotifier signalNotifier(gSignalPipe[0], QSocketNotifier::Read);
    QObject::connect(&signalNotifier, &QSocketNotifier::activated, [] {
        char byte;
        [[maybe_unused]] const auto n = ::read(gSignalPipe[0], &byte, 1);
        QCoreApplication::exit(kExitOk);
    });

    // ZMQ_FD signals "something changed" edge-triggered: drain on every activation, and
    // tick on a timer too, which also catches an edge consumed by one of our own sends.
    // Animations advance on ticks, so while one runs the timer keeps a display's pace.
    QSocketNotifier socketNotifier(core.pollFd(), QSocketNotifier::Read);
    QTimer tickTimer;
    const auto pace = [&core, &tickTimer] {
        const int interval = core.animations().empty() ? 50 : 16;
        if (tickTimer.interval() != interval) {
            tickTimer.setInterval(interval);  // restarts the timer: only on a change
        }
    };
    QObject::connect(&socketNotifier, &QSocketNotifier::activated, [&core, pace] {
        core.processIncoming();
        pace();
    });
    QObject::connect(&tickTimer, &QTimer::timeout, [&core, pace] {
        core.tick(std::chrono::steady_clock::now());
        pace();
    });
    tickTimer.start(50);
    std::vector<std::unique_ptr<QSocketNotifier>> lectureNotifiers;
    for (int fd : core.lecturePollFds()) {
        auto notifier = std::make_unique<QSocketNotifier>(fd, QSocketNotifier::Read);
        QObject::connect(notifier.get(), &QSocketNotifier::activated,
                         [&core] { core.processIncoming(); });
        lectureNotifiers.push_back(std::move(notifier));
    }

    std::unique_ptr<LectureWebServer> web;
    if (!options.web.empty() && !startWeb(options, core, web)) {
        core.setHost(nullptr);
        core.stop();
        return kExitFailure;
    }
    QTimer webLog;
    if (web) {
        QObject::connect(&webLog, &QTimer::timeout, [&core, &web] {
            for (std::string& line : web->takeLog())
                core.logMessage(LogLevel::Info, std::move(line));
        });
        webLog.start(250);
    }

    OperatorHostProcess operatorHost(core, core.endpoint());
    if (options.operators) {
        QTimer::singleShot(0, [&operatorHost] { operatorHost.start(); });
    }

    armTimeout(options, host);

    const int code = setup.app->exec();
    web.reset();
    operatorHost.stop();
    tickTimer.stop();
    socketNotifier.setEnabled(false);
    lectureNotifiers.clear();
    core.setHost(nullptr);
    core.stop();
    return code;
}

}  // namespace

}  // namespace nb::viewer

int main(int argc, char** argv) {
    return nb::viewer::run(argc, argv);
}
