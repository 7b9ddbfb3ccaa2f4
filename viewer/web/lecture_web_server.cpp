#include "viewer/web/lecture_web_server.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <optional>

#include <QtCore/QFile>
#include <QtCore/QJsonDocument>
#include <QtCore/QJsonObject>
#include <QtCore/QSocketNotifier>
#include <QtCore/QThread>
#include <QtCore/QTimer>
#include <QtHttpServer/QHttpServer>
#include <QtHttpServer/QHttpServerResponse>
#include <QtNetwork/QHostAddress>
#include <QtNetwork/QHostInfo>
#include <QtNetwork/QSslCertificate>
#include <QtNetwork/QSslConfiguration>
#include <QtNetwork/QSslKey>
#include <QtNetwork/QTcpServer>
#include <QtNetwork/QTcpSocket>
#include <QtWebSockets/QWebSocket>
#include <QtWebSockets/QWebSocketServer>
#include <zmq.hpp>

#include "viewer/core/lecture_guard.h"
#include "viewer/net/lecture_codec.h"
#include "viewer/net/lecture_json.h"

namespace nb::viewer {

namespace {

using Clock = std::chrono::steady_clock;

// What a browser may send: its hello (the secret of its link) and resync requests.
constexpr quint64 kMaxBrowserMessage = 4096;
constexpr auto kHelloTimeout = std::chrono::seconds(5);
constexpr auto kSnapshotTimeout = std::chrono::seconds(5);
// A page request is a GET with a browser's headers: a few KiB.
constexpr qint64 kMaxRequestBytes = 16 * 1024;

qint64 headerBytes(const QHttpServerRequest& request) {
    qint64 n = 0;
    for (const auto& [name, value] : request.headers())
        n += name.size() + value.size() + 4;
    return n;
}

struct ListenAddress {
    QHostAddress host;
    quint16 port = 0;
};

std::optional<ListenAddress> parseListen(const std::string& text) {
    std::string host = "0.0.0.0", port = text;
    if (const auto colon = text.rfind(':'); colon != std::string::npos) {
        host = text.substr(0, colon);
        port = text.substr(colon + 1);
        if (host.size() >= 2 && host.front() == '[' && host.back() == ']')
            host = host.substr(1, host.size() - 2);
    }
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    const int number = std::stoi(port);
    ListenAddress a;
    if (number > 65535 || !a.host.setAddress(QString::fromStdString(host)))
        return std::nullopt;
    a.port = quint16(number);
    return a;
}

std::optional<QByteArray> readFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    return file.readAll();
}

// The page's plain-HTTP listener: Qt's HTTP server buffers a request whole before it
// looks at it, so each connection is cut once it has sent more than any page request
// (counted here, before the server reads), and reads no more than that meanwhile.
class GuardedTcpServer final : public QTcpServer {
public:
    using QTcpServer::QTcpServer;
    std::function<void(const QString&)> onCut;

protected:
    void incomingConnection(qintptr descriptor) override {
        auto* socket = new QTcpSocket(this);
        if (!socket->setSocketDescriptor(descriptor)) {
            delete socket;
            return;
        }
        socket->setReadBufferSize(4 * kMaxRequestBytes);
        auto received = std::make_shared<qint64>(0);
        QObject::connect(socket, &QTcpSocket::readyRead, socket, [this, socket, received] {
            *received += socket->bytesAvailable();
            if (*received < 4 * kMaxRequestBytes)  // the buffer's size: full means too much
                return;
            socket->write(
                "HTTP/1.1 431 Request Header Fields Too Large\r\n"
                "Connection: close\r\nContent-Length: 0\r\n\r\n");
            socket->flush();
            if (onCut)
                onCut(socket->peerAddress().toString());
            socket->abort();
        });
        addPendingConnection(socket);
    }
};

// One static file of the page.
struct Asset {
    QByteArray mimeType;
    QByteArray bytes;
};

// What the server's thread and its owner share.
struct WebState {
    explicit WebState(LectureWebOptions o) : options(std::move(o)) {}

    LectureWebOptions options;
    ListenAddress address;
    bool tls = false;
    QSslCertificate certificate;
    QSslKey privateKey;
    std::map<QString, Asset> assets;  // path -> file
    std::unique_ptr<QThread> thread;
    quint16 port = 0;

    std::mutex mutex;  // guards lines
    std::vector<std::string> lines;
    std::map<std::string, Clock::time_point> lastSaid;
    std::atomic<int> watching{0};

    void log(const std::string& line) {
        std::lock_guard lock(mutex);
        lines.push_back("web: " + line);
    }
    // Says `line` at most once a minute per `reason` (refused browsers retry).
    void logRarely(const std::string& reason, const std::string& line) {
        const auto now = Clock::now();
        std::lock_guard lock(mutex);
        if (lastSaid.size() > 1024)
            lastSaid.clear();
        auto [it, fresh] = lastSaid.try_emplace(reason, now);
        if (!fresh && now - it->second < std::chrono::minutes(1))
            return;
        it->second = now;
        lines.push_back("web: " + line);
    }
};

// The server's work, on its own thread: HTTP, the browsers' WebSockets, and the lecture
// subscription they share.
class Gateway {
public:
    explicit Gateway(WebState& impl)
        : _impl(impl),
          _sockets(QStringLiteral("nubuck"),
                   impl.tls ? QWebSocketServer::SecureMode : QWebSocketServer::NonSecureMode) {}
    ~Gateway() {
        for (auto& [socket, browser] : _browsers) {
            socket->disconnect();
            socket->abort();
            delete socket;
        }
        _browsers.clear();
        _impl.watching = 0;
    }

    // Binds and subscribes; the bound port, or 0 with `error` set.
    quint16 start(std::string* error) {
        for (const auto& [path, asset] : _impl.assets) {
            const Asset* file = &asset;
            _http.route(path, QHttpServerRequest::Method::Get,
                        [file](const QHttpServerRequest& request) {
                            if (headerBytes(request) > kMaxRequestBytes)
                                return QHttpServerResponse(
                                    QHttpServerResponse::StatusCode::RequestHeaderFieldsTooLarge);
                            QHttpServerResponse response(file->mimeType, file->bytes);
                            response.setHeader("Cache-Control", "no-store");
                            response.setHeader("X-Content-Type-Options", "nosniff");
                            // The lecture's WebSocket is on the next port: 'self' does not cover
                            // it.
                            response.setHeader("Content-Security-Policy",
                                               "default-src 'self'; connect-src 'self' ws: wss:; "
                                               "style-src 'self' 'unsafe-inline'");
                            return response;
                        });
        }
        if (_impl.tls) {
            _http.sslSetup(_impl.certificate, _impl.privateKey);
            QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
            tls.setLocalCertificate(_impl.certificate);
            tls.setPrivateKey(_impl.privateKey);
            tls.setPeerVerifyMode(QSslSocket::VerifyNone);  // browsers bring no certificate
            _sockets.setSslConfiguration(tls);
        }
        quint16 port = 0;
        if (_impl.tls) {
            port = _http.listen(_impl.address.host, _impl.address.port);
        } else {
            auto* server = new GuardedTcpServer(&_http);
            server->onCut = [this](const QString& peer) {
                _impl.logRarely("oversized", "cut a connection from " + peer.toStdString() +
                                                 ": its request passed " +
                                                 std::to_string(4 * kMaxRequestBytes) + " bytes");
            };
            if (server->listen(_impl.address.host, _impl.address.port)) {
                _http.bind(server);
                port = server->serverPort();
            }
        }
        if (port == 0 || port == 65535) {
            *error = "cannot serve browsers on " + _impl.options.listen +
                     " (is the port taken, or the address not this machine's?)";
            return 0;
        }
        _sockets.setMaxPendingConnections(64);
        QObject::connect(&_sockets, &QWebSocketServer::newConnection, [this] { acceptBrowsers(); });
        if (!_sockets.listen(_impl.address.host, quint16(port + 1))) {
            *error = "cannot serve the lecture's WebSocket on port " + std::to_string(port + 1) +
                     " (the page's port + 1): " + _sockets.errorString().toStdString();
            return 0;
        }
        try {
            subscribe();
        } catch (const zmq::error_t& e) {
            *error = std::string("cannot follow the lecture for browsers: ") + e.what();
            return 0;
        }
        QObject::connect(&_timer, &QTimer::timeout, [this] { tick(); });
        _timer.start(20);
        return port;
    }

private:
    struct Browser {
        bool admitted = false;
        bool behind = false;  // skipped updates: gets a snapshot once drained
        int snapshot = 0;     // 0 none wanted, 1 wants the next, 2 waits for the current
        Clock::time_point connected;
        QString peer;
    };

