#include "viewer/core/lecture_guard.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <sys/stat.h>

#include <zmq.hpp>

namespace nb::viewer {

namespace {

std::string z85Of(const zmq::message_t& key) {
    if (key.size() != 32)
        return "";
    char text[41] = {};
    zmq_z85_encode(text, static_cast<const std::uint8_t*>(key.data()), 32);
    return text;
}

const char* protocolErrorText(std::uint32_t value) {
    switch (value) {
        case ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH:
            return "the peer does not use CURVE encryption (a plaintext peer)";
        case ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC:
            return "the peer's handshake does not decrypt (a wrong presenter key?)";
        default:
            return "the peer broke the handshake protocol";
    }
}

}  // namespace

class LectureGuard::Impl {
public:
    Impl(zmq::context_t& c, LectureGuardOptions o)
        : context(c), options(std::move(o)), zap(c, zmq::socket_type::rep) {
        zap.set(zmq::sockopt::linger, 0);
        zap.bind("inproc://zeromq.zap.01");
        control.emplace(context, zmq::socket_type::pair);
        control->bind("inproc://nubuck-guard-" +
                      std::to_string(reinterpret_cast<std::uintptr_t>(this)));
        worker = std::thread([this] { run(); });
    }
    ~Impl() {
        stopping = true;
        control->send(zmq::str_buffer("stop"), zmq::send_flags::dontwait);
        worker.join();
    }

    void log(std::string line) {
        std::lock_guard lock(mutex);
        logLocked(std::move(line));
    }
    // With `mutex` held.
    void logLocked(std::string line) { lines.push_back(options.who + ": " + std::move(line)); }

    bool admits(const std::string& key) {
        std::lock_guard lock(allowMutex);
        refreshAllowlist();
        return (!options.allowedKey.empty() && key == options.allowedKey) ||
               allowlist.count(key) > 0 || alsoAllowed.count(key) > 0;
    }

    // Re-reads the allowlist when its modification time changed. With `allowMutex` held.
    void refreshAllowlist() {
        if (options.allowlistPath.empty())
            return;
        struct stat st {};
        if (::stat(options.allowlistPath.c_str(), &st) != 0) {
            if (!missingLogged) {
                log("cannot read the allowlist " + options.allowlistPath);
                missingLogged = true;
            }
            return;
        }
        const auto stamp = std::make_pair(st.st_mtim.tv_sec, st.st_mtim.tv_nsec);
        if (stamp == allowlistStamp && st.st_size == allowlistSize)
            return;
        allowlistStamp = stamp;
        allowlistSize = st.st_size;
        std::set<std::string> keys;
        std::ifstream in(options.allowlistPath);
        std::string line;
        while (std::getline(in, line)) {
            // Z85 keys may hold '#': only a line that starts with it is a comment.
            const std::size_t b = line.find_first_not_of(" \t\r");
            if (b == std::string::npos || line[b] == '#')
                continue;
            const std::size_t e = line.find_last_not_of(" \t\r");
            keys.insert(line.substr(b, e - b + 1));
        }
        allowlist = std::move(keys);
        missingLogged = false;
        log("allowlist " + options.allowlistPath + ": " + std::to_string(allowlist.size()) +
            " student keys");
    }

    void answerZap() {
        std::vector<zmq::message_t> frames;
        zmq::message_t frame;
        do {
            if (!zap.recv(frame, zmq::recv_flags::dontwait))
                return;
            frames.push_back(std::move(frame));
            frame = zmq::message_t();
        } while (zap.get(zmq::sockopt::rcvmore));
        // version, request id, domain, address, identity, mechanism, credentials...
        std::string status = "400", text = "malformed ZAP request";
        if (frames.size() >= 6) {
            const std::string address = frames[3].to_string();
            const std::string mechanism = frames[5].to_string();
            if (mechanism != "CURVE" || frames.size() < 7) {
                text = "only CURVE peers may join";
                log("refused a peer at " + address + ": " + text);
            } else {
                const std::string key = z85Of(frames[6]);
                if (admits(key)) {
                    status = "200";
                    text = "OK";
                    ++allowedCount;
                } else {
                    text = "unknown student key";
                    // A refused peer retries every second: say it once a minute.
                    const auto now = std::chrono::steady_clock::now();
                    if (lastRefusal.size() > 1024)
                        lastRefusal.clear();  // random keys must not grow it without bound
                    auto [it, fresh] = lastRefusal.try_emplace(key, now);
                    if (fresh || now - it->second > std::chrono::minutes(1)) {
                        it->second = now;
                        log("refused student key " + key + " from " + address +
                            ": not in the allowlist and not the lecture secret's key");
                    }
                }
            }
        }
        if (status != "200")
            ++refusedCount;
        const std::string version = "1.0";
        const std::string requestId = frames.size() > 1 ? frames[1].to_string() : "";
        zap.send(zmq::buffer(version), zmq::send_flags::sndmore);
        zap.send(zmq::buffer(requestId), zmq::send_flags::sndmore);
        zap.send(zmq::buffer(status), zmq::send_flags::sndmore);
        zap.send(zmq::buffer(text), zmq::send_flags::sndmore);
        zap.send(zmq::str_buffer(""), zmq::send_flags::sndmore);
        zap.send(zmq::str_buffer(""), zmq::send_flags::none);
    }

