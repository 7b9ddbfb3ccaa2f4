// File > Export Video... of the real main window with the real viewer core: a raw protocol
// peer builds a cube over three step checkpoints; the dialog offers the whole history,
// refuses an odd size in place, and renders the chosen steps offline under a progress
// dialog into a file that libavformat decodes with the frames, size and rate asked for.
// Cancel in the progress dialog stops the work and leaves no file. A recording file is
// exported whole. A client's VideoQuery is answered by the window as well.
#include "protocol_peer.h"
#include "window_rig.h"

#include "decoded_video.h"

#include "viewer/ui/log_widget.h"
#include "viewer/ui/main_window.h"
#include "viewer/ui/step_controls.h"
#include "viewer/ui/video_export_dialog.h"

#include "viewer/core/viewer_core.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProgressDialog>
#include <QSpinBox>
#include <QTest>
#include <QTimer>

#include <filesystem>
#include <fstream>
#include <optional>

using nb::viewer::testing::ProtocolPeer;

namespace {

constexpr std::uint64_t kInstance = 0x71e2;

}  // namespace

class VideoExportGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
        _peer = std::make_unique<ProtocolPeer>(_rig.core->endpoint());
        QVERIFY(_peer->handshake("builder", kInstance));
        buildThreeSteps();
    }

    void cleanup() {
        _peer.reset();
        _rig.stop();
    }

    void theMenuEntryRendersTheChosenStepsAndRefusesAnOddSize() {
        nb::viewer::ui::MainWindow& window = *_rig.window;
        QAction* action = window.exportVideoAction();
        QVERIFY(action != nullptr);
        QCOMPARE(action->objectName(), QStringLiteral("actionExportVideo"));
        const std::string out = _rig.dir->filePath("steps.mp4").toStdString();

        bool filled = false;
        bool fileAfterRefusal = true;
        QString refusal;
        QTimer::singleShot(0, this, [&] {
            auto* dialog =
                qobject_cast<nb::viewer::ui::VideoExportDialog*>(QApplication::activeModalWidget());
            if (dialog == nullptr) {
                qWarning("no export dialog");
                return;
            }
            // The whole history by default.
            QCOMPARE(dialog->fromBox()->value(), 0);
            QCOMPARE(dialog->toBox()->value(), 3);
            dialog->pathEdit()->setText(QString::fromStdString(out));
            dialog->widthBox()->setValue(161);
            dialog->heightBox()->setValue(120);
            dialog->fpsBox()->setValue(5);
            dialog->fromBox()->setValue(1);
            dialog->stepSecsBox()->setValue(0.4);  // 2 frames per step
            dialog->accept();
            refusal = dialog->errorLabel()->text();
            fileAfterRefusal = std::filesystem::exists(out);
            if (!dialog->isVisible()) {
                qWarning("the dialog closed on an odd size");
                return;
            }
            dialog->widthBox()->setValue(160);
            dialog->accept();
            filled = !dialog->isVisible();
        });
        action->trigger();  // runs the dialog, then the export, before it returns
        QVERIFY(filled);
        QVERIFY2(refusal.contains("is odd"), qPrintable(refusal));
        QVERIFY(!fileAfterRefusal);
        QVERIFY2(window.logWidget()->toPlainText().contains("steps.mp4 (6 frames)"),
                 qPrintable(window.logWidget()->toPlainText().right(300)));

        nb::testsupport::DecodedVideo video;
        std::string error;
        QVERIFY2(nb::testsupport::decodeVideo(out, {}, video, error), error.c_str());
        QCOMPARE(video.codec, std::string("h264"));
        QCOMPARE(video.frames, std::int64_t(6));  // steps 1..3, 2 frames each
        QCOMPARE(video.width, 160);
        QCOMPARE(video.height, 120);
        QCOMPARE(video.frameRateNum, 5 * video.frameRateDen);
        // The view is live again, as before the export.
        QVERIFY(!_rig.core->history().shownPosition());
    }

    void cancelStopsTheExportAndRemovesThePartialFile() {
        nb::viewer::ui::MainWindow& window = *_rig.window;
        nb::viewer::ui::VideoExportSettings settings;
        settings.video.path = _rig.dir->filePath("cancelled.webm").toStdString();
        settings.video.widthPx = 160;
        settings.video.heightPx = 120;
        settings.video.fps = 30;
        settings.fromPosition = 0;
        settings.toPosition = 3;
        settings.stepSecs = 20.0;  // 2400 frames: far more than are made before Cancel
        std::int64_t valueAtCancel = -1;
        QTimer poll;
        connect(&poll, &QTimer::timeout, this, [&] {
            auto* progress = window.findChild<QProgressDialog*>(QStringLiteral("videoProgress"));
            if (progress != nullptr && progress->value() >= 3 && valueAtCancel < 0) {
                valueAtCancel = progress->value();
                progress->cancel();
            }
        });
        poll.start(5);
        QVERIFY(!window.exportVideo(settings));
        poll.stop();
        QVERIFY(valueAtCancel >= 3);
        QVERIFY(valueAtCancel < 2400);
        QVERIFY(!std::filesystem::exists(settings.video.path));
        QVERIFY2(window.logWidget()->toPlainText().contains("cancelled"),
                 qPrintable(window.logWidget()->toPlainText().right(300)));
        QVERIFY(window.exportVideoAction()->isEnabled());
    }

    // The dialog's other source: a recording file, rendered as `nubuck-replay --video`
    // does (ceil(duration x fps) + 1 frames).
    void aRecordingIsExportedWhole() {
        const std::string recording = _rig.dir->filePath("run.nbrec").toStdString();
        {
            std::ofstream out(recording, std::ios::binary);
            out << "NUBUCK-RECORDING 1\nrecorded\n";
            nubuck::v1::Envelope create;
            create.mutable_create_mesh()->set_mesh(1);
            writeRecord(out, 0, create);
            writeRecord(out, 0, nb::viewer::testing::cubeGraphDiff(1));
            writeRecord(out, 500000, nb::viewer::testing::moveVertexZero(1, -1.0));
        }
        nb::viewer::ui::VideoExportSettings settings;
        settings.source = nb::viewer::ui::VideoExportSettings::Source::Recording;
        settings.recordingPath = QString::fromStdString(recording);
        settings.video.path = _rig.dir->filePath("recording.webm").toStdString();
        settings.video.widthPx = 160;
        settings.video.heightPx = 120;
        settings.video.fps = 10;
        QVERIFY(_rig.window->exportVideo(settings));
        nb::testsupport::DecodedVideo video;
        std::string error;
        QVERIFY2(nb::testsupport::decodeVideo(settings.video.path, {}, video, error),
                 error.c_str());
        QCOMPARE(video.codec, std::string("vp9"));
        QCOMPARE(video.frames, std::int64_t(6));  // 0.5 s at 10 fps, and the first
        // The timeline is the window's own still: the recording went into a core of its own.
        QCOMPARE(_rig.core->history().lastPosition(), std::size_t(3));
    }

    void aClientsVideoQueryIsAnsweredByTheWindow() {
        const std::string out = _rig.dir->filePath("client.mp4").toStdString();
        nubuck::v1::Envelope query;
        query.mutable_query()->set_query(7);
        auto* video = query.mutable_query()->mutable_video();
        video->set_path(out);
        video->set_width(160);
        video->set_height(120);
        video->set_fps(4);
        video->set_from_step(2);
        _peer->send(query);
        const auto reply = _peer->waitFor(
            [](const auto& e) { return e.has_query_reply() && e.query_reply().query() == 7; },
            60000);
        QVERIFY(reply.has_value());
        QVERIFY2(reply->query_reply().error().empty(), reply->query_reply().error().c_str());
        QVERIFY(reply->query_reply().has_video());
        QCOMPARE(reply->query_reply().video().from_step(), 2u);
        QCOMPARE(reply->query_reply().video().to_step(), 3u);
        QCOMPARE(reply->query_reply().video().frames(), std::uint64_t(8));
        nb::testsupport::DecodedVideo decoded;
        std::string error;
        QVERIFY2(nb::testsupport::decodeVideo(out, {}, decoded, error), error.c_str());
        QCOMPARE(decoded.frames, std::int64_t(8));

        // An empty range is an error in the reply, and no file.
        video->set_path(_rig.dir->filePath("none.mp4").toStdString());
        video->set_from_step(3);
        video->set_to_step(1);
        query.mutable_query()->set_query(8);
        _peer->send(query);
        const auto refused = _peer->waitFor(
            [](const auto& e) { return e.has_query_reply() && e.query_reply().query() == 8; });
        QVERIFY(refused.has_value());
        QVERIFY2(refused->query_reply().error().find("is empty") != std::string::npos,
                 refused->query_reply().error().c_str());
        QVERIFY(!std::filesystem::exists(_rig.dir->filePath("none.mp4").toStdString()));
    }

private:
    // One record of a recording file (proto/PROTOCOL.md "Recordings").
    static void writeRecord(std::ofstream& out, std::uint64_t atMicros,
                            const nubuck::v1::Envelope& envelope) {
        const std::string body = envelope.SerializeAsString();
        char head[12];
        for (int i = 0; i < 8; ++i) {
            head[i] = char((atMicros >> (8 * i)) & 0xFF);
        }
        for (int i = 0; i < 4; ++i) {
            head[8 + i] = char((body.size() >> (8 * i)) & 0xFF);
        }
        out.write(head, 12);
        out << body;
    }

    // A cube, then two moves of vertex 0, each ending at a checkpoint the Step button
    // answers: positions 1, 2 and 3 of the history.
    void buildThreeSteps() {
        nb::viewer::testing::sendCube(*_peer, 1, "cube");
        reachAndStep(1);
        _peer->send(nb::viewer::testing::moveVertexZero(1, -1.0));
        reachAndStep(2);
        _peer->send(nb::viewer::testing::moveVertexZero(1, -2.0));
        reachAndStep(3);
        QCOMPARE(_rig.core->history().lastPosition(), std::size_t(3));
    }

    void reachAndStep(std::uint32_t id) {
        _peer->send(nb::viewer::testing::stepCheckpoint(id, "build",
                                                        "checkpoint " + std::to_string(id), id));
        QTRY_VERIFY_WITH_TIMEOUT(!_rig.core->pendingCheckpoints().empty() &&
                                     _rig.core->pendingCheckpoints().front().checkpoint == id,
                                 10000);
        _rig.window->stepControls()->stepAction()->trigger();
        QVERIFY(_peer->waitForStepPermission().has_value());
    }

    nb::viewer::testing::WindowRig _rig;
    std::unique_ptr<ProtocolPeer> _peer;
};

QTEST_MAIN(VideoExportGuiTest)
#include "video_export_gui_test.moc"