    void configureClient(zmq::socket_t& s) {
        s.set(zmq::sockopt::linger, 0);
        s.set(zmq::sockopt::curve_serverkey, _impl.options.lecture.serverKey);
        s.set(zmq::sockopt::curve_publickey, _impl.options.keys.publicKey);
        s.set(zmq::sockopt::curve_secretkey, _impl.options.keys.secretKey);
    }

    void subscribe() {
        _updates.emplace(_context, zmq::socket_type::sub);
        configureClient(*_updates);
        _updates->set(zmq::sockopt::rcvhwm, 100000);
        _updates->set(zmq::sockopt::subscribe, "");
        _updates->connect(_impl.options.lecture.endpoint);
        _updatesReady = std::make_unique<QSocketNotifier>(qintptr(_updates->get(zmq::sockopt::fd)),
                                                          QSocketNotifier::Read);
        QObject::connect(_updatesReady.get(), &QSocketNotifier::activated,
                         [this] { drainUpdates(); });
    }

    void acceptBrowsers() {
        while (_sockets.hasPendingConnections()) {
            std::unique_ptr<QWebSocket> socket(_sockets.nextPendingConnection());
            if (!socket)
                break;
            const QString peer = socket->peerAddress().toString();
            if (int(_browsers.size()) >= _impl.options.maxBrowsers) {
                _impl.logRarely("full", "refused a browser at " + peer.toStdString() +
                                            ": already " + std::to_string(_browsers.size()) +
                                            " connections");
                socket->close(QWebSocketProtocol::CloseCodeTooMuchData, "the lecture is full");
                socket.release()->deleteLater();
                continue;
            }
            socket->setMaxAllowedIncomingMessageSize(kMaxBrowserMessage);
            socket->setMaxAllowedIncomingFrameSize(kMaxBrowserMessage);
            QWebSocket* s = socket.release();
            _browsers[s] = Browser{false, false, 0, Clock::now(), peer};
            QObject::connect(s, &QWebSocket::textMessageReceived,
                             [this, s](const QString& text) { received(s, text); });
            QObject::connect(s, &QWebSocket::binaryMessageReceived,
                             [this, s](const QByteArray&) { drop(s, "sent binary data"); });
            QObject::connect(s, &QWebSocket::disconnected, [this, s] { forget(s); });
        }
    }

    void forget(QWebSocket* s) {
        auto it = _browsers.find(s);
        if (it == _browsers.end())
            return;
        if (it->second.admitted)
            --_impl.watching;
        _browsers.erase(it);
        s->disconnect();
        s->deleteLater();
    }

    // Garbage from a browser ends its connection; nothing of it reaches the lecture.
    void drop(QWebSocket* s, const std::string& why) {
        auto it = _browsers.find(s);
        if (it == _browsers.end())
            return;
        _impl.logRarely("drop " + why, "closed the connection of a browser at " +
                                           it->second.peer.toStdString() + ": it " + why);
        s->close(QWebSocketProtocol::CloseCodePolicyViolated, QString::fromStdString(why));
        forget(s);
    }

