// Browser students: a real presenter (`nubuck --lecture ... --web`) and a real relay
// (`nubuck-relay --web`) serve the page to real headless Chromium; the page's copy of the
// world (what it reports on window.nubuck) matches the presenter's, its picture matches
// the presenter's own screenshot of the same camera, and a one-vertex move reaches it.
// Hostile HTTP requests and WebSocket garbage are refused without harm to the lecture.
#include <gtest/gtest.h>

#include <QtCore/QCoreApplication>
#include <QtCore/QElapsedTimer>
#include <QtGui/QImage>
#include <QtNetwork/QTcpSocket>
#include <QtWebSockets/QWebSocket>

#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <thread>

#include "child_process.h"
#include "client_session.h"
#include "headless_browser.h"
#include "lecture_ports.h"
#include "nb/nb.h"
#include "scene_pixels.h"
#include "triangle_fan.h"

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::connectTo;
using testsupport::eventually;
using testsupport::freePortPair;
using testsupport::HeadlessBrowser;
using testsupport::requiredEnv;
using testsupport::TempDir;
using testsupport::triangleFan;
using namespace std::chrono_literals;

constexpr int kWidth = 480;
constexpr int kHeight = 360;

// The link the process's log prints after "browsers watch the lecture at ".
std::string browserLink(ChildProcess& process) {
    std::string link;
    eventually([&] {
        std::smatch m;
        const std::string log = process.output();
        static const std::regex line("browsers watch the lecture at (\\S+)");
        if (std::regex_search(log, m, line))
            link = m[1];
        return !link.empty();
    });
    return link;
}

// The JSON number `name` of the page's counts().
long countOf(HeadlessBrowser& browser, int page, const std::string& name) {
    const auto v = browser.evaluate(page, "window.nubuck.counts()." + name);
    return v ? std::stol(*v) : -1;
}

// Pixels of the view that are not background, as a mask (the status bar's rows left out).
std::vector<bool> sceneMask(const QImage& image, int rows) {
    std::vector<bool> mask;
    for (int y = 0; y < rows; ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            mask.push_back(
                testsupport::offBackground({qRed(p), qGreen(p), qBlue(p)}, y, image.height(), 24));
        }
    }
    return mask;
}

struct Presenter {
    TempDir dir;
    int port = freePortPair();
    int webPort = freePortPair();
    ChildProcess viewer;
    std::string link;

    explicit Presenter(std::vector<std::string> extra = {}) {
        std::vector<std::string> args{
            "--lecture", lecture(),
            "--web",     "127.0.0.1:" + std::to_string(webPort),
            "--size",    std::to_string(kWidth) + "x" + std::to_string(kHeight)};
        args.insert(args.end(), extra.begin(), extra.end());
        viewer = testsupport::startViewer(dir, dir.endpoint("presenter"), false, args);
        link = browserLink(viewer);
    }
    std::string lecture() const { return "tcp://127.0.0.1:" + std::to_string(port); }
    std::string joinLine() const {
        std::smatch m;
        const std::string log = viewer.output();
        static const std::regex line("nubuck --join \"([^\"]+)\"");
        return std::regex_search(log, m, line) ? std::string(m[1]) : std::string();
    }
};

