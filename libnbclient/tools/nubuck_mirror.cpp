// nubuck-mirror: shows what a presenter's viewer shows on students' viewers, live — the
// classroom setup. It is an ordinary client of every viewer: it reads the presenter's
// world (world hash, then a snapshot when the hash changed) and its camera a few times a
// second, and sends each student viewer the differences as its own meshes and labels, so
// a student who joins late gets everything at once and then only what changes.
//
//   nubuck-mirror --from PRESENTER_ENDPOINT --to STUDENT_ENDPOINT [--to ...]
//                 [--interval MS] [--no-camera] [--once]
//                 [--from-token SECRET] [--to-token SECRET]
//
// --no-camera leaves the students' cameras to the students; --once mirrors one time and
// exits (for scripts and tests). Viewers started with --token want their token:
// --from-token / --to-token, else NUBUCK_TOKEN for both. Students see the presenter's entities as
// the mirror's; what they do in their own viewer (selecting, operators) stays there.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "nb/nb.h"

namespace {

struct Options {
    std::string presenter;
    std::vector<std::string> students;
    std::chrono::milliseconds interval{200};
    bool camera = true;
    bool once = false;
    std::string presenterToken;
    std::string studentToken;
};

int usage() {
    std::fprintf(stderr,
                 "usage: nubuck-mirror --from PRESENTER_ENDPOINT --to STUDENT_ENDPOINT "
                 "[--to ...] [--interval MS] [--no-camera] [--once] [--from-token SECRET] "
                 "[--to-token SECRET]\n");
    return 2;
}

// An entity of the presenter's world: its owner there and its id.
using Key = std::pair<nb::ClientInstance, std::uint32_t>;

// One student viewer and what the mirror made there.
class Student {
public:
    explicit Student(nb::Session session) : _session(std::move(session)) {}

    bool connected() const { return _session.isConnected(); }
    const std::string& endpoint() const { return _session.endpoint(); }

    void show(const nb::Snapshot& world) {
        std::set<Key> meshesSeen, textsSeen;
        for (const nb::MeshSnapshot& m : world.meshes) {
            const Key key{m.owner, m.mesh.value()};
            meshesSeen.insert(key);
            auto known = _meshes.find(key);
            if (known == _meshes.end()) {
                _meshes.emplace(key,
                                Mesh{_session.createMesh(m.graph, m.properties), m.properties});
                continue;
            }
            if (!(known->second.properties == m.properties)) {
                _session.setMeshProperties(known->second.id, m.properties);
                known->second.properties = m.properties;
            }
            _session.updateMesh(known->second.id, m.graph);  // only the differences
        }
        for (auto it = _meshes.begin(); it != _meshes.end();) {
            if (meshesSeen.count(it->first) == 0) {
                _session.destroy(it->second.id);
                it = _meshes.erase(it);
            } else {
                ++it;
            }
        }
        for (const nb::TextSnapshot& t : world.texts) {
            const Key key{t.owner, t.text.value()};
            textsSeen.insert(key);
            auto known = _texts.find(key);
            if (known == _texts.end()) {
                _texts.emplace(key, Text{_session.createText(t.properties), t.properties});
            } else if (!(known->second.properties == t.properties)) {
                _session.setTextProperties(known->second.id, t.properties);
                known->second.properties = t.properties;
            }
        }
        for (auto it = _texts.begin(); it != _texts.end();) {
            if (textsSeen.count(it->first) == 0) {
                _session.destroy(it->second.id);
                it = _texts.erase(it);
            } else {
                ++it;
            }
        }
    }

    void follow(const nb::Camera& camera) {
        if (_camera != camera) {
            _session.setCamera(camera);
            _camera = camera;
        }
    }

    nb::Result<void> sync() { return _session.trySync(); }
    void processEvents() { _session.processEvents(std::chrono::milliseconds{0}); }

private:
    struct Mesh {
        nb::MeshId id;
        nb::MeshProperties properties;
    };
    struct Text {
        nb::TextId id;
        nb::TextProperties properties;
    };
    nb::Session _session;
    std::map<Key, Mesh> _meshes;
    std::map<Key, Text> _texts;
    std::optional<nb::Camera> _camera;
};

// A student viewer that is not up yet is connected in the background: the session sends
// it everything once it answers (a late join), and again after it restarts.
nb::Result<nb::Session> connect(const std::string& endpoint, const char* role,
                                const std::string& token, bool waitForViewer) {
    nb::ConnectOptions options;
    options.endpoint = endpoint;
    options.accessToken = token;
    options.waitForViewer = waitForViewer;
    options.clientName = std::string("nubuck-mirror (") + role + ")";
    options.errorHandler = [](const nb::Error& e) {
        std::fprintf(stderr, "nubuck-mirror: %s\n", e.describe().c_str());
    };
    return nb::Session::tryConnect(options);
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--from" && hasValue) {
            options.presenter = argv[++i];
        } else if (arg == "--to" && hasValue) {
            options.students.emplace_back(argv[++i]);
        } else if (arg == "--interval" && hasValue) {
            const long ms = std::strtol(argv[++i], nullptr, 10);
            if (ms < 10 || ms > 60000) {
                std::fprintf(stderr, "nubuck-mirror: --interval is 10 to 60000 ms\n");
                return 2;
            }
            options.interval = std::chrono::milliseconds(ms);
        } else if (arg == "--no-camera") {
            options.camera = false;
        } else if (arg == "--once") {
            options.once = true;
        } else if (arg == "--from-token" && hasValue) {
            options.presenterToken = argv[++i];
        } else if (arg == "--to-token" && hasValue) {
            options.studentToken = argv[++i];
        } else if (arg == "--help" || arg == "-h") {
            usage();
            return 0;
        } else {
            return usage();
        }
    }
    if (options.presenter.empty() || options.students.empty()) {
        return usage();
    }
    nb::Result<nb::Session> presenter =
        connect(options.presenter, "presenter", options.presenterToken, true);
    if (!presenter) {
        std::fprintf(stderr, "nubuck-mirror: presenter %s: %s\n", options.presenter.c_str(),
                     presenter.error().message.c_str());
        return 1;
    }
    std::vector<Student> students;
    for (const std::string& endpoint : options.students) {
        nb::Result<nb::Session> student =
            connect(endpoint, "student", options.studentToken, options.once);
        if (!student) {
            std::fprintf(stderr, "nubuck-mirror: student %s: %s\n", endpoint.c_str(),
                         student.error().message.c_str());
            return 1;
        }
        students.emplace_back(std::move(student).value());
    }
    std::optional<std::uint64_t> shownHash;
    std::string lastProblem;  // reported once until it changes
    auto problem = [&lastProblem](const std::string& what) {
        if (what != lastProblem) {
            std::fprintf(stderr, "nubuck-mirror: presenter: %s\n", what.c_str());
            lastProblem = what;
        }
    };
    while (true) {
        const auto started = std::chrono::steady_clock::now();
        // The hash first: a snapshot only when the world changed.
        const nb::Result<nb::WorldHash> hash = presenter.value().tryWorldHash();
        bool mirrored = hash.ok() && hash->hash == shownHash;
        if (!hash) {
            problem(hash.error().message);
        } else if (hash->hash != shownHash) {
            const nb::Result<nb::Snapshot> world = presenter.value().trySnapshot();
            if (world) {
                for (Student& student : students) {
                    student.show(world.value());
                }
                shownHash = hash->hash;
                mirrored = true;
                lastProblem.clear();
            } else {
                problem(world.error().message);
            }
        }
        if (options.camera) {
            if (const nb::Result<nb::Camera> camera = presenter.value().tryCamera(); camera) {
                for (Student& student : students) {
                    student.follow(camera.value());
                }
            }
        }
        if (options.once) {
            for (Student& student : students) {
                if (nb::Result<void> synced = student.sync(); !synced) {
                    std::fprintf(stderr, "nubuck-mirror: student %s: %s\n",
                                 student.endpoint().c_str(), synced.error().message.c_str());
                    return 1;
                }
            }
            if (!mirrored) {
                return 1;  // the reason is printed above
            }
            std::printf("nubuck-mirror: mirrored %s to %zu viewer(s)\n", options.presenter.c_str(),
                        students.size());
            return 0;
        }
        for (Student& student : students) {
            student.processEvents();
        }
        presenter.value().processEvents(std::chrono::milliseconds{0});
        std::this_thread::sleep_until(started + options.interval);
    }
}
