// A sample under the Stepping toolbar, driven as a user drives it: the real main window
// and viewer core, the preparata_hong and lawson_flips samples as child processes. Step
// shows each step in the toolbar, Next Phase lets the rest of a phase go by and stops at
// the next one, Run finishes; the sample then exits 0, its result checked against CGAL.
#include "child_process.h"
#include "window_rig.h"

#include "viewer/ui/main_window.h"
#include "viewer/ui/step_controls.h"

#include "viewer/core/viewer_core.h"

#include <QAction>
#include <QLabel>
#include <QTest>

#include <chrono>
#include <optional>
#include <string>

using nb::testsupport::ChildProcess;
using nb::testsupport::TempDir;
using nb::viewer::ui::StepControls;

class SampleSteppingGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
        _steps = _rig.window->stepControls();
    }

    void cleanup() { _rig.stop(); }

    void theMergeStepsNextPhasesAndRuns() {
        TempDir dir;
        ChildProcess sample(PREPARATA_HONG_PROGRAM, {"--no-wait"}, dir.path() + "/sample.log",
                            {"NUBUCK_VIEWER=" + _rig.core->endpoint()});
        auto waitingAt = [&](const char* text) {
            return _steps->stepAction()->isEnabled() &&
                   _steps->statusLabel()->text().contains(QString::fromUtf8(text));
        };
        // Step by step through the first phase and into the wrap.
        const char* steps[] = {"supporting line begins", "supporting line L0-R0", "wrap begins",
                               "first candidate", "orientation("};
        for (const char* step : steps) {
            QTRY_VERIFY2_WITH_TIMEOUT(waitingAt(step),
                                      qPrintable(QStringLiteral("not waiting at '%1' but at '%2'")
                                                     .arg(step, _steps->statusLabel()->text())),
                                      30000);
            _steps->stepAction()->trigger();
        }
        // Next Phase: the remaining candidates and faces of the wrap go by.
        QTRY_VERIFY_WITH_TIMEOUT(waitingAt("orientation("), 10000);
        _steps->nextPhaseAction()->trigger();
        QTRY_VERIFY2_WITH_TIMEOUT(waitingAt("remove hidden faces begins"),
                                  qPrintable(_steps->statusLabel()->text()), 30000);
        _steps->runAction()->trigger();
        std::optional<int> code;
        QTRY_VERIFY_WITH_TIMEOUT((code = sample.wait(std::chrono::milliseconds(0))).has_value(),
                                 30000);
        QCOMPARE(*code, 0);
        QVERIFY2(sample.output().find("equals CGAL's convex_hull_3") != std::string::npos,
                 sample.output().c_str());
    }

    void theFlipsStepNextPhaseAndRun() {
        TempDir dir;
        ChildProcess sample(LAWSON_FLIPS_PROGRAM, {"--points", "20", "--no-wait"},
                            dir.path() + "/sample.log", {"NUBUCK_VIEWER=" + _rig.core->endpoint()});
        auto waitingAt = [&](const char* text) {
            return _steps->stepAction()->isEnabled() &&
                   _steps->statusLabel()->text().contains(QString::fromUtf8(text));
        };
        // The initial triangulation, then a flip in its two halves, one step each.
        for (const char* step : {"initial triangulation", "flip 1: edge", "replaced by"}) {
            QTRY_VERIFY2_WITH_TIMEOUT(waitingAt(step),
                                      qPrintable(QStringLiteral("not waiting at '%1' but at '%2'")
                                                     .arg(step, _steps->statusLabel()->text())),
                                      30000);
            _steps->stepAction()->trigger();
        }
        // Next Phase: the other flips go by, up to the check against CGAL.
        QTRY_VERIFY_WITH_TIMEOUT(waitingAt("flip 2: edge"), 10000);
        _steps->nextPhaseAction()->trigger();
        QTRY_VERIFY2_WITH_TIMEOUT(waitingAt("Delaunay_triangulation_2"),
                                  qPrintable(_steps->statusLabel()->text()), 60000);
        QVERIFY2(_steps->statusLabel()->text().contains(QStringLiteral("equals")),
                 qPrintable(_steps->statusLabel()->text()));
        _steps->runAction()->trigger();
        std::optional<int> code;
        QTRY_VERIFY_WITH_TIMEOUT((code = sample.wait(std::chrono::milliseconds(0))).has_value(),
                                 30000);
        QCOMPARE(*code, 0);
        QVERIFY2(sample.output().find("equal CGAL's Delaunay_triangulation_2") != std::string::npos,
                 sample.output().c_str());
    }

private:
    nb::viewer::testing::WindowRig _rig;
    StepControls* _steps = nullptr;
};

QTEST_MAIN(SampleSteppingGuiTest)
#include "sample_stepping_gui_test.moc"