TEST(WebLectureTest, PageHoldsThePresentersWorldLooksLikeItAndFollowsAMove) {
    Presenter room;
    ASSERT_FALSE(room.link.empty()) << room.viewer.output();
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    Graph fan = triangleFan(48, 0.3);
    MeshProperties properties;
    properties.name = "fan";
    const MeshId mesh = teacher.createMesh(fan, properties);
    Graph points;
    for (int i = 0; i < 10; ++i)
        points.addVertex(Vec3{-1.2 + 0.25 * i, 1.1, 0});
    MeshProperties pointProperties;
    pointProperties.name = "points";
    pointProperties.renderMode = RenderMode::Vertices;
    teacher.createMesh(points, pointProperties);
    TextProperties label;
    label.text = "step 1";
    teacher.createText(label);
    Camera camera;
    camera.eye = {0.4, -2.2, 3.0};
    camera.target = {0, 0, 0};
    camera.up = {0, 0, 1};
    teacher.setCamera(camera);
    ASSERT_TRUE(teacher.trySync());

    // The presenter's own screenshot of its camera, at the page's size (taken before the
    // browser starts: rendering it must not compete with the browser for the CPU).
    ScreenshotRequest request;
    request.width = kWidth;
    request.height = kHeight;
    request.returnPng = true;
    Result<Screenshot> shot = teacher.tryScreenshot(request);
    ASSERT_TRUE(shot) << shot.error().message;
    const QImage presented = QImage::fromData(shot->png.data(), int(shot->png.size()));

    HeadlessBrowser browser(room.dir.path());
    ASSERT_TRUE(browser.ok()) << browser.error();
    const auto page = browser.open(room.link, kWidth, kHeight);
    ASSERT_TRUE(page) << browser.error();
    ASSERT_TRUE(browser.waitFor(*page, "window.nubuck && window.nubuck.state === 'live'"))
        << browser.evaluate(*page, "document.getElementById('state').textContent").value_or("?")
        << room.viewer.output();

    // Its world against the presenter's snapshot.
    Result<Snapshot> snapshot = teacher.trySnapshot();
    ASSERT_TRUE(snapshot);
    long vertices = 0, edges = 0, faces = 0;
    for (const MeshSnapshot& m : snapshot->meshes) {
        vertices += long(m.graph.vertexCount());
        edges += long(m.graph.edgeCount());
        faces += long(m.graph.faceCount());
    }
    ASSERT_TRUE(
        browser.waitFor(*page, "window.nubuck.counts().faces === " + std::to_string(faces)));
    EXPECT_EQ(countOf(browser, *page, "meshes"), long(snapshot->meshes.size()));
    EXPECT_EQ(countOf(browser, *page, "texts"), long(snapshot->texts.size()));
    EXPECT_EQ(countOf(browser, *page, "vertices"), vertices);
    EXPECT_EQ(countOf(browser, *page, "edges"), edges);
    EXPECT_EQ(countOf(browser, *page, "faces"), faces);
    const long position =
        std::stol(browser.evaluate(*page, "window.nubuck.sequence").value_or("0"));
    EXPECT_GT(position, 0);
    EXPECT_EQ(browser.evaluate(*page, "window.nubuck.following").value_or(""), "true");

    // Its picture against the presenter's.
    // Once a frame has shown the last update the page applied.
    ASSERT_TRUE(browser.waitFor(*page, "window.nubuck.shownAt[window.nubuck.sequence] !== undefined"));
    const auto png = browser.screenshot(*page);
    ASSERT_TRUE(png) << browser.error();
    const QImage shown = QImage::fromData(png->data(), int(png->size()));
    ASSERT_EQ(shown.size(), presented.size());
    const int rows = kHeight * 85 / 100;  // above the page's status bar
    const std::vector<bool> a = sceneMask(presented, rows), b = sceneMask(shown, rows);
    long both = 0, either = 0, inA = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        both += a[i] && b[i];
        either += a[i] || b[i];
        inA += a[i];
    }
    ASSERT_GT(inA, long(a.size() / 20)) << "the presenter's screenshot shows no scene";
    const double overlap = double(both) / double(either);
    EXPECT_GT(overlap, 0.85) << "the page's scene covers other pixels than the presenter's";
    // Colour: the fan's lit faces come out alike (same lights, same material colour).
    const QRgb mid1 = presented.pixel(kWidth / 2 + 30, kHeight / 2 - 20);
    const QRgb mid2 = shown.pixel(kWidth / 2 + 30, kHeight / 2 - 20);
    EXPECT_NEAR(qRed(mid1), qRed(mid2), 40);
    EXPECT_NEAR(qGreen(mid1), qGreen(mid2), 40);
    EXPECT_NEAR(qBlue(mid1), qBlue(mid2), 40);

    // A one-vertex move reaches the page.
    fan.setPosition(VertexId{3}, Vec3{0.2, 0.3, 1.5});
    teacher.updateMesh(mesh, fan);
    ASSERT_TRUE(teacher.trySync());
    ASSERT_TRUE(browser.waitFor(*page,
                                "(function(){ const p = window.nubuck.vertexOf('fan', 3); "
                                "return p && Math.abs(p[2] - 1.5) < 1e-9; })()"));
    EXPECT_GT(std::stol(browser.evaluate(*page, "window.nubuck.sequence").value_or("0")), position);

    // Orbiting frees the camera; the toggle snaps it back to the presenter's.
    browser.evaluate(*page, "document.getElementById('follow').click()");
    EXPECT_EQ(browser.evaluate(*page, "window.nubuck.following").value_or(""), "false");
    browser.evaluate(*page, "document.getElementById('follow').click()");
    EXPECT_EQ(browser.evaluate(*page, "window.nubuck.following").value_or(""), "true");
    const auto eye = browser.evaluate(*page, "window.nubuck.camera().eye");
    ASSERT_TRUE(eye);
    EXPECT_NE(eye->find("-2.2"), std::string::npos) << *eye;
}

TEST(WebLectureTest, WrongSecretIsRefusedAndARelayServesBrowsersToo) {
    Presenter room;
    ASSERT_FALSE(room.link.empty()) << room.viewer.output();
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    MeshProperties properties;
    properties.name = "fan";
    teacher.createMesh(triangleFan(16), properties);
    ASSERT_TRUE(teacher.trySync());

    const int relayPort = freePortPair(), relayWeb = freePortPair();
    ChildProcess relay(
        requiredEnv("NUBUCK_BIN_DIR") + "/nubuck-relay",
        {"--from", room.joinLine(), "--listen", "tcp://127.0.0.1:" + std::to_string(relayPort),
         "--web", "127.0.0.1:" + std::to_string(relayWeb)},
        room.dir.path() + "/relay.log");
    const std::string relayLink = browserLink(relay);
    ASSERT_FALSE(relayLink.empty()) << relay.output();

    HeadlessBrowser browser(room.dir.path());
    ASSERT_TRUE(browser.ok()) << browser.error();
    std::string wrong =
        room.link.substr(0, room.link.find('#')) + "#secret=" + std::string(64, 'a');
    const auto refused = browser.open(wrong, kWidth, kHeight);
    ASSERT_TRUE(refused);
    EXPECT_TRUE(browser.waitFor(*refused, "window.nubuck && window.nubuck.state === 'refused'"));
    EXPECT_EQ(countOf(browser, *refused, "meshes"), 0);
    EXPECT_TRUE(eventually([&] {
        return room.viewer.output().find("refused a browser") != std::string::npos;
    })) << room.viewer.output();

    const auto viaRelay = browser.open(relayLink, kWidth, kHeight);
    ASSERT_TRUE(viaRelay);
    ASSERT_TRUE(browser.waitFor(*viaRelay,
                                "window.nubuck.state === 'live' && "
                                "window.nubuck.counts().faces === 16"))
        << relay.output();
    // A change on the presenter travels presenter -> relay -> page.
    TextProperties text;
    text.text = "via the relay";
    teacher.createText(text);
    ASSERT_TRUE(teacher.trySync());
    EXPECT_TRUE(browser.waitFor(*viaRelay, "window.nubuck.counts().texts === 1"));
}

// Spins Qt's loop until `done` or `limit`.
bool spinUntil(const std::function<bool()>& done, std::chrono::milliseconds limit = 10s) {
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < limit.count())
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

// One HTTP exchange on a raw socket: the reply's first line ("" when the server closed).
std::string rawRequest(int port, const QByteArray& request) {
    QTcpSocket socket;
    socket.connectToHost("127.0.0.1", quint16(port));
    if (!socket.waitForConnected(5000))
        return "no connection";
    socket.write(request);
    socket.waitForBytesWritten(5000);
    QByteArray reply;
    QElapsedTimer clock;
    clock.start();
    while (!reply.contains("\r\n") && clock.elapsed() < 5000 &&
           socket.state() == QAbstractSocket::ConnectedState) {
        socket.waitForReadyRead(200);
        reply += socket.readAll();
    }
    return reply.left(reply.indexOf("\r\n")).toStdString();
}

