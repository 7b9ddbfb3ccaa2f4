// nubuck-relay: re-publishes a lecture to another room or network. Upstream it is a
// student (CURVE client of the presenter or of another relay); downstream it is a
// presenter of the same stream: ZeroMQ's own proxy forwards every update frame untouched
// from an XSUB to an XPUB (same numbers, so relays chain into a tree), and a subscription
// of its own upstream keeps the relay's copy of the world, from which its late joiners get
// their snapshots (what students send up never reaches that copy). A slow student only
// fills its own bounded queue on the XPUB. With --web it serves browsers as well
// (web/lecture_web_server.h), as one more student of its own downstream side.

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include <QtCore/QCoreApplication>
#include <zmq.hpp>

#include "viewer/core/lecture_guard.h"
#include "viewer/core/lecture_keys.h"
#include "viewer/core/lecture_student.h"
#include "viewer/net/lecture_codec.h"
#include "viewer/web/lecture_web_server.h"
#include "viewer/world/world.h"

namespace nb::viewer {
namespace {

const char* const kUsage =
    "Usage: nubuck-relay --from <address> --listen <tcp://HOST:PORT> [options]\n"
    "\n"
    "Re-publishes a Nubuck lecture: students (and further relays) join the relay as they\n"
    "would join the presenter. The relay uses PORT for updates and PORT + 1 for snapshots.\n"
    "\n"
    "Options:\n"
    "  --from <address>      the presenter's (or a relay's) join line:\n"
    "                        tcp://HOST:PORT?key=<hex>[&secret=<hex>]\n"
    "  --key <file>          the relay's own student key pair upstream (when the presenter\n"
    "                        allows keys by list; default: the secret in --from)\n"
    "  --listen <endpoint>   where this relay's students connect\n"
    "  --relay-key <file>    the relay's key pair downstream (default: a fresh one)\n"
    "  --allow <file>        student public keys allowed to join the relay\n"
    "  --no-secret           only students in --allow may join\n"
    "  --hwm <n>             updates queued per student before it falls behind (10000)\n"
    "  --web <[HOST:]PORT>   also serve the lecture to browsers (a page and a WebSocket on\n"
    "                        PORT, HOST default 0.0.0.0); the log shows the link\n"
    "  --web-cert <file>     with --web-key: HTTPS (PEM certificate and private key); needed\n"
    "  --web-key <file>      beyond this machine unless --web-insecure allows plain HTTP\n"
    "  --web-insecure        serve browsers over plain HTTP beyond loopback (unencrypted)\n"
    "  --help                show this text and exit\n"
    "\n"
    "The log (standard error) prints the line the relay's students join with.\n";

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) {
    gStop = 1;
}

void say(const std::string& line) {
    std::fprintf(stderr, "nubuck-relay: %s\n", line.c_str());
}

struct RelayOptions {
    std::string from;
    std::string key;
    std::string listen;
    std::string relayKey;
    std::string allow;
    bool noSecret = false;
    int hwm = 10000;
    std::string web;
    std::string webCert;
    std::string webKey;
    bool webInsecure = false;
};

int parse(int argc, char** argv, RelayOptions& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (arg == "--help") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (arg == "--no-secret") {
            o.noSecret = true;
            continue;
        }
        if (arg == "--web-insecure") {
            o.webInsecure = true;
            continue;
        }
        const char* v = nullptr;
        if (arg == "--from" || arg == "--key" || arg == "--listen" || arg == "--relay-key" ||
            arg == "--allow" || arg == "--hwm" || arg == "--web" || arg == "--web-cert" ||
            arg == "--web-key") {
            v = value();
            if (!v) {
                std::fprintf(stderr, "nubuck-relay: %s needs a value\n", arg.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr, "nubuck-relay: unknown option '%s'\n%s", arg.c_str(), kUsage);
            return 2;
        }
        if (arg == "--from")
            o.from = v;
        else if (arg == "--key")
            o.key = v;
        else if (arg == "--listen")
            o.listen = v;
        else if (arg == "--relay-key")
            o.relayKey = v;
        else if (arg == "--allow")
            o.allow = v;
        else if (arg == "--web")
            o.web = v;
        else if (arg == "--web-cert")
            o.webCert = v;
        else if (arg == "--web-key")
            o.webKey = v;
        else
            o.hwm = std::atoi(v);
    }
    if (o.from.empty() || o.listen.empty()) {
        std::fprintf(stderr, "nubuck-relay: --from and --listen are needed\n%s", kUsage);
        return 2;
    }
    if (o.noSecret && o.allow.empty()) {
        std::fprintf(stderr, "nubuck-relay: --no-secret needs --allow <file>\n");
        return 2;
    }
    return -1;
}

// One turn of the relay's loop: upstream updates into the copy, snapshot requests.
void serveOnce(zmq::socket_t& snapshots, LectureStudent& student, LectureGuard& guard,
               const World& world, std::chrono::steady_clock::time_point& lastTick,
               LectureState& lastState) {
    {
        zmq::pollitem_t items[] = {{snapshots.handle(), 0, ZMQ_POLLIN, 0}};
        zmq::poll(items, 1, std::chrono::milliseconds(5));
        const auto now = std::chrono::steady_clock::now();
        student.processIncoming(now);
        if (now - lastTick > std::chrono::milliseconds(100)) {
            student.tick(now);
            lastTick = now;
        }
        for (const std::string& line : student.takeLog())
            say(line);
        for (const std::string& line : guard.takeLog())
            say(line);
        const LectureStatus status = student.status();
        if (status.state != lastState) {
            say(std::string("upstream: ") + lectureStateName(status.state));
            lastState = status.state;
        }
        // Requests waiting together share one snapshot of the relay's copy.
        std::vector<zmq::message_t> requesters;
        while (requesters.size() < 256) {
            zmq::message_t identity, request;
            if (!snapshots.recv(identity, zmq::recv_flags::dontwait))
                break;
            if (!identity.more() || !snapshots.recv(request, zmq::recv_flags::dontwait))
                continue;
            if (request.more()) {  // not a request: drain its parts, answer nothing
                zmq::message_t part;
                while (snapshots.recv(part, zmq::recv_flags::dontwait) && part.more()) {
                }
                continue;
            }
            const auto* bytes = static_cast<const std::uint8_t*>(request.data());
            if (net::LectureDecoder::parseSnapshotRequest({bytes, request.size()}))
                requesters.push_back(std::move(identity));
        }
        if (!requesters.empty()) {
            const std::string bytes =
                status.state == LectureState::Live
                    ? net::encodeLectureSnapshot(world, status.lecture, status.sequence, 0,
                                                 student.camera(), status.presenter,
                                                 student.pointer())
                    : net::LectureDecoder::refusedSnapshot(
                          0, "the relay is catching up with its presenter");
            zmq::message_t reply(bytes.data(), bytes.size());
            for (zmq::message_t& identity : requesters) {
                zmq::message_t shared;
                shared.copy(reply);
                snapshots.send(identity, zmq::send_flags::sndmore | zmq::send_flags::dontwait);
                snapshots.send(shared, zmq::send_flags::dontwait);
            }
        }
    }
}

// The relay's keys: as a student upstream (--key, the join line's secret, or fresh) and
// as the server its students join (--relay-key or fresh, already in `relayKeys`).
bool readRelayKeys(const RelayOptions& o, const JoinAddress& upstream, CurveKeyPair& studentKeys,
                   CurveKeyPair& relayKeys) {
    std::string error;
    if (!o.key.empty()) {
        auto keys = readKeyFile(o.key, &error);
        if (!keys) {
            say(error);
            return false;
        }
        studentKeys = *keys;
    } else if (!upstream.secret.empty()) {
        studentKeys = {curvePublicKeyOf(upstream.secret).value_or(""), upstream.secret};
    } else {
        studentKeys = generateCurveKeyPair();
    }
    if (!o.relayKey.empty()) {
        auto keys = readKeyFile(o.relayKey, &error);
        if (!keys) {
            say(error);
            return false;
        }
        relayKeys = *keys;
    }
    return true;
}

// Connects the proxy's upstream side and binds its downstream and snapshot sockets, all
// watched by the lecture guard.
bool bindRelaySockets(const RelayOptions& o, const JoinAddress& upstream,
                      const std::string& snapshotEndpoint, const CurveKeyPair& studentKeys,
                      const CurveKeyPair& relayKeys, LectureGuard& guard, zmq::socket_t& xsub,
                      zmq::socket_t& xpub, zmq::socket_t& snapshots) {
    auto curveServer = [&](zmq::socket_t& s) {
        s.set(zmq::sockopt::linger, 0);
        s.set(zmq::sockopt::curve_server, true);
        s.set(zmq::sockopt::curve_secretkey, relayKeys.secretKey);
        s.set(zmq::sockopt::zap_domain, "nubuck-lecture");
    };
    try {
        xsub.set(zmq::sockopt::linger, 0);
        xsub.set(zmq::sockopt::rcvhwm, 100000);
        xsub.set(zmq::sockopt::curve_serverkey, upstream.serverKey);
        xsub.set(zmq::sockopt::curve_publickey, studentKeys.publicKey);
        xsub.set(zmq::sockopt::curve_secretkey, studentKeys.secretKey);
        xsub.connect(upstream.endpoint);
        curveServer(xpub);
        xpub.set(zmq::sockopt::sndhwm, o.hwm);
        // Students only subscribe (and handshake): nothing they send is large.
        xpub.set(zmq::sockopt::maxmsgsize, std::int64_t(4096));
        guard.watch(xpub, "update");
        xpub.bind(o.listen);
        curveServer(snapshots);
        snapshots.set(zmq::sockopt::sndhwm, 16);
        snapshots.set(zmq::sockopt::maxmsgsize, std::int64_t(4096));  // requests are tiny
        guard.watch(snapshots, "snapshot");
        snapshots.bind(snapshotEndpoint);
    } catch (const zmq::error_t& e) {
        say("cannot relay on " + o.listen + ": " + e.what());
        return false;
    }
    return true;
}

int run(int argc, char** argv) {
    RelayOptions o;
    if (const int code = parse(argc, argv, o); code >= 0)
        return code;
    std::string error;
    const auto upstream = parseJoinAddress(o.from, &error);
    if (!upstream || upstream->serverKey.empty()) {
        say(upstream ? "--from needs the presenter's key (?key=...)" : error);
        return 2;
    }
    const auto downstreamSnapshots = snapshotEndpointOf(o.listen);
    if (!downstreamSnapshots) {
        say("--listen wants tcp://HOST:PORT with a numeric port");
        return 2;
    }
    CurveKeyPair studentKeys;                         // upstream
    CurveKeyPair relayKeys = generateCurveKeyPair();  // downstream
    if (!readRelayKeys(o, *upstream, studentKeys, relayKeys))
        return 2;
    std::string secret;
    if (!o.noSecret)
        secret = generateCurveKeyPair().secretKey;

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    zmq::context_t context(1);
    LectureGuardOptions guardOptions;
    guardOptions.allowlistPath = o.allow;
    guardOptions.allowedKey = secret.empty() ? "" : curvePublicKeyOf(secret).value_or("");
    guardOptions.who = "relay";
    LectureGuard guard(context, guardOptions);  // before any CURVE server binds

    zmq::socket_t xsub(context, zmq::socket_type::xsub);
    zmq::socket_t xpub(context, zmq::socket_type::xpub);
    zmq::socket_t snapshots(context, zmq::socket_type::router);
    if (!bindRelaySockets(o, *upstream, *downstreamSnapshots, studentKeys, relayKeys, guard, xsub,
                          xpub, snapshots))
        return 1;

    World world;
    JoinOptions join;
    join.address = *upstream;
    join.keys = studentKeys;
    // The copy has its own subscription upstream: what students send up never reaches it.
    join.context = &context;
    LectureStudent student(world, join);
    if (const Result<> joined = student.start(); !joined) {
        say(joined.error());
        return 1;
    }
    // The proxy thread stops on "TERMINATE" sent to its control socket.
    zmq::socket_t control(context, zmq::socket_type::pair);
    control.bind("inproc://relay-control");
    std::thread proxy([&] {
        // Signals are the main thread's: an EINTR here would end the proxy early.
        sigset_t all;
        sigfillset(&all);
        pthread_sigmask(SIG_BLOCK, &all, nullptr);
        zmq::socket_t steer(context, zmq::socket_type::pair);
        steer.connect("inproc://relay-control");
        try {
            zmq::proxy_steerable(zmq::socket_ref(xsub), zmq::socket_ref(xpub), zmq::socket_ref(),
                                 zmq::socket_ref(steer));
        } catch (const zmq::error_t& e) {
            say(std::string("the relay's proxy stopped: ") + e.what());
        }
    });

    JoinAddress downstream;
    downstream.endpoint = o.listen;
    downstream.serverKey = relayKeys.publicKey;
    downstream.secret = secret;
    say("relaying " + upstream->endpoint + " on " + o.listen +
        "; students join with: nubuck --join \"" + formatJoinAddress(downstream) + "\"");
    std::unique_ptr<LectureWebServer> web;
    if (!o.web.empty()) {
        LectureWebOptions webOptions = lectureWebOptions(downstream, guard);
        webOptions.listen = o.web;
        webOptions.certificatePath = o.webCert;
        webOptions.privateKeyPath = o.webKey;
        webOptions.insecure = o.webInsecure;
        web = std::make_unique<LectureWebServer>(webOptions);
        if (const Result<> started = web->start(); !started) {
            say("--web: " + started.error());
            control.send(zmq::str_buffer("TERMINATE"), zmq::send_flags::dontwait);
            proxy.join();
            return 1;
        }
        say("browsers watch the lecture at " + web->studentLink(secret));
    }

    auto lastTick = std::chrono::steady_clock::now();
    LectureState lastState = LectureState::Connecting;
    while (!gStop) {
        try {
            serveOnce(snapshots, student, guard, world, lastTick, lastState);
            if (web) {
                for (const std::string& line : web->takeLog())
                    say(line);
            }
        } catch (const zmq::error_t& e) {
            if (e.num() != EINTR) {  // a signal: the loop sees gStop
                say(std::string("stopping on a socket error: ") + e.what());
                break;
            }
        }
    }
    say("stopping");
    web.reset();
    control.send(zmq::str_buffer("TERMINATE"), zmq::send_flags::dontwait);
    proxy.join();
    return 0;
}

}  // namespace
}  // namespace nb::viewer

int main(int argc, char** argv) {
    // Browsers (--web) are served by Qt's HTTP server on a thread of its own; the relay's
    // own loop is not Qt's, but Qt's networking wants its application object.
    QCoreApplication app(argc, argv);
    return nb::viewer::run(argc, argv);
}