    void received(QWebSocket* s, const QString& text) {
        auto it = _browsers.find(s);
        if (it == _browsers.end())
            return;
        QJsonParseError parsed{};
        const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &parsed);
        if (parsed.error != QJsonParseError::NoError || !doc.isObject()) {
            drop(s, "sent something that is not a lecture message");
            return;
        }
        const QJsonObject message = doc.object();
        Browser& b = it->second;
        if (!b.admitted) {
            const QJsonValue hello = message.value("hello");
            if (!hello.isObject()) {
                drop(s, "did not start with its hello");
                return;
            }
            const std::string secret =
                curveKeyOfHex(hello.toObject().value("secret").toString().toStdString());
            const std::string key = curvePublicKeyOf(secret).value_or("");
            if (key.empty() || !_impl.options.guard || !_impl.options.guard->admits(key)) {
                _impl.logRarely("refused " + key,
                                "refused a browser at " + b.peer.toStdString() +
                                    (key.empty() ? ": its link has no valid secret"
                                                 : ": student key " + key + " is not allowed"));
                s->sendTextMessage(R"({"refused":"this link does not admit you to the lecture"})");
                s->close(QWebSocketProtocol::CloseCodePolicyViolated, "not admitted");
                forget(s);
                return;
            }
            b.admitted = true;
            ++_impl.watching;
            wantSnapshot(b);
            return;
        }
        if (message.contains("resync")) {
            wantSnapshot(b);
            return;
        }
        drop(s, "sent something that is not a lecture message");
    }

    void wantSnapshot(Browser& b) {
        if (b.snapshot == 0)
            b.snapshot = 1;
        if (!_snapshots)
            requestSnapshot();
    }

    // One request at a time; browsers that ask meanwhile wait for the next one (theirs
    // must be taken after they started receiving updates: the Clone pattern's order).
    void requestSnapshot() {
        bool anyone = false;
        for (auto& [socket, b] : _browsers) {
            if (b.snapshot == 1) {
                b.snapshot = 2;
                anyone = true;
            } else if (b.snapshot == 2) {
                anyone = true;
            }
        }
        if (!anyone) {
            closeSnapshots();
            return;
        }
        closeSnapshots();
        try {
            _snapshots.emplace(_context, zmq::socket_type::dealer);
            configureClient(*_snapshots);
            _snapshots->set(zmq::sockopt::rcvhwm, 4);
            _snapshots->connect(*snapshotEndpointOf(_impl.options.lecture.endpoint));
            const std::string request = net::LectureDecoder::snapshotRequest(++_request);
            _snapshots->send(zmq::buffer(request), zmq::send_flags::dontwait);
        } catch (const zmq::error_t& e) {
            _impl.logRarely("snapshot socket",
                            std::string("cannot ask for a snapshot: ") + e.what());
            closeSnapshots();
            _retryAt = Clock::now() + std::chrono::seconds(1);
            return;
        }
        _requestedAt = Clock::now();
        _snapshotReady = std::make_unique<QSocketNotifier>(
            qintptr(_snapshots->get(zmq::sockopt::fd)), QSocketNotifier::Read);
        QObject::connect(_snapshotReady.get(), &QSocketNotifier::activated,
                         [this] { readSnapshot(); });
    }

    void closeSnapshots() {
        _snapshotReady.reset();
        _snapshots.reset();
    }

    void readSnapshot() {
        if (!_snapshots)
            return;
        zmq::message_t reply;
        if (!_snapshots->recv(reply, zmq::recv_flags::dontwait))
            return;
        closeSnapshots();
        const auto* bytes = static_cast<const std::uint8_t*>(reply.data());
        std::optional<net::LectureJson> json = net::lectureSnapshotJson({bytes, reply.size()});
        if (!json || !json->refused.empty()) {
            _impl.logRarely(
                "snapshot refused",
                "no snapshot for browsers yet: " +
                    (json ? json->refused : std::string("a reply that does not parse")));
            _retryAt = Clock::now() + std::chrono::seconds(1);
            return;
        }
        const QByteArray message = QByteArray::fromStdString(json->json);
        for (auto& [socket, b] : _browsers) {
            if (b.snapshot != 2)
                continue;
            b.snapshot = 0;
            b.behind = false;
            socket->sendBinaryMessage(message);
        }
        requestSnapshot();  // for those who asked meanwhile
    }

    void drainUpdates() {
        if (!_updates)
            return;
        for (int n = 0; n < 10000; ++n) {
            zmq::message_t frame;
            if (!_updates->recv(frame, zmq::recv_flags::dontwait))
                return;
            const auto* bytes = static_cast<const std::uint8_t*>(frame.data());
            std::optional<net::LectureJson> json = net::lectureUpdateJson({bytes, frame.size()});
            if (!json) {
                _impl.logRarely("bad update", "dropped a frame that is not a lecture update");
                continue;
            }
            broadcast(QByteArray::fromStdString(json->json));
        }
    }

