// What the lecture tests and the classroom benchmark share: a free pair of loopback TCP
// ports (a lecture uses PORT and PORT + 1), a CURVE key in the hex form of join lines,
// waiting for a condition, and reading a `--lecture-trace` file. Header-only; needs cppzmq.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <thread>

#include <zmq.hpp>

namespace nb::testsupport {

/// A `nubuck --lecture-trace` file's lines: update number -> monotonic nanoseconds.
inline std::map<std::uint64_t, std::int64_t> readLectureTrace(const std::string& path) {
    std::map<std::uint64_t, std::int64_t> at;
    std::ifstream in(path);
    std::uint64_t sequence = 0;
    std::int64_t ns = 0;
    while (in >> sequence >> ns)
        at.emplace(sequence, ns);
    return at;
}

/// A TCP port p with p and p + 1 free on loopback just now; 0 when none was found. (Freed
/// again before the caller binds them: another process could take them in between.)
inline int freePortPair() {
    std::mt19937 random(std::random_device{}());
    zmq::context_t context;
    for (int attempt = 0; attempt < 200; ++attempt) {
        const int port = 20000 + int(random() % 40000);
        try {
            zmq::socket_t a(context, zmq::socket_type::pair), b(context, zmq::socket_type::pair);
            a.set(zmq::sockopt::linger, 0);
            b.set(zmq::sockopt::linger, 0);
            a.bind("tcp://127.0.0.1:" + std::to_string(port));
            b.bind("tcp://127.0.0.1:" + std::to_string(port + 1));
            return port;
        } catch (const zmq::error_t&) {
        }
    }
    return 0;
}

/// A Z85 CURVE key as the 64 hex digits of a join line ("not-a-key" for anything else).
inline std::string hexOfKey(const std::string& z85) {
    std::uint8_t bytes[32];
    if (z85.size() != 40 || zmq_z85_decode(bytes, z85.c_str()) == nullptr)
        return "not-a-key";
    std::string hex;
    for (std::uint8_t b : bytes) {
        hex += "0123456789abcdef"[b >> 4];
        hex += "0123456789abcdef"[b & 15];
    }
    return hex;
}

/// Polls `done` every 50 ms until it holds or `limit` passes; its last answer.
inline bool eventually(const std::function<bool()>& done,
                       std::chrono::milliseconds limit = std::chrono::seconds(20)) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
        if (done())
            return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return done();
}

}  // namespace nb::testsupport
