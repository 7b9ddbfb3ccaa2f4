#include "classroom_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <zmq.hpp>

#include "child_process.h"
#include "nb/session.h"
#include "tests/support/headless_browser.h"
#include "tests/support/lecture_ports.h"
#include "viewer/core/lecture_keys.h"
#include "viewer/net/lecture_codec.h"

namespace nb::bench {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using testsupport::freePortPair;
using viewer::CurveKeyPair;
using viewer::formatJoinAddress;
using viewer::generateCurveKeyPair;
using viewer::JoinAddress;
using viewer::writeKeyFile;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

double percentile99(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    if (v.empty())
        return 0.0;
    return v[std::min(v.size() - 1, std::size_t(std::ceil(0.99 * double(v.size())) - 1))];
}

std::optional<nb::Session> connect(const std::string& endpoint, const std::string& name,
                                   std::string& error) {
    nb::ConnectOptions options;
    options.endpoint = endpoint;
    options.clientName = name;
    options.connectTimeout = 30s;
    options.requestTimeout = 120s;
    options.heartbeatTimeout = 60s;
    options.reconnect = false;
    options.errorHandler = [](const nb::Error&) {};
    nb::Result<nb::Session> s = nb::Session::tryConnect(options);
    if (!s) {
        error = "cannot connect to " + endpoint + ": " + s.error().describe();
        return std::nullopt;
    }
    return std::move(s).value();
}

// A presenter with a `vertices`-point world and a marker text that follows every move (a
// student that shows the marker's text has applied the move before it: updates apply in
// order). Students are asked for the marker only, so a probe costs no world hash.
struct Classroom {
    const BenchConfig& config;
    testsupport::TempDir dir;
    std::string error;
    int port = 0;
    std::optional<testsupport::ChildProcess> presenter;
    std::optional<nb::Session> teacher;
    nb::Graph graph;
    nb::MeshId mesh;
    nb::TextId marker;
    int moves = 0;
    std::string joinLine;  // the presenter's
    std::vector<testsupport::ChildProcess> relays;
    std::vector<std::string> relayLines;
    std::vector<testsupport::ChildProcess> students;
    std::vector<nb::Session> watchers;
    std::vector<std::string> studentTraces;  // per watcher: its student's --lecture-trace

    std::vector<std::string> presenterArguments;  // besides the lecture's
    CurveKeyPair studentKeys;

    explicit Classroom(const BenchConfig& c) : config(c) {}

    bool start(std::size_t vertices) {
        port = freePortPair();
        CurveKeyPair presenterKeys = generateCurveKeyPair();
        studentKeys = generateCurveKeyPair();
        if (port == 0 || !writeKeyFile(dir.path() + "/p.key", presenterKeys, &error) ||
            !writeKeyFile(dir.path() + "/s.key", studentKeys, &error)) {
            error = error.empty() ? "no free port pair" : error;
            return false;
        }
        std::ofstream(dir.path() + "/allow") << studentKeys.publicKey << "\n";
        const std::string lecture = "tcp://127.0.0.1:" + std::to_string(port);
        std::vector<std::string> argv{config.viewerBinary,
                                      "--headless",
                                      "--no-render",
                                      "--no-operators",
                                      "--quiet",
                                      "--listen",
                                      dir.endpoint("p"),
                                      "--lecture",
                                      lecture,
                                      "--lecture-key",
                                      dir.path() + "/p.key",
                                      "--allow",
                                      dir.path() + "/allow",
                                      "--no-secret",
                                      "--lecture-trace",
                                      tracePath("p")};
        argv.insert(argv.end(), presenterArguments.begin(), presenterArguments.end());
        presenter = testsupport::ChildProcess::spawn(argv);
        if (!presenter) {
            error = "cannot start the presenter " + config.viewerBinary;
            return false;
        }
        teacher = connect(dir.endpoint("p"), "teacher", error);
        if (!teacher)
            return false;
        for (std::size_t i = 0; i < vertices; ++i) {
            const double t = double(i);
            graph.addVertex(nb::Vec3{std::cos(t), std::sin(t), t * 1e-6});
        }
        nb::MeshProperties properties;
        properties.name = "points";
        mesh = teacher->createMesh(graph, properties);
        nb::TextProperties text;
        text.text = "0";
        marker = teacher->createText(text);
        if (!teacher->trySync()) {
            error = "the presenter did not take the world";
            return false;
        }
        JoinAddress a;
        a.endpoint = lecture;
        a.serverKey = presenterKeys.publicKey;
        joinLine = formatJoinAddress(a);
        return true;
    }

    bool startRelays(int count) {
        for (int r = 0; r < count; ++r) {
            const int relayPort = freePortPair();
            CurveKeyPair keys = generateCurveKeyPair();
            const std::string keyFile = dir.path() + "/r" + std::to_string(r) + ".key";
            if (relayPort == 0 || !writeKeyFile(keyFile, keys, &error))
                return false;
            JoinAddress a;
            a.endpoint = "tcp://127.0.0.1:" + std::to_string(relayPort);
            a.serverKey = keys.publicKey;
            auto relay = testsupport::ChildProcess::spawn(
                {config.relayBinary, "--from", joinLine, "--key", dir.path() + "/s.key", "--listen",
                 a.endpoint, "--relay-key", keyFile, "--allow", dir.path() + "/allow",
                 "--no-secret"});
            if (!relay) {
                error = "cannot start " + config.relayBinary;
                return false;
            }
            relays.push_back(std::move(*relay));
            relayLines.push_back(formatJoinAddress(a));
        }
        return true;
    }

    std::string tracePath(const std::string& name) const {
        return dir.path() + "/" + name + ".trace";
    }

    // Starts `count` students at `line` (numbered from `first`) and connects to each.
    bool addStudents(std::size_t count, const std::string& line, std::size_t first) {
        for (std::size_t i = 0; i < count; ++i) {
            const std::string name = "s" + std::to_string(first + i);
            auto student = testsupport::ChildProcess::spawn(
                {config.viewerBinary, "--headless", "--no-render", "--no-operators", "--quiet",
                 "--listen", dir.endpoint(name), "--join", line, "--key", dir.path() + "/s.key",
                 "--lecture-trace", tracePath(name)});
            if (!student) {
                error = "cannot start a student";
                return false;
            }
            students.push_back(std::move(*student));
        }
        for (std::size_t i = 0; i < count; ++i) {
            const std::string name = "s" + std::to_string(first + i);
            auto w = connect(dir.endpoint(name), "probe", error);
            if (!w)
                return false;
            watchers.push_back(std::move(*w));
            studentTraces.push_back(tracePath(name));
        }
        return true;
    }

    // The marker's text as student `i` shows it ("" when it has no world yet).
    std::string markerOf(std::size_t i) {
        const nb::EntityRef ref{nb::EntityKind::Text, marker.value(), teacher->clientInstance()};
        nb::Result<nb::Snapshot> s = watchers[i].trySnapshot(std::span(&ref, 1));
        if (!s || s->texts.empty())
            return "";
        return s->texts[0].properties.text.value_or("");
    }

    // Seconds from `start` until every student in [from, to) shows `text` (each entry: one
    // student's arrival); empty when one did not within `limit`.
    std::optional<std::vector<double>> arrivals(std::size_t from, std::size_t to,
                                                const std::string& text, Clock::time_point start,
                                                std::chrono::seconds limit) {
        std::vector<double> seen(to - from, -1.0);
        std::size_t left = to - from;
        while (left > 0) {
            for (std::size_t i = from; i < to; ++i) {
                if (seen[i - from] >= 0)
                    continue;
                if (markerOf(i) == text) {
                    seen[i - from] = secondsSince(start);
                    --left;
                }
            }
            if (left > 0 && Clock::now() - start > limit) {
                error = std::to_string(left) + " students did not show the move within " +
                        std::to_string(limit.count()) + " s";
                return std::nullopt;
            }
        }
        return seen;
    }