    void broadcast(const QByteArray& message) {
        for (auto& [socket, b] : _browsers) {
            if (!b.admitted || b.behind)
                continue;
            // A browser that does not keep up is skipped, never waited for: it gets a
            // snapshot once its queue has drained.
            if (socket->bytesToWrite() > _impl.options.maxQueuedBytes) {
                b.behind = true;
                _impl.logRarely("behind " + b.peer.toStdString(),
                                "a browser at " + b.peer.toStdString() +
                                    " fell behind; it is resynced once it has caught up");
                continue;
            }
            socket->sendBinaryMessage(message);
        }
    }

    void tick() {
        drainUpdates();
        if (_snapshots)
            readSnapshot();
        const auto now = Clock::now();
        if (_snapshots && now - _requestedAt > kSnapshotTimeout) {
            _impl.logRarely("snapshot timeout",
                            "the lecture did not answer a snapshot request; asking again");
            requestSnapshot();
        }
        if (!_snapshots && _retryAt && now >= *_retryAt) {
            _retryAt.reset();
            requestSnapshot();
        }
        std::vector<QWebSocket*> late;
        for (auto& [socket, b] : _browsers) {
            if (!b.admitted && now - b.connected > kHelloTimeout)
                late.push_back(socket);
            if (b.behind && b.snapshot == 0 &&
                socket->bytesToWrite() < _impl.options.maxQueuedBytes / 4)
                wantSnapshot(b);
        }
        for (QWebSocket* s : late)
            drop(s, "did not say hello in time");
    }

    WebState& _impl;
    QHttpServer _http;
    QWebSocketServer _sockets;
    QTimer _timer;
    zmq::context_t _context{1};
    std::optional<zmq::socket_t> _updates;
    std::unique_ptr<QSocketNotifier> _updatesReady;
    std::optional<zmq::socket_t> _snapshots;
    std::unique_ptr<QSocketNotifier> _snapshotReady;
    Clock::time_point _requestedAt{};
    std::optional<Clock::time_point> _retryAt;
    std::uint64_t _request = 0;
    std::map<QWebSocket*, Browser> _browsers;
};

class WebThread final : public QThread {
public:
    explicit WebThread(WebState& impl) : _impl(impl) {}
    std::promise<std::string> started;  // "" = listening

    void run() override {
        // Signals belong to the process's main thread.
        sigset_t all;
        sigfillset(&all);
        pthread_sigmask(SIG_BLOCK, &all, nullptr);
        std::string error;
        {
            Gateway gateway(_impl);
            _impl.port = gateway.start(&error);
            started.set_value(error);
            if (error.empty())
                exec();
        }
    }

private:
    WebState& _impl;
};

}  // namespace

class LectureWebServer::Impl : public WebState {
public:
    using WebState::WebState;
};

LectureWebOptions lectureWebOptions(const JoinAddress& lecture, LectureGuard& guard) {
    LectureWebOptions o;
    o.lecture = lecture;
    // A lecture bound to every interface is reached here over loopback.
    for (const char* any : {"tcp://0.0.0.0:", "tcp://*:"}) {
        if (o.lecture.endpoint.rfind(any, 0) == 0)
            o.lecture.endpoint = "tcp://127.0.0.1:" + o.lecture.endpoint.substr(std::strlen(any));
    }
    if (!lecture.secret.empty()) {
        o.keys = {curvePublicKeyOf(lecture.secret).value_or(""), lecture.secret};
    } else {
        o.keys = generateCurveKeyPair();
        guard.allowKey(o.keys.publicKey);
    }
    o.guard = &guard;
    return o;
}

LectureWebServer::LectureWebServer(LectureWebOptions options)
    : _impl(std::make_unique<Impl>(std::move(options))) {}

LectureWebServer::~LectureWebServer() {
    if (_impl->thread) {
        _impl->thread->quit();
        _impl->thread->wait();
    }
}

