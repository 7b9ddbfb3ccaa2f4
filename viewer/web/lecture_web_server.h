#pragma once
// Students in a browser (`--web [HOST:]PORT` of `nubuck --lecture` and of `nubuck-relay`):
// PORT serves the page over HTTP (index.html and its script, three.js from the system's
// libjs-three), and PORT + 1 the WebSocket that carries the lecture (as a lecture's
// snapshots are on its PORT + 1).
//
// The server is a student of its own process's lecture: it subscribes to the update
// socket and asks the snapshot socket like a native student (CURVE, a key its process's
// LectureGuard admits), so the presenter never sees more than one more subscriber however
// many browsers watch. Every update and snapshot is transcoded once to JSON
// (net/lecture_json.h) and the same bytes go to every browser. A browser proves it may
// watch with the secret key in its link (`#secret=<64 hex>`: the lecture secret, or a
// student's own key whose public half is in the allowlist: the guard's rule), sent as
// its first message. A browser whose queue passes `maxQueuedBytes` is skipped, and sent a
// fresh snapshot once its queue has drained. Everything runs on the server's own thread.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "viewer/core/lecture_keys.h"
#include "viewer/world/result.h"

namespace nb::viewer {

class LectureGuard;

struct LectureWebOptions {
    std::string listen;             // "PORT" or "HOST:PORT"; HOST defaults to 0.0.0.0
    JoinAddress lecture;            // the lecture to serve (this process's own ports)
    CurveKeyPair keys;              // the server's key as a student of `lecture`
    LectureGuard* guard = nullptr;  // who may watch (the lecture's guard); required
    std::string certificatePath;    // PEM; with privateKeyPath: HTTPS and WSS
    std::string privateKeyPath;
    bool insecure = false;  // allow plain HTTP beyond loopback (warned about in the log)
    std::int64_t maxQueuedBytes = 8 << 20;  // per browser, before it is resynced
    int maxBrowsers = 1000;
};

// Options to serve the lecture this process presents or relays, given its join line: the
// server joins it over loopback with the lecture secret, or, without one, with a key of
// its own that `guard` is told to admit.
LectureWebOptions lectureWebOptions(const JoinAddress& lecture, LectureGuard& guard);

class LectureWebServer {
public:
    explicit LectureWebServer(LectureWebOptions options);
    ~LectureWebServer();
    LectureWebServer(const LectureWebServer&) = delete;
    LectureWebServer& operator=(const LectureWebServer&) = delete;

    // Binds the port and starts the server's thread. Fails with a reason (bad address,
    // plain HTTP beyond loopback without `insecure`, unreadable certificate, port taken,
    // three.js not installed).
    Result<> start();
    // http(s)://HOST:PORT/ (HOST as the students' link should name it).
    std::string url() const;
    // The link a browser student opens: url() plus the lecture secret (when there is one).
    std::string studentLink(const std::string& secret) const;
    // Log lines since the last call (refused browsers, resyncs), oldest first. Any thread.
    std::vector<std::string> takeLog();
    // Browsers watching now (admitted, connected). Any thread.
    int browsers() const;

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer
