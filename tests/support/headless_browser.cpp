#include "headless_browser.h"

#include <map>
#include <thread>

#include <QtCore/QCoreApplication>
#include <QtCore/QElapsedTimer>
#include <QtCore/QEventLoop>
#include <QtCore/QJsonArray>
#include <QtCore/QJsonDocument>
#include <QtCore/QJsonObject>
#include <QtCore/QProcess>
#include <QtCore/QRegularExpression>
#include <QtCore/QTimer>
#include <QtWebSockets/QWebSocket>

namespace nb::testsupport {

namespace {

QCoreApplication& application() {
    static int argc = 1;
    static char name[] = "nubuck-test";
    static char* argv[] = {name, nullptr};
    if (QCoreApplication::instance() == nullptr)
        static QCoreApplication app(argc, argv);
    return *QCoreApplication::instance();
}

}  // namespace

class HeadlessBrowser::Impl {
public:
    QProcess chromium;
    QWebSocket devtools;
    std::string error;
    int nextId = 0;
    std::map<int, QJsonObject> replies;
    std::map<int, QString> sessions;  // page -> DevTools session

    // Sends one DevTools command and waits for its reply (events are dropped).
    std::optional<QJsonObject> command(const QString& method, const QJsonObject& params,
                                       const QString& session = {},
                                       std::chrono::milliseconds limit = std::chrono::seconds(30)) {
        if (devtools.state() != QAbstractSocket::ConnectedState) {
            error = "the browser's DevTools connection is closed";
            return std::nullopt;
        }
        const int id = ++nextId;
        QJsonObject message{{"id", id}, {"method", method}, {"params", params}};
        if (!session.isEmpty())
            message["sessionId"] = session;
        devtools.sendTextMessage(
            QString::fromUtf8(QJsonDocument(message).toJson(QJsonDocument::Compact)));
        QElapsedTimer clock;
        clock.start();
        while (!replies.count(id) && clock.elapsed() < limit.count() &&
               devtools.state() == QAbstractSocket::ConnectedState) {
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
            QCoreApplication::sendPostedEvents();
        }
        auto it = replies.find(id);
        if (it == replies.end()) {
            error = "no reply to " + method.toStdString();
            return std::nullopt;
        }
        QJsonObject reply = it->second;
        replies.erase(it);
        if (reply.contains("error")) {
            error = method.toStdString() + ": " +
                    QJsonDocument(reply["error"].toObject())
                        .toJson(QJsonDocument::Compact)
                        .toStdString();
            return std::nullopt;
        }
        return reply["result"].toObject();
    }
};

HeadlessBrowser::HeadlessBrowser(const std::string& workDir,
                                 const std::vector<std::string>& extraArguments)
    : _impl(std::make_unique<Impl>()) {
    application();
    Impl& b = *_impl;
    QStringList arguments{
        "--headless",
        "--no-sandbox",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--remote-debugging-port=0",
        "--no-first-run",
        "--no-default-browser-check",
        "--disable-background-timer-throttling",
        "--disable-renderer-backgrounding",
        "--disable-backgrounding-occluded-windows",
        "--hide-scrollbars",
        "--user-data-dir=" + QString::fromStdString(workDir + "/chromium-profile"),
    };
    for (const std::string& a : extraArguments)
        arguments << QString::fromStdString(a);
    arguments << "about:blank";
    b.chromium.setProcessChannelMode(QProcess::SeparateChannels);
    b.chromium.setStandardOutputFile(QProcess::nullDevice());
    b.chromium.start("chromium", arguments);
    if (!b.chromium.waitForStarted(10000)) {
        b.error = "cannot start chromium (Debian's package chromium): " +
                  b.chromium.errorString().toStdString();
        return;
    }
    // "DevTools listening on ws://127.0.0.1:PORT/devtools/browser/ID" on its standard error.
    const QRegularExpression listening("DevTools listening on (ws://\\S+)");
    QString seen;
    QElapsedTimer clock;
    clock.start();
    QString url;
    while (url.isEmpty() && clock.elapsed() < 30000 && b.chromium.state() == QProcess::Running) {
        b.chromium.waitForReadyRead(200);
        seen += QString::fromUtf8(b.chromium.readAllStandardError());
        const auto match = listening.match(seen);
        if (match.hasMatch())
            url = match.captured(1);
    }
    if (url.isEmpty()) {
        b.error = "chromium did not open its DevTools port: " + seen.right(2000).toStdString();
        return;
    }
    QObject::connect(&b.devtools, &QWebSocket::textMessageReceived, [&b](const QString& text) {
        const QJsonObject message = QJsonDocument::fromJson(text.toUtf8()).object();
        if (message.contains("id"))
            b.replies[message["id"].toInt()] = message;
    });
    b.devtools.setMaxAllowedIncomingMessageSize(256u << 20);
    b.devtools.open(QUrl(url));
    clock.restart();
    while (b.devtools.state() != QAbstractSocket::ConnectedState && clock.elapsed() < 10000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (b.devtools.state() != QAbstractSocket::ConnectedState)
        b.error = "cannot reach chromium's DevTools at " + url.toStdString();
}

HeadlessBrowser::~HeadlessBrowser() {
    Impl& b = *_impl;
    if (b.devtools.state() == QAbstractSocket::ConnectedState)
        b.command("Browser.close", {}, {}, std::chrono::seconds(5));
    b.devtools.abort();
    if (b.chromium.state() != QProcess::NotRunning) {
        if (!b.chromium.waitForFinished(5000)) {
            b.chromium.kill();
            b.chromium.waitForFinished(5000);
        }
    }
}

bool HeadlessBrowser::ok() const {
    return _impl->devtools.state() == QAbstractSocket::ConnectedState;
}

std::string HeadlessBrowser::error() const {
    return _impl->error;
}

std::optional<int> HeadlessBrowser::open(const std::string& url, int width, int height) {
    Impl& b = *_impl;
    const auto target = b.command(
        "Target.createTarget",
        {{"url", "about:blank"}, {"newWindow", true}, {"width", width}, {"height", height}});
    if (!target)
        return std::nullopt;
    const auto attached = b.command("Target.attachToTarget",
                                    {{"targetId", (*target)["targetId"]}, {"flatten", true}});
    if (!attached)
        return std::nullopt;
    const QString session = (*attached)["sessionId"].toString();
    if (!b.command(
            "Emulation.setDeviceMetricsOverride",
            {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}},
            session) ||
        !b.command("Page.enable", {}, session) ||
        !b.command("Page.navigate", {{"url", QString::fromStdString(url)}}, session))
        return std::nullopt;
    const int page = int(b.sessions.size()) + 1;
    b.sessions[page] = session;
    return page;
}

std::optional<std::string> HeadlessBrowser::evaluate(int page, const std::string& expression) {
    Impl& b = *_impl;
    if (!b.sessions.count(page)) {
        b.error = "no page " + std::to_string(page);
        return std::nullopt;
    }
    const auto result = b.command("Runtime.evaluate",
                                  {{"expression", QString::fromStdString(expression)},
                                   {"returnByValue", true},
                                   {"awaitPromise", true}},
                                  b.sessions[page]);
    if (!result)
        return std::nullopt;
    if (result->contains("exceptionDetails")) {
        b.error = QJsonDocument((*result)["exceptionDetails"].toObject())
                      .toJson(QJsonDocument::Compact)
                      .toStdString();
        return std::nullopt;
    }
    const QJsonValue value = (*result)["result"].toObject()["value"];
    QJsonArray wrapper{value};
    // The value alone: strip the array's brackets.
    const QByteArray json = QJsonDocument(wrapper).toJson(QJsonDocument::Compact);
    return json.mid(1, json.size() - 2).toStdString();
}

bool HeadlessBrowser::waitFor(int page, const std::string& expression,
                              std::chrono::milliseconds limit) {
    QElapsedTimer clock;
    clock.start();
    do {
        const auto value = evaluate(page, "!!(" + expression + ")");
        if (value && *value == "true")
            return true;
        QElapsedTimer nap;
        nap.start();
        while (nap.elapsed() < 50)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    } while (clock.elapsed() < limit.count());
    return false;
}

std::optional<std::vector<unsigned char>> HeadlessBrowser::screenshot(int page) {
    Impl& b = *_impl;
    if (!b.sessions.count(page))
        return std::nullopt;
    const auto result = b.command("Page.captureScreenshot", {{"format", "png"}}, b.sessions[page]);
    if (!result)
        return std::nullopt;
    const QByteArray png = QByteArray::fromBase64((*result)["data"].toString().toLatin1());
    return std::vector<unsigned char>(png.begin(), png.end());
}

}  // namespace nb::testsupport