TEST(WebLectureTest, HostileRequestsAndWebSocketGarbageAreRefused) {
    Presenter room;
    ASSERT_FALSE(room.link.empty()) << room.viewer.output();
    HeadlessBrowser browser(room.dir.path());  // also makes the Qt application
    ASSERT_TRUE(browser.ok()) << browser.error();
    const int web = room.webPort;

    EXPECT_NE(rawRequest(web, "GET /../../etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n").find("404"),
              std::string::npos);
    EXPECT_NE(
        rawRequest(web, "GET /%2e%2e/%2e%2e/etc/passwd HTTP/1.1\r\nHost: x\r\n\r\n").find("404"),
        std::string::npos);
    EXPECT_NE(rawRequest(web, "GET /viewer.log HTTP/1.1\r\nHost: x\r\n\r\n").find("404"),
              std::string::npos);
    const QByteArray huge =
        "GET / HTTP/1.1\r\nHost: x\r\nX-Junk: " + QByteArray(1 << 20, 'a') + "\r\n\r\n";
    EXPECT_EQ(rawRequest(web, huge).find("200"), std::string::npos) << "a 1 MiB header was served";
    EXPECT_EQ(rawRequest(web, "\x01\x02garbage\r\n\r\n").find("200"), std::string::npos);

    // Garbage on the WebSocket port: raw bytes, then WebSocket messages that are not the
    // page's: each ends its connection.
    EXPECT_EQ(rawRequest(web + 1, QByteArray(4096, '\xff')).find("101"), std::string::npos);
    const QUrl socketUrl(QString("ws://127.0.0.1:%1/").arg(web + 1));
    for (const char* garbage : {"not json", R"({"update":{}})", R"({"hello":{"secret":"zz"}})"}) {
        QWebSocket ws;
        bool closed = false;
        QObject::connect(&ws, &QWebSocket::disconnected, [&] { closed = true; });
        ws.open(socketUrl);
        ASSERT_TRUE(spinUntil([&] { return ws.state() == QAbstractSocket::ConnectedState; }));
        ws.sendTextMessage(QString::fromUtf8(garbage));
        EXPECT_TRUE(spinUntil([&] { return closed; })) << garbage;
    }
    {
        QWebSocket ws;
        bool closed = false;
        QObject::connect(&ws, &QWebSocket::disconnected, [&] { closed = true; });
        ws.open(socketUrl);
        ASSERT_TRUE(spinUntil([&] { return ws.state() == QAbstractSocket::ConnectedState; }));
        ws.sendBinaryMessage(QByteArray(100000, '\x07'));  // binary, and over the size limit
        EXPECT_TRUE(spinUntil([&] { return closed; }));
    }
    EXPECT_TRUE(eventually([&] {
        return room.viewer.output().find("closed the connection of a browser") != std::string::npos;
    })) << room.viewer.output();

    // The lecture goes on: a real page still joins and sees a change.
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    const auto page = browser.open(room.link, kWidth, kHeight);
    ASSERT_TRUE(page);
    ASSERT_TRUE(browser.waitFor(*page, "window.nubuck.state === 'live'")) << room.viewer.output();
    teacher.createMesh(triangleFan(8), MeshProperties{});
    ASSERT_TRUE(teacher.trySync());
    EXPECT_TRUE(browser.waitFor(*page, "window.nubuck.counts().faces === 8"));
    EXPECT_TRUE(room.viewer.running());
}

TEST(WebLectureTest, PlainHttpBeyondLoopbackNeedsTlsOrAnExplicitInsecureFlag) {
    TempDir dir;
    const int port = freePortPair(), web = freePortPair();
    const std::string lecture = "tcp://127.0.0.1:" + std::to_string(port);
    ChildProcess refused =
        testsupport::startViewer(dir, dir.endpoint("refused"), false,
                                 {"--lecture", lecture, "--web", "0.0.0.0:" + std::to_string(web)});
    EXPECT_EQ(refused.wait(30s), 1);
    EXPECT_NE(refused.output().find("needs TLS"), std::string::npos) << refused.output();

    ChildProcess insecure = testsupport::startViewer(
        dir, dir.endpoint("insecure"), false,
        {"--lecture", lecture, "--web", "0.0.0.0:" + std::to_string(web), "--web-insecure"});
    EXPECT_FALSE(browserLink(insecure).empty()) << insecure.output();
    EXPECT_NE(insecure.output().find("WARNING: serving browsers over plain HTTP"),
              std::string::npos);
    insecure.stop();

    // With a certificate: the page and its WebSocket over TLS.
    const std::string cert = dir.path() + "/cert.pem", key = dir.path() + "/key.pem";
    ChildProcess openssl("/usr/bin/openssl",
                         {"req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", key, "-out",
                          cert, "-days", "2", "-subj", "/CN=localhost"},
                         dir.path() + "/openssl.log");
    ASSERT_EQ(openssl.wait(60s), 0) << openssl.output();
    const int tlsPort = freePortPair(), tlsWeb = freePortPair();
    ChildProcess tls = testsupport::startViewer(
        dir, dir.endpoint("tls"), false,
        {"--lecture", "tcp://127.0.0.1:" + std::to_string(tlsPort), "--web",
         "0.0.0.0:" + std::to_string(tlsWeb), "--web-cert", cert, "--web-key", key});
    const std::string link = browserLink(tls);
    ASSERT_NE(link.find("https://"), std::string::npos) << tls.output();
    // The link names this machine; the test reaches it over loopback.
    const std::string local =
        "https://127.0.0.1:" + std::to_string(tlsWeb) + "/" + link.substr(link.find('#'));
    HeadlessBrowser browser(dir.path(), {"--ignore-certificate-errors"});
    ASSERT_TRUE(browser.ok()) << browser.error();
    const auto page = browser.open(local, kWidth, kHeight);
    ASSERT_TRUE(page);
    EXPECT_TRUE(browser.waitFor(*page, "window.nubuck && window.nubuck.state === 'live'"))
        << tls.output();
}

}  // namespace
}  // namespace nb