    // With `mutex` held (it guards the monitors).
    void readMonitor(std::size_t i) {
        zmq::message_t head, address;
        if (!monitors[i].socket.recv(head, zmq::recv_flags::dontwait))
            return;
        if (monitors[i].socket.get(zmq::sockopt::rcvmore))
            (void)monitors[i].socket.recv(address, zmq::recv_flags::dontwait);
        if (head.size() < 6)
            return;
        std::uint16_t event = 0;
        std::uint32_t value = 0;
        std::memcpy(&event, head.data(), 2);
        std::memcpy(&value, static_cast<const char*>(head.data()) + 2, 4);
        if (event != ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL &&
            event != ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL) {
            return;
        }
        ++refusedCount;
        const std::string why =
            event == ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL
                ? protocolErrorText(value)
                : "the peer left during the handshake (most likely a plaintext peer, "
                  "whose side saw the mechanisms differ first)";
        // Refused peers retry every second or so: each reason is said once a minute.
        const auto now = std::chrono::steady_clock::now();
        auto [it, fresh] = lastRefusal.try_emplace(monitors[i].name + why, now);
        if (fresh || now - it->second > std::chrono::minutes(1)) {
            it->second = now;
            logLocked("refused a peer on the " + monitors[i].name + " socket: " + why);
        }
    }

    void run() {
        // Signals belong to the owner's thread: here an EINTR would end the ZAP handler.
        sigset_t all;
        sigfillset(&all);
        pthread_sigmask(SIG_BLOCK, &all, nullptr);
        zmq::socket_t wake(context, zmq::socket_type::pair);
        wake.connect("inproc://nubuck-guard-" +
                     std::to_string(reinterpret_cast<std::uintptr_t>(this)));
        {
            std::lock_guard lock(allowMutex);
            refreshAllowlist();
        }
        while (!stopping) {
            std::vector<zmq::pollitem_t> items;
            items.push_back({zap.handle(), 0, ZMQ_POLLIN, 0});
            items.push_back({wake.handle(), 0, ZMQ_POLLIN, 0});
            {
                std::lock_guard lock(mutex);
                for (auto& m : monitors)
                    items.push_back({m.socket.handle(), 0, ZMQ_POLLIN, 0});
            }
            try {
                zmq::poll(items.data(), items.size(), std::chrono::milliseconds(200));
            } catch (const zmq::error_t&) {
                break;  // the context is ending
            }
            if (items[0].revents & ZMQ_POLLIN)
                answerZap();
            if (items[1].revents & ZMQ_POLLIN) {
                zmq::message_t m;
                (void)wake.recv(m, zmq::recv_flags::dontwait);
            }
            std::lock_guard lock(mutex);
            for (std::size_t i = 2; i < items.size() && i - 2 < monitors.size(); ++i) {
                if (items[i].revents & ZMQ_POLLIN)
                    readMonitor(i - 2);
            }
        }
        std::lock_guard lock(mutex);
        monitors.clear();
    }

    struct Monitor {
        zmq::socket_t socket;
        std::string name;
    };

    zmq::context_t& context;
    LectureGuardOptions options;
    zmq::socket_t zap;  // used by the worker only once it runs
    std::optional<zmq::socket_t> control;
    std::thread worker;
    std::atomic<bool> stopping{false};
    std::mutex mutex;  // guards lines and monitors
    std::vector<std::string> lines;
    std::vector<Monitor> monitors;
    std::mutex allowMutex;  // guards the allowlist (the ZAP thread and admits() read it)
    std::set<std::string> allowlist;
    std::set<std::string> alsoAllowed;
    std::pair<long, long> allowlistStamp{-1, -1};
    long allowlistSize = -1;
    bool missingLogged = false;
    std::map<std::string, std::chrono::steady_clock::time_point> lastRefusal;
    std::atomic<std::size_t> allowedCount{0};
    std::atomic<std::size_t> refusedCount{0};
};

LectureGuard::LectureGuard(zmq::context_t& context, LectureGuardOptions options)
    : _impl(std::make_unique<Impl>(context, std::move(options))) {}
LectureGuard::~LectureGuard() = default;

void LectureGuard::watch(zmq::socket_t& socket, const std::string& name) {
    static std::atomic<int> next{0};
    const std::string endpoint = "inproc://nubuck-monitor-" + std::to_string(++next);
    zmq_socket_monitor(socket.handle(), endpoint.c_str(),
                       ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL | ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL);
    // Made here, read by the worker from its next poll on (the mutex hands it over).
    Impl::Monitor monitor{zmq::socket_t(_impl->context, zmq::socket_type::pair), name};
    monitor.socket.set(zmq::sockopt::linger, 0);
    monitor.socket.connect(endpoint);
    std::lock_guard lock(_impl->mutex);
    _impl->monitors.push_back(std::move(monitor));
    _impl->control->send(zmq::str_buffer("wake"), zmq::send_flags::dontwait);
}

std::vector<std::string> LectureGuard::takeLog() {
    std::lock_guard lock(_impl->mutex);
    std::vector<std::string> out;
    out.swap(_impl->lines);
    return out;
}

bool LectureGuard::admits(const std::string& publicKey) {
    return _impl->admits(publicKey);
}

void LectureGuard::allowKey(const std::string& publicKey) {
    std::lock_guard lock(_impl->allowMutex);
    _impl->alsoAllowed.insert(publicKey);
}

std::size_t LectureGuard::allowed() const {
    return _impl->allowedCount;
}
std::size_t LectureGuard::refused() const {
    return _impl->refusedCount;
}

}  // namespace nb::viewer
