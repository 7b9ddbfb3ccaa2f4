// Who may talk to a viewer: an access token (--token) that every client must send, and
// the encryption of a client endpoint beyond loopback (CURVE; clients need its key).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <thread>

#include "child_process.h"
#include "client_session.h"
#include "nb/nb.h"

#include <zmq.hpp>

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::connectTo;
using testsupport::requiredEnv;
using testsupport::TempDir;
using namespace std::chrono_literals;

TEST(AccessTest, AViewerWithATokenWelcomesOnlyClientsThatKnowIt) {
    TempDir dir;
    ChildProcess viewer =
        testsupport::startViewer(dir, dir.endpoint(), true, {"--token", "s3cret"});
    ConnectOptions options;
    options.endpoint = dir.endpoint();
    options.clientName = "stranger";
    options.errorHandler = [](const Error&) {};
    Result<Session> stranger = Session::tryConnect(options);
    ASSERT_FALSE(stranger);
    EXPECT_EQ(stranger.error().code, ErrorCode::Refused);
    EXPECT_NE(stranger.error().message.find("access token"), std::string::npos)
        << stranger.error().message;
    options.clientName = "student";
    options.accessToken = "s3cret";
    Result<Session> student = Session::tryConnect(options);
    ASSERT_TRUE(student) << student.error().message;
    EXPECT_TRUE(student.value().trySync());
    // The viewer hands its token to the operator host it starts.
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline &&
           viewer.output().find("client 'nubuck-operators' connected") == std::string::npos)
        std::this_thread::sleep_for(50ms);
    EXPECT_NE(viewer.output().find("client 'nubuck-operators' connected"), std::string::npos)
        << viewer.output();
    EXPECT_NE(viewer.output().find("refused client 'stranger'"), std::string::npos);
}

// A viewer listening beyond loopback encrypts its client endpoint: a client with the key
// it logged connects (and must still know the token), one without it gets no answer.
TEST(AccessTest, AViewerBeyondLoopbackIsReachedOnlyWithItsKey) {
    TempDir dir;
    int port = 0;
    {
        zmq::context_t context;
        zmq::socket_t probe(context, zmq::socket_type::router);
        probe.set(zmq::sockopt::linger, 0);
        probe.bind("tcp://0.0.0.0:*");
        const std::string bound = probe.get(zmq::sockopt::last_endpoint);
        port = std::stoi(bound.substr(bound.rfind(':') + 1));
    }
    ChildProcess viewer = testsupport::startViewer(dir, "tcp://0.0.0.0:" + std::to_string(port),
                                                   false, {"--token", "s3cret"});
    std::string key;
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline && key.empty()) {
        const std::string out = viewer.output();
        const std::size_t at = out.find("NUBUCK_VIEWER_KEY=");
        if (at != std::string::npos && out.size() >= at + 18 + 64)
            key = out.substr(at + 18, 64);
        std::this_thread::sleep_for(50ms);
    }
    ASSERT_EQ(key.size(), 64u) << viewer.output();
    ConnectOptions options;
    options.endpoint = "tcp://127.0.0.1:" + std::to_string(port);
    options.clientName = "student";
    options.accessToken = "s3cret";
    options.connectTimeout = 2s;
    options.errorHandler = [](const Error&) {};
    Result<Session> plain = Session::tryConnect(options);
    EXPECT_FALSE(plain);
    options.viewerKey = key;
    options.connectTimeout = 10s;
    Result<Session> encrypted = Session::tryConnect(options);
    ASSERT_TRUE(encrypted) << encrypted.error().message << viewer.output();
    EXPECT_TRUE(encrypted.value().trySync());
    options.accessToken = "guess";
    options.clientName = "stranger";
    Result<Session> stranger = Session::tryConnect(options);
    EXPECT_FALSE(stranger);
}

}  // namespace
}  // namespace nb