Result<> LectureWebServer::start() {
    Impl& p = *_impl;
    const auto address = parseListen(p.options.listen);
    if (!address) {
        return Failure{"--web wants PORT or HOST:PORT (a numeric address), not '" +
                       p.options.listen + "'"};
    }
    p.address = *address;
    if (!p.options.guard) {
        return Failure{"browsers can only watch a lecture this process presents or relays"};
    }
    if (p.options.certificatePath.empty() != p.options.privateKeyPath.empty()) {
        return Failure{"--web-cert and --web-key go together"};
    }
    p.tls = !p.options.certificatePath.empty();
    if (p.tls) {
        const auto cert = readFile(QString::fromStdString(p.options.certificatePath));
        const auto key = readFile(QString::fromStdString(p.options.privateKeyPath));
        if (cert)
            p.certificate = QSslCertificate(*cert, QSsl::Pem);
        if (key)
            p.privateKey = QSslKey(*key, QSsl::Rsa, QSsl::Pem);
        if (key && p.privateKey.isNull())
            p.privateKey = QSslKey(*key, QSsl::Ec, QSsl::Pem);
        if (!cert || p.certificate.isNull()) {
            return Failure{"cannot read the certificate " + p.options.certificatePath + " (PEM)"};
        }
        if (!key || p.privateKey.isNull()) {
            return Failure{"cannot read the private key " + p.options.privateKeyPath +
                           " (PEM, RSA or EC, not encrypted)"};
        }
    } else if (!p.address.host.isLoopback()) {
        if (!p.options.insecure) {
            return Failure{
                "serving browsers beyond this machine needs TLS (--web-cert FILE --web-key "
                "FILE), or --web-insecure to send the lecture and its secret unencrypted"};
        }
        p.log(
            "WARNING: serving browsers over plain HTTP (--web-insecure): the lecture and "
            "the secret in its links cross the network unencrypted");
    }
    const QString three = QStringLiteral(NUBUCK_THREE_JS_DIR);
    const struct {
        const char* path;
        QString file;
        const char* mime;
    } files[] = {
        {"/", ":/nubuck-web/index.html", "text/html; charset=utf-8"},
        {"/nubuck-web.js", ":/nubuck-web/nubuck-web.js", "text/javascript; charset=utf-8"},
        {"/three.min.js", three + "/build/three.min.js", "text/javascript; charset=utf-8"},
        {"/OrbitControls.js", three + "/examples/js/controls/OrbitControls.js",
         "text/javascript; charset=utf-8"},
    };
    for (const auto& f : files) {
        const auto bytes = readFile(f.file);
        if (!bytes) {
            return Failure{"cannot read " + f.file.toStdString() +
                           " for the web page (three.js is Debian's package libjs-three)"};
        }
        p.assets[QString::fromLatin1(f.path)] = Asset{f.mime, *bytes};
    }
    auto* thread = new WebThread(p);
    p.thread.reset(thread);
    std::future<std::string> started = thread->started.get_future();
    thread->start();
    std::string error = started.get();
    if (!error.empty()) {
        thread->wait();
        p.thread.reset();
        return Failure{std::move(error)};
    }
    return {};
}

std::string LectureWebServer::url() const {
    const Impl& p = *_impl;
    std::string host = p.address.host.toString().toStdString();
    if (p.address.host == QHostAddress::AnyIPv4 || p.address.host == QHostAddress::AnyIPv6 ||
        p.address.host == QHostAddress::Any)
        host = QHostInfo::localHostName().toStdString();
    else if (p.address.host.protocol() == QAbstractSocket::IPv6Protocol)
        host = "[" + host + "]";
    return std::string(p.tls ? "https://" : "http://") + host + ":" + std::to_string(p.port) + "/";
}

std::string LectureWebServer::studentLink(const std::string& secret) const {
    if (secret.empty())
        return url() + "#secret=<the student's own secret key, 64 hex digits>";
    return url() + "#secret=" + hexOfCurveKey(secret);
}

std::vector<std::string> LectureWebServer::takeLog() {
    std::lock_guard lock(_impl->mutex);
    std::vector<std::string> out;
    out.swap(_impl->lines);
    return out;
}

int LectureWebServer::browsers() const {
    return _impl->watching;
}

}  // namespace nb::viewer
