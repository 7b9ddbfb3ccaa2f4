#include "raw_zmq_baseline.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <zmq.hpp>

#include "child_process.h"

namespace nb::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Receives one message (part) within `timeoutMs`; false on timeout.
bool receiveWithin(zmq::socket_t& socket, zmq::message_t& message, int timeoutMs) {
    zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, std::chrono::milliseconds(timeoutMs)) <= 0)
        return false;
    return socket.recv(message, zmq::recv_flags::none).has_value();
}

void configure(zmq::socket_t& socket) {
    // The same queue bound and linger as the client and viewer (PROTOCOL.md).
    socket.set(zmq::sockopt::sndhwm, 1000);
    socket.set(zmq::sockopt::rcvhwm, 1000);
    socket.set(zmq::sockopt::linger, 0);
}

}  // namespace

int runRawSink(const std::string& endpoint) {
    zmq::context_t context(1);
    zmq::socket_t router(context, zmq::socket_type::router);
    configure(router);
    router.bind(endpoint);
    for (;;) {
        zmq::message_t id;
        zmq::message_t frame;
        // Gives up after a minute of silence: a parent that died must not leave us behind.
        if (!receiveWithin(router, id, 60000))
            return 1;
        if (!router.recv(frame, zmq::recv_flags::none))
            return 1;
        if (frame.size() == 1) {
            const char c = *static_cast<const char*>(frame.data());
            if (c == 'Q')
                return 0;
            if (c == 'S') {
                router.send(id, zmq::send_flags::sndmore);
                router.send(zmq::buffer("A", 1), zmq::send_flags::none);
            }
        }
    }
}

int runRawEcho(const std::string& endpoint) {
    zmq::context_t context(1);
    zmq::socket_t dealer(context, zmq::socket_type::dealer);
    configure(dealer);
    dealer.connect(endpoint);
    dealer.send(zmq::buffer("H", 1), zmq::send_flags::none);
    for (;;) {
        zmq::message_t frame;
        if (!receiveWithin(dealer, frame, 60000))
            return 1;
        if (frame.size() == 1 && *static_cast<const char*>(frame.data()) == 'Q')
            return 0;
        dealer.send(frame, zmq::send_flags::none);
    }
}

std::vector<double> measureRawTransferSecs(const std::string& selfBinary,
                                           const std::string& endpoint, std::size_t totalBytes,
                                           std::size_t chunkBytes, int repeats,
                                           std::string& error) {
    std::optional<testsupport::ChildProcess> sink = testsupport::ChildProcess::spawn(
        {selfBinary, "--helper", "raw-sink", "--endpoint", endpoint});
    if (!sink) {
        error = "cannot start the raw sink helper";
        return {};
    }
    zmq::context_t context(1);
    zmq::socket_t dealer(context, zmq::socket_type::dealer);
    configure(dealer);
    dealer.connect(endpoint);
    // Round trips until the helper answers: it binds after we connect.
    auto sync = [&](int timeoutMs) {
        dealer.send(zmq::buffer("S", 1), zmq::send_flags::none);
        zmq::message_t reply;
        return receiveWithin(dealer, reply, timeoutMs);
    };
    if (!sync(30000)) {
        error = "the raw sink helper did not answer";
        return {};
    }
    const std::vector<char> payload(std::min(chunkBytes, totalBytes), 'x');
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
        const auto start = Clock::now();
        std::size_t left = totalBytes;
        while (left > 0) {
            const std::size_t n = std::min(left, payload.size());
            // A fresh message per frame, as a real sender has (the encoder's output).
            zmq::message_t message(payload.data(), n);
            dealer.send(message, zmq::send_flags::none);
            left -= n;
        }
        if (!sync(60000)) {
            error = "the raw sink helper stopped answering";
            return {};
        }
        times.push_back(secondsSince(start));
    }
    dealer.send(zmq::buffer("Q", 1), zmq::send_flags::none);
    sink->wait(std::chrono::milliseconds(5000));
    return times;
}

std::vector<double> measureRawPingPongSecs(const std::string& selfBinary,
                                           const std::string& endpoint, std::size_t frameBytes,
                                           int rounds, std::string& error) {
    zmq::context_t context(1);
    zmq::socket_t router(context, zmq::socket_type::router);
    configure(router);
    router.bind(endpoint);
    std::optional<testsupport::ChildProcess> echo = testsupport::ChildProcess::spawn(
        {selfBinary, "--helper", "raw-echo", "--endpoint", endpoint});
    if (!echo) {
        error = "cannot start the raw echo helper";
        return {};
    }
    zmq::message_t peer;
    zmq::message_t hello;
    if (!receiveWithin(router, peer, 30000) || !router.recv(hello, zmq::recv_flags::none)) {
        error = "the raw echo helper did not connect";
        return {};
    }
    const std::string routingId(static_cast<const char*>(peer.data()), peer.size());
    const std::vector<char> payload(std::max<std::size_t>(frameBytes, 2), 'p');
    std::vector<double> times;
    for (int r = 0; r < rounds; ++r) {
        const auto start = Clock::now();
        router.send(zmq::buffer(routingId), zmq::send_flags::sndmore);
        router.send(zmq::buffer(payload), zmq::send_flags::none);
        zmq::message_t id;
        zmq::message_t frame;
        if (!receiveWithin(router, id, 30000) || !router.recv(frame, zmq::recv_flags::none)) {
            error = "the raw echo helper stopped answering";
            return {};
        }
        times.push_back(secondsSince(start));
    }
    router.send(zmq::buffer(routingId), zmq::send_flags::sndmore);
    router.send(zmq::buffer("Q", 1), zmq::send_flags::none);
    echo->wait(std::chrono::milliseconds(5000));
    return times;
}

}  // namespace nb::bench