    // One vertex moved, then the marker set; the presenter's own time until both are in
    // its world (its trySync).
    double move() {
        ++moves;
        graph.setPosition(nb::VertexId{std::uint32_t(moves % 97)},
                          nb::Vec3{2.0 + moves * 1e-3, 0.5, 0.25});
        const Clock::time_point start = Clock::now();
        teacher->updateMesh(mesh, graph);
        (void)teacher->trySync();
        const double own = secondsSince(start);
        nb::TextProperties text;
        text.text = std::to_string(moves);
        teacher->setTextProperties(marker, text);
        (void)teacher->trySync();
        return own;
    }
};

// Presenter-only move times (the direct vertex_move path of this run).
std::vector<double> ownMoves(Classroom& room, int count) {
    std::vector<double> times;
    for (int i = 0; i < count; ++i)
        times.push_back(room.move());
    return times;
}

std::int64_t nanosecondsOf(Clock::time_point t) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}

// The students' arrival times of the moves, each from the student's own trace (when it
// applied the move's update) against the move's start; the move's update is the first the
// presenter published after the start. A student that took the move in a snapshot instead
// (a resync) has no line for it: its probe's time stands in, and `fromProbes` counts them.
struct MoveArrivals {
    std::vector<double> traced;  // seconds, move by move, student by student
    std::vector<double> probed;  // the same, as the marker probe saw them
    std::size_t fromProbes = 0;
};

MoveArrivals traceArrivals(const Classroom& room, std::size_t from, std::size_t to,
                           const std::vector<Clock::time_point>& starts,
                           const std::vector<double>& probed) {
    MoveArrivals result;
    result.probed = probed;
    const auto published = testsupport::readLectureTrace(room.tracePath("p"));
    std::vector<std::map<std::uint64_t, std::int64_t>> applied;
    for (std::size_t i = from; i < to; ++i)
        applied.push_back(testsupport::readLectureTrace(room.studentTraces[i]));
    for (std::size_t m = 0; m < starts.size(); ++m) {
        const std::int64_t start = nanosecondsOf(starts[m]);
        std::optional<std::uint64_t> update;
        for (const auto& [sequence, ns] : published) {
            if (ns >= start) {
                update = sequence;
                break;
            }
        }
        for (std::size_t i = 0; i < applied.size(); ++i) {
            const double probe = probed[m * applied.size() + i];
            const auto it = update ? applied[i].find(*update) : applied[i].end();
            if (it == applied[i].end()) {
                result.traced.push_back(probe);
                ++result.fromProbes;
            } else {
                result.traced.push_back(double(it->second - start) / 1e9);
            }
        }
    }
    return result;
}

// Moves with every student in [from, to) joined; the arrivals from the students' traces,
// and the presenter's own move times in `own`.
std::optional<MoveArrivals> studentMoves(Classroom& room, int count, std::size_t from,
                                         std::size_t to, std::vector<double>& own) {
    std::vector<Clock::time_point> starts;
    std::vector<double> probed;
    for (int i = 0; i < count; ++i) {
        const Clock::time_point start = Clock::now();
        starts.push_back(start);
        own.push_back(room.move());
        auto seen = room.arrivals(from, to, std::to_string(room.moves), start, 60s);
        if (!seen)
            return std::nullopt;
        probed.insert(probed.end(), seen->begin(), seen->end());
    }
    return traceArrivals(room, from, to, starts, probed);
}

// What the note says of how the arrivals were taken.
std::string arrivalNote(const MoveArrivals& a) {
    return "each student's own time of applying the move's update (--lecture-trace, the "
           "machine's monotonic clock) from the client's call; " +
           std::to_string(a.fromProbes) +
           " taken from a snapshot instead (their probe times used); p99 as the marker probe "
           "saw it: " +
           std::to_string(percentile99(a.probed) * 1e3) + " ms";
}

Figure figure(std::string name, std::string description, std::optional<double> value,
              std::string unit, std::string baselineName, std::optional<double> baseline,
              GoalKind kind, double goal, std::string note) {
    Figure f;
    f.name = std::move(name);
    f.description = std::move(description);
    f.value = value;
    f.unit = std::move(unit);
    f.baselineName = std::move(baselineName);
    f.baseline = baseline;
    f.baselineUnit = "s";
    f.goalKind = kind;
    f.goal = goal;
    f.note = std::move(note);
    return f;
}

// The bytes a student receives for one moved vertex: the presenter's own encoding of the
// move (the same LectureEncoder), plus CURVE's framing of one message (a MESSAGE command:
// 8-byte name, 8-byte nonce, 16-byte MAC, 1 flags byte, and ZMTP's 2-byte frame header).
double lectureBytesPerMove() {
    viewer::World world;
    viewer::net::LectureEncoder encoder(1234567, world);
    world.addJournal(&encoder);
    world.clientConnected(viewer::ClientInstance{0x1234567812345678ull}, "teacher");
    const viewer::MeshKey key{viewer::ClientInstance{0x1234567812345678ull}, 1};
    (void)world.createMesh(key, {});
    viewer::GraphDiffView add;
    const double xyz[] = {0, 0, 0};
    add.addedVertices.positions = xyz;
    (void)world.applyGraphDiff(key, add);
    for (int i = 0; i < 200; ++i)
        (void)world.moveVertices(key, std::vector<std::uint32_t>{0}, std::vector<double>{1, 2, 3});
    (void)encoder.takeUpdates();
    (void)world.moveVertices(key, std::vector<std::uint32_t>{0}, std::vector<double>{2, 0.5, 0.25});
    const std::vector<std::string> frames = encoder.takeUpdates();
    world.removeJournal(&encoder);
    return frames.size() == 1 ? double(frames[0].size() + 35) : 0.0;
}

// Milliseconds since the epoch, the clock of the pages' `performance.timeOrigin + now()`.
double epochMilliseconds() {
    return std::chrono::duration<double, std::milli>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

// classroom.web_move_latency_p99: browser pages (one headless Chromium, a window each) on
// the presenter's --web, each with the whole world; a one-vertex move, timed from the
// client's send until the first frame of each page that shows it (the page's own clock).
void runWebLatency(const BenchConfig& config, Report& report) {
    const char* name = "classroom.web_move_latency_p99";
    const std::string size = std::to_string(config.classroomWebVertices) + " vertices, " +
                             std::to_string(config.classroomBrowsers) + " browser pages";
    Classroom room(config);
    const int web = freePortPair();
    room.presenterArguments = {"--web", "127.0.0.1:" + std::to_string(web)};
    if (web == 0 || !room.start(config.classroomWebVertices))
        return report.notMeasured(name, size, "x", GoalKind::AtMost, 5, room.error);
    const std::vector<double> alone = ownMoves(room, config.classroomMoves);
    testsupport::HeadlessBrowser browser(room.dir.path());
    if (!browser.ok())
        return report.notMeasured(name, size, "x", GoalKind::AtMost, 5, browser.error());
    // A student's own key (the presenter's allowlist has it) in the page's link.
    const std::string link = "http://127.0.0.1:" + std::to_string(web) +
                             "/#secret=" + viewer::hexOfCurveKey(room.studentKeys.secretKey);
    std::vector<int> pages;
    for (std::size_t i = 0; i < config.classroomBrowsers; ++i) {
        const auto page = browser.open(link, 640, 480);
        if (!page)
            return report.notMeasured(name, size, "x", GoalKind::AtMost, 5, browser.error());
        pages.push_back(*page);
    }
    const std::string loaded =
        "window.nubuck && window.nubuck.state === 'live' && "
        "window.nubuck.counts().vertices === " +
        std::to_string(config.classroomWebVertices);
    for (int page : pages) {
        if (!browser.waitFor(page, loaded, 300s))
            return report.notMeasured(name, size, "x", GoalKind::AtMost, 5,
                                      "a page did not show the world within 300 s");
    }
    std::vector<double> latencies, arrivals;
    for (int m = 0; m < config.classroomMoves; ++m) {
        std::vector<long> before;
        for (int page : pages)
            before.push_back(
                std::stol(browser.evaluate(page, "window.nubuck.sequence").value_or("0")));
        const double sent = epochMilliseconds();
        room.move();
        const int id = room.moves % 97;
        const std::string x = std::to_string(2.0 + room.moves * 1e-3);
        for (std::size_t i = 0; i < pages.size(); ++i) {
            const std::string shown =
                "(function(){ const p = window.nubuck.vertexOf('points', " + std::to_string(id) +
                "); if (!p || Math.abs(p[0] - " + x +
                ") > 1e-6) return false; const t = "
                "Object.keys(window.nubuck.shownAt).map(Number).filter(s => s > " +
                std::to_string(before[i]) + "); return t.length > 0; })()";
            if (!browser.waitFor(pages[i], shown, 60s))
                return report.notMeasured(name, size, "x", GoalKind::AtMost, 5,
                                          "a page did not show a move within 60 s");
            const auto first = browser.evaluate(
                pages[i],
                "Math.min(...Object.keys(window.nubuck.shownAt).map(Number).filter(s => s > " +
                    std::to_string(before[i]) + ").map(s => window.nubuck.shownAt[s]))");
            const auto applied = browser.evaluate(
                pages[i],
                "Math.min(...Object.keys(window.nubuck.appliedAt).map(Number).filter(s => s > " +
                    std::to_string(before[i]) + ").map(s => window.nubuck.appliedAt[s]))");
            if (first)
                latencies.push_back((std::stod(*first) - sent) / 1e3);
            if (applied)
                arrivals.push_back((std::stod(*applied) - sent) / 1e3);
        }
    }
    const double direct = median(alone);
    const double p99 = percentile99(latencies);
    report.add(figure(name, "one-vertex move until every browser page shows it, p99 (" + size + ")",
                      p99 / direct, "x", "the presenter's own move (client to world), median",
                      direct, GoalKind::AtMost, 5,
                      "p99 over " + std::to_string(latencies.size()) +
                          " page frames: " + std::to_string(p99 * 1e3) +
                          " ms, from the client's send to the page's first frame showing it "
                          "(the page's clock; applied to its world after " +
                          std::to_string(percentile99(arrivals) * 1e3) +
                          " ms, p99); the pages share one headless Chromium "
                          "(software WebGL) on this machine's cores"));
}

}  // namespace

void runClassroomBenchmarks(const BenchConfig& config, Report& report) {
    runWebLatency(config, report);
    const std::size_t students = config.classroomStudents;
    const std::string size = std::to_string(config.classroomVertices) + " vertices, " +
                             std::to_string(students) + " students";
    const char* names[] = {"classroom.move_latency_p99", "classroom.presenter_slowdown",
                           "classroom.bytes_per_student_per_move", "classroom.late_join_ratio",
                           "classroom.relay_tree"};
    auto failAll = [&](const std::string& why, int from) {
        const GoalKind kinds[] = {GoalKind::AtMost, GoalKind::AtMost, GoalKind::AtMost,
                                  GoalKind::AtMost, GoalKind::AtMost};
        const double goals[] = {3, 1.1, 2, 1.5, 2};
        for (int i = from; i < 5; ++i)
            report.notMeasured(names[i], size, "x", kinds[i], goals[i], why);
    };

    // Direct load of the world (the late-join baseline) and the presenter's own moves.
    Classroom room(config);
    const Clock::time_point loadStart = Clock::now();
    if (!room.start(config.classroomVertices))
        return failAll(room.error, 0);
    const double directLoad = secondsSince(loadStart);
    const std::vector<double> alone = ownMoves(room, config.classroomMoves);

    // The bytes of one move, per student, against the client's own diff bytes.
    // (Counted once sent: update + sync, minus a lone sync.)
    std::uint64_t mark = room.teacher->stats().bytesSent;
    (void)room.teacher->trySync();
    const std::uint64_t syncBytes = room.teacher->stats().bytesSent - mark;
    mark = room.teacher->stats().bytesSent;
    room.graph.setPosition(nb::VertexId{3}, nb::Vec3{9, 9, 9});
    room.teacher->updateMesh(room.mesh, room.graph);
    (void)room.teacher->trySync();
    const std::uint64_t clientBytes = room.teacher->stats().bytesSent - mark - syncBytes;

    // One late joiner, timed from its start until it shows the world.
    {
        const Clock::time_point start = Clock::now();
        if (!room.addStudents(1, room.joinLine, 0))
            return failAll(room.error, 0);
        auto seen = room.arrivals(0, 1, std::to_string(room.moves), start, 120s);
        if (!seen)
            return failAll(room.error, 0);
        report.add(figure(names[3], "late join until the student shows the world (" + size + ")",
                          (*seen)[0] / directLoad, "x", "direct full load of the same world",
                          directLoad, GoalKind::AtMost, 1.5,
                          "from starting the student process; baseline from connecting the "
                          "presenter's client to its trySync"));
    }
    if (!room.addStudents(students - 1, room.joinLine, 1))
        return failAll(room.error, 0);
    if (!room.arrivals(0, students, std::to_string(room.moves), Clock::now(), 300s))
        return failAll(room.error, 0);
    std::vector<double> own;
    const std::optional<MoveArrivals> arrivals =
        studentMoves(room, config.classroomMoves, 0, students, own);
    if (!arrivals)
        return failAll(room.error, 0);
    const double direct = median(alone);
    const double p99 = percentile99(arrivals->traced);
    report.add(figure(
        names[0], "one-vertex move until every student shows it, p99 (" + size + ")", p99 / direct,
        "x", "the presenter's own move (client to world), median", direct, GoalKind::AtMost, 3,
        "p99 over " + std::to_string(arrivals->traced.size()) +
            " arrivals: " + std::to_string(p99 * 1e3) + " ms; " + arrivalNote(*arrivals)));
    report.add(figure(names[1], "presenter's own move with the students joined / without",
                      median(own) / direct, "x", "the same move with no student", direct,
                      GoalKind::AtMost, 1.1,
                      "medians of " + std::to_string(own.size()) + " moves each"));
    const double perStudent = lectureBytesPerMove();
    Figure bytes = figure(
        names[2], "bytes a student receives per one-vertex move / client's diff",
        clientBytes > 0 ? std::optional<double>(perStudent / double(clientBytes)) : std::nullopt,
        "x", "the client's frame for the move", double(clientBytes), GoalKind::AtMost, 2,
        "lecture frame + CURVE message framing: " + std::to_string(int(perStudent)) +
            " B; client frame " + std::to_string(clientBytes) + " B");
    bytes.baselineUnit = "B";
    report.add(bytes);

    // Relays: the same number of students, half behind each of two relays.
    room.watchers.clear();
    room.studentTraces.clear();
    room.students.clear();
    if (!room.startRelays(2))
        return failAll(room.error, 4);
    const std::size_t half = std::max<std::size_t>(1, students / 2);
    if (!room.addStudents(half, room.relayLines[0], 1000) ||
        !room.addStudents(half, room.relayLines[1], 2000))
        return failAll(room.error, 4);
    if (!room.arrivals(0, 2 * half, std::to_string(room.moves), Clock::now(), 300s))
        return failAll(room.error, 4);
    std::vector<double> ownRelayed;
    const std::optional<MoveArrivals> relayed =
        studentMoves(room, config.classroomMoves, 0, 2 * half, ownRelayed);
    if (!relayed)
        return failAll(room.error, 4);
    const double relayP99 = percentile99(relayed->traced);
    report.add(figure(names[4], "p99 through two relays / p99 joined directly (" + size + ")",
                      relayP99 / p99, "x", "the direct students' p99", p99, GoalKind::AtMost, 2,
                      "every relayed student showed every move; p99 " +
                          std::to_string(relayP99 * 1e3) + " ms; " + arrivalNote(*relayed)));
}

}  // namespace nb::bench
