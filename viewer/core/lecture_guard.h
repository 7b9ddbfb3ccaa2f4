#pragma once
// Who may join a lecture: the ZAP handler of a lecture's ZeroMQ context (CURVE without a
// ZAP handler accepts any client key). It runs on its own thread, answers every CURVE
// handshake of the context's sockets, and allows a client key that is in the allowlist
// file (one Z85 public key per line, lines that start with '#' are comments; re-read whenever the
// file changes, so keys can be added while the lecture runs) or that belongs to the lecture secret.
// It also watches the sockets' handshakes (socket monitors), so refusals of plaintext peers and of
// peers with a wrong presenter key are logged with their reason.
//
// Create it before any CURVE socket of the context binds (libzmq asks the ZAP handler
// that is bound when a socket binds). The log is drained by the owner's thread.

#include <memory>
#include <string>
#include <vector>

namespace zmq {
class context_t;
class socket_t;
}  // namespace zmq

namespace nb::viewer {

struct LectureGuardOptions {
    std::string allowlistPath;    // may be empty
    std::string allowedKey;       // the lecture secret's public key; may be empty
    std::string who = "lecture";  // log prefix
};

class LectureGuard {
public:
    LectureGuard(zmq::context_t& context, LectureGuardOptions options);
    ~LectureGuard();
    LectureGuard(const LectureGuard&) = delete;
    LectureGuard& operator=(const LectureGuard&) = delete;

    // Logs handshake failures of `socket` (call before it binds or connects).
    void watch(zmq::socket_t& socket, const std::string& name);
    // Whether a student with this Z85 public key may join (the allowlist re-read when it
    // changed, or the lecture secret's key): the rule of the CURVE handshakes, for joins
    // that do not use ZeroMQ (browsers). Any thread.
    bool admits(const std::string& publicKey);
    // Admits `publicKey` too from now on (the process's own web gateway). Any thread.
    void allowKey(const std::string& publicKey);
    // Log lines since the last call (refusals, allowlist reloads), oldest first.
    std::vector<std::string> takeLog();
    // Handshakes allowed and refused so far.
    std::size_t allowed() const;
    std::size_t refused() const;

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer
