// The real main window with the real viewer core and a real client over ZeroMQ: menus
// filled by operator registrations send the invoke event back; the outliner and status
// bar follow the world; F12 (Shift+F12: SVG) and the protocol take screenshots; numpad and drags
// move the camera; an operator's panel sends widget events and follows UpdateWidget; the right
// button and the outliner select meshes (tinted in the view), and a vertex editor drag
// sends VertexEdited to its client.
#include "protocol_peer.h"
#include "window_rig.h"

#include <QSettings>
#include "viewer/ui/console_widget.h"
#include "viewer/ui/core_event_pump.h"
#include "viewer/ui/inspector.h"
#include "viewer/ui/log_widget.h"
#include "viewer/ui/main_window.h"
#include "viewer/ui/operator_panel.h"
#include "viewer/ui/outliner.h"
#include "viewer/ui/render_view.h"
#include "viewer/ui/status_progress.h"

#include "viewer/input/picking.h"

#include "viewer/core/viewer_core.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include <cmath>

#include <glm/geometric.hpp>

using nb::viewer::OperatorMenu;
using nb::viewer::ViewerCore;
using nb::viewer::testing::ProtocolPeer;
using nb::viewer::ui::MainWindow;

using nb::viewer::testing::findAction;

class MainWindowGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
        _dir = _rig.dir.get();
        _core = _rig.core.get();
        _window = _rig.window.get();
        _peer = std::make_unique<ProtocolPeer>(_core->endpoint());
        QVERIFY(_peer->handshake("gui-test", 0x5eed));
    }

    void cleanup() {
        _peer.reset();
        _rig.stop();
    }

    void statusBarShowsTheClient() {
        QTRY_VERIFY_WITH_TIMEOUT(_window->connectionsLabel()->text().contains("gui-test"), 10000);
    }

    void registeredOperatorInvokesItsClient() {
        nubuck::v1::Envelope registration;
        auto* op = registration.mutable_register_operator();
        op->set_op(7);
        op->set_menu(nubuck::v1::MENU_ALGORITHM);
        op->set_label("Test Hull");
        op->set_submenu("Tests/Hulls");
        op->set_description("a test operator");
        op->set_kind(nubuck::v1::OPERATOR_KIND_ALGORITHM);
        _peer->send(registration);
        QMenu* menu = _window->operatorMenu(OperatorMenu::Algorithm);
        QVERIFY(menu != nullptr);
        QTRY_VERIFY_WITH_TIMEOUT(findAction(menu, "Test Hull") != nullptr, 10000);
        QAction* action = findAction(menu, "Test Hull");
        QCOMPARE(action->statusTip(), QString("a test operator"));
        // Other menus stay empty of it.
        QVERIFY(findAction(_window->operatorMenu(OperatorMenu::Scene), "Test Hull") == nullptr);

        action->trigger();
        const auto invoked = _peer->waitFor([](const nubuck::v1::Envelope& e) {
            return e.has_event() && e.event().has_operator_invoked();
        });
        QVERIFY2(invoked.has_value(), "no Event.operator_invoked arrived");
        QCOMPARE(invoked->event().operator_invoked().op(), 7u);

        nubuck::v1::Envelope removal;
        removal.mutable_unregister_operator()->set_op(7);
        _peer->send(removal);
        QTRY_VERIFY_WITH_TIMEOUT(findAction(menu, "Test Hull") == nullptr, 10000);
    }

    void operatorPanelSendsWidgetEventsAndAppliesUpdates() {
        nb::viewer::ui::OperatorPanel* panel = _window->operatorPanel();
        QVERIFY(panel != nullptr);
        QCOMPARE(panel->emptyText(), QString("No operator is active."));
        sendPanelOperator();
        QMenu* menu = _window->operatorMenu(OperatorMenu::Algorithm);
        QTRY_VERIFY_WITH_TIMEOUT(findAction(menu, "Panel Op") != nullptr, 10000);
        findAction(menu, "Panel Op")->trigger();
        QVERIFY(_peer->waitFor([](const nubuck::v1::Envelope& e) {
            return e.has_event() && e.event().has_operator_invoked();
        }));
        QCOMPARE(_window->operatorDock()->windowTitle(), QString("Panel Op"));
        // The definition may still be on its way when the menu entry is there.
        QTRY_COMPARE_WITH_TIMEOUT(panel->emptyText(), QString(), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(panel->findChild<QSpinBox*>("widget2") != nullptr, 10000);
        auto* spin = panel->findChild<QSpinBox*>("widget2");
        auto* check = panel->findChild<QCheckBox*>("widget3");
        auto* combo = panel->findChild<QComboBox*>("widget4");
        QVERIFY(check != nullptr && combo != nullptr);
        QCOMPARE(spin->value(), 3);
        QCOMPARE(spin->maximum(), 10);
        QVERIFY(!check->isChecked());
        QCOMPARE(combo->count(), 3);

        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, "7");
        const auto number = nextWidgetEvent();
        QVERIFY2(number.has_value(), "no Event.widget for the spin box");
        QCOMPARE(number->op(), 9u);
        QCOMPARE(number->widget(), 2u);
        QCOMPARE(number->value().number(), 7.0);

        // Disabling keeps the user's value; a new maximum shows.
        nubuck::v1::Envelope disable;
        disable.mutable_update_widget()->set_op(9);
        disable.mutable_update_widget()->set_widget(2);
        disable.mutable_update_widget()->set_disabled(true);
        disable.mutable_update_widget()->set_maximum(20);
        _peer->send(disable);
        QTRY_VERIFY_WITH_TIMEOUT(!spin->isEnabled(), 10000);
        QCOMPARE(spin->value(), 7);
        QCOMPARE(spin->maximum(), 20);

        combo->setCurrentIndex(2);
        const auto index = nextWidgetEvent();
        QVERIFY2(index.has_value(), "no Event.widget for the combo box");
        QCOMPARE(index->widget(), 4u);
        QCOMPARE(index->value().index(), 2u);

        // The client's update shows, and is not echoed back as a user change.
        nubuck::v1::Envelope update;
        update.mutable_update_widget()->set_op(9);
        update.mutable_update_widget()->set_widget(3);
        update.mutable_update_widget()->mutable_value()->set_checked(true);
        _peer->send(update);
        nubuck::v1::Envelope sync;
        sync.mutable_query()->set_query(11);
        sync.mutable_query()->mutable_sync();
        _peer->send(sync);
        // The reply follows anything the update made the viewer send.
        const auto next = _peer->waitFor([](const nubuck::v1::Envelope& e) {
            return (e.has_event() && e.event().has_widget()) ||
                   (e.has_query_reply() && e.query_reply().query() == 11);
        });
        QVERIFY(next.has_value());
        QVERIFY2(next->has_query_reply(), "the update was echoed as a widget event");
        QVERIFY(check->isChecked());

        nubuck::v1::Envelope items;
        items.mutable_update_widget()->set_op(9);
        items.mutable_update_widget()->set_widget(4);
        items.mutable_update_widget()->add_items("x");
        items.mutable_update_widget()->add_items("y");
        items.mutable_update_widget()->mutable_value()->set_index(1);
        _peer->send(items);
        QTRY_COMPARE_WITH_TIMEOUT(combo->count(), 2, 10000);
        QCOMPARE(combo->currentText(), QString("y"));
    }

    void panelSlidersButtonsAndRangeUpdates() {
        nubuck::v1::Envelope registration;
        registration.mutable_register_operator()->set_op(5);
        registration.mutable_register_operator()->set_label("Sliders");
        _peer->send(registration);
        nubuck::v1::Envelope define;
        define.mutable_define_panel()->set_op(5);
        auto* row = define.mutable_define_panel()->mutable_root();
        row->set_id(1);
        row->mutable_box()->set_orientation(nubuck::v1::ORIENTATION_HORIZONTAL);
        auto* slider = row->mutable_box()->add_children();
        slider->set_id(2);
        slider->set_text("Radius");
        slider->mutable_slider()->set_minimum(-1);
        slider->mutable_slider()->set_maximum(1);
        slider->mutable_slider()->set_step(0.25);
        auto* button = row->mutable_box()->add_children();
        button->set_id(3);
        button->set_text("Run");
        auto* progress = row->mutable_box()->add_children();
        progress->set_id(4);
        auto* spin = progress->mutable_spin_box();
        spin->set_decimal(true);
        spin->set_decimals(2);
        spin->set_maximum(2);
        spin->set_value(0.5);
        spin->set_progress_bar(true);
        button->mutable_button();
        _peer->send(define);
        QMenu* menu = _window->operatorMenu(OperatorMenu::Algorithm);
        QTRY_VERIFY_WITH_TIMEOUT(findAction(menu, "Sliders") != nullptr, 10000);
        findAction(menu, "Sliders")->trigger();
        nb::viewer::ui::OperatorPanel* panel = _window->operatorPanel();
        QTRY_VERIFY_WITH_TIMEOUT(panel->findChild<QSlider*>("widget2") != nullptr, 10000);
        auto* qslider = panel->findChild<QSlider*>("widget2");
        QCOMPARE(qslider->maximum(), 8);  // (1 - -1) / 0.25 steps
        QCOMPARE(qslider->value(), 4);    // 0 lies in the middle
        QCOMPARE(panel->findChild<QProgressBar*>("widget4Bar")->value(), 250);
        qslider->setValue(7);
        auto event = nextWidgetEvent();
        QVERIFY(event.has_value());
        QCOMPARE(event->widget(), 2u);
        QCOMPARE(event->value().number(), 0.75);
        QTest::mouseClick(panel->findChild<QPushButton*>("widget3"), Qt::LeftButton);
        event = nextWidgetEvent();
        QVERIFY(event.has_value());
        QCOMPARE(event->widget(), 3u);
        QVERIFY(!event->has_value());

        nubuck::v1::Envelope update;
        update.mutable_update_widget()->set_op(5);
        update.mutable_update_widget()->set_widget(4);
        update.mutable_update_widget()->mutable_value()->set_number(1.5);
        update.mutable_update_widget()->set_disabled(true);
        _peer->send(update);
        auto* qspin = panel->findChild<QDoubleSpinBox*>("widget4");
        QTRY_VERIFY_WITH_TIMEOUT(!qspin->isEnabled(), 10000);
        QCOMPARE(qspin->value(), 1.5);
        QCOMPARE(panel->findChild<QProgressBar*>("widget4Bar")->value(), 750);
        qspin->setValue(1.0);  // the bar follows the user's edits too
        QCOMPARE(panel->findChild<QProgressBar*>("widget4Bar")->value(), 500);
        event = nextWidgetEvent();
        QVERIFY(event.has_value());
        QCOMPARE(event->value().number(), 1.0);

        // The operator goes away: the dock shows its empty state again.
        nubuck::v1::Envelope removal;
        removal.mutable_unregister_operator()->set_op(5);
        _peer->send(removal);
        QTRY_COMPARE_WITH_TIMEOUT(panel->emptyText(), QString("No operator is active."), 10000);
        QCOMPARE(_window->operatorDock()->windowTitle(), QString("Operator"));
        QVERIFY(panel->widgetFor(2) == nullptr);
    }

    void meshAppearsInOutlinerAndView() {
        sendCube();
        QTRY_COMPARE_WITH_TIMEOUT(_window->outliner()->rowCount(), 1, 10000);
        QTRY_COMPARE_WITH_TIMEOUT(_window->outliner()->topLevelItem(0)->text(0), QString("cube"),
                                  10000);
        QTRY_VERIFY_WITH_TIMEOUT(_window->renderView()->frameCount() > 0, 10000);
        const QImage frame = _window->renderView()->grabFramebuffer();
        QVERIFY(frame.pixelColor(frame.width() / 2, frame.height() / 2) != frame.pixelColor(2, 2));
    }

    void outlinerEditsChangeTheWorld() {
        sendCube();
        QTRY_COMPARE_WITH_TIMEOUT(_window->outliner()->rowCount(), 1, 10000);
        QTreeWidgetItem* row = _window->outliner()->topLevelItem(0);
        auto* visible = qobject_cast<QCheckBox*>(
            _window->outliner()->itemWidget(row, nb::viewer::ui::Outliner::VisibleColumn));
        QVERIFY(visible != nullptr);
        QVERIFY(visible->isChecked());
        visible->click();
        const auto& mesh = *_core->world().meshes().begin()->second;
        QVERIFY(!mesh.properties().visible);
        auto* transparency = qobject_cast<QDoubleSpinBox*>(
            _window->outliner()->itemWidget(row, nb::viewer::ui::Outliner::TransparencyColumn));
        QVERIFY(transparency != nullptr);
        transparency->setValue(0.25);
        QCOMPARE(mesh.properties().opacity, 0.75f);
        // A client's change shows in the outliner.
        nubuck::v1::Envelope show;
        show.mutable_set_mesh_properties()->set_mesh(1);
        show.mutable_set_mesh_properties()->mutable_properties()->set_visible(true);
        _peer->send(show);
        QTRY_VERIFY_WITH_TIMEOUT(visible->isChecked(), 10000);
    }

    void outlinerChoosesElementStyleAndHiddenLines() {
        sendCube();
        QTRY_COMPARE_WITH_TIMEOUT(_window->outliner()->rowCount(), 1, 10000);
        QTreeWidgetItem* row = _window->outliner()->topLevelItem(0);
        auto* elements = qobject_cast<QComboBox*>(
            _window->outliner()->itemWidget(row, nb::viewer::ui::Outliner::ElementsColumn));
        auto* hiddenLines = qobject_cast<QCheckBox*>(
            _window->outliner()->itemWidget(row, nb::viewer::ui::Outliner::HiddenLinesColumn));
        QVERIFY(elements != nullptr);
        QVERIFY(hiddenLines != nullptr);
        QCOMPARE(elements->currentText(), QString("Billboards"));
        QVERIFY(!hiddenLines->isChecked());
        const auto& mesh = *_core->world().meshes().begin()->second;
        const int impostors = elements->findText("Impostors");
        QVERIFY(impostors >= 0);
        elements->setCurrentIndex(impostors);
        emit elements->activated(impostors);
        QCOMPARE(mesh.properties().elementStyle, nb::viewer::ElementStyle::Impostors);
        hiddenLines->click();
        QVERIFY(mesh.properties().hiddenLines);
        // A client's change shows in the outliner.
        nubuck::v1::Envelope lines;
        lines.mutable_set_mesh_properties()->set_mesh(1);
        lines.mutable_set_mesh_properties()->mutable_properties()->set_element_style(
            nubuck::v1::ELEMENT_STYLE_LINES);
        lines.mutable_set_mesh_properties()->mutable_properties()->set_hidden_lines(false);
        _peer->send(lines);
        QTRY_COMPARE_WITH_TIMEOUT(elements->currentText(), QString("Lines"), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(!hiddenLines->isChecked(), 10000);
    }

    void aClientsCameraSetBeforeTheFirstMeshStays() {
        nb::viewer::CameraState camera;
        camera.eye = {3.0, 4.0, 10.0};
        camera.target = {0.5, 0.0, 0.0};
        QVERIFY(_window->setCamera(camera, false).empty());
        sendCube();
        nb::viewer::ui::RenderView* view = _window->renderView();
        QTRY_VERIFY_WITH_TIMEOUT(view->frameCount() > 0, 10000);
        QVERIFY(glm::length(view->camera().eye() - glm::vec3(3.0f, 4.0f, 10.0f)) < 1e-4f);
    }

    void dragOrbitsAndNumpad7GivesTheTopView() {
        sendCube();
        nb::viewer::ui::RenderView* view = _window->renderView();
        QTRY_VERIFY_WITH_TIMEOUT(view->frameCount() > 0, 10000);
        const glm::vec3 eye = view->camera().eye();
        QTest::mousePress(view, Qt::LeftButton, {}, QPoint(100, 100));
        for (int x = 110; x <= 200; x += 10) {
            QMouseEvent move(QEvent::MouseMove, QPointF(x, 100), view->mapToGlobal(QPointF(x, 100)),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, {}, QPoint(200, 100));
        QVERIFY(glm::length(view->camera().eye() - eye) > 0.1f);

        view->setFocus();
        QTest::keyClick(view, Qt::Key_7, Qt::KeypadModifier);
        QVERIFY(glm::length(view->camera().forward() - glm::vec3(0, 0, -1)) < 1e-4f);
        // The camera the protocol reports is the one on screen.
        const auto camera = _window->camera();
        QVERIFY(camera.has_value());
        QVERIFY(camera->target.z < camera->eye.z);
    }

    void f12WritesAPngAndLogsIt() {
        sendCube();
        QTRY_VERIFY_WITH_TIMEOUT(_window->renderView()->frameCount() > 0, 10000);
        const auto files = [&](const char* pattern) {
            return QDir(_dir->path()).entryList({pattern}, QDir::Files);
        };
        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            _window, _window->renderView(), Qt::Key_F12, Qt::NoModifier,
            [&] { return !files("nubuck-*.png").isEmpty(); }));
        const QStringList pngs = files("nubuck-*.png");
        QCOMPARE(pngs.size(), 1);
        const QImage image(QDir(_dir->path()).filePath(pngs.front()));
        QVERIFY(!image.isNull());
        const qreal ratio = _window->renderView()->devicePixelRatioF();
        QCOMPARE(image.width(), int(_window->renderView()->width() * ratio));
        QVERIFY(_window->logWidget()->toPlainText().contains("screenshot saved to"));
    }

    void shiftF12ExportsTheViewAsSvg() {
        sendCube();
        QTRY_VERIFY_WITH_TIMEOUT(_window->renderView()->frameCount() > 0, 10000);
        const auto files = [&](const char* pattern) {
            return QDir(_dir->path()).entryList({pattern}, QDir::Files);
        };
        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            _window, _window->renderView(), Qt::Key_F12, Qt::ShiftModifier,
            [&] { return !files("nubuck-*.svg").isEmpty(); }));
        const QStringList svgs = files("nubuck-*.svg");
        QCOMPARE(svgs.size(), 1);
        QFile file(QDir(_dir->path()).filePath(svgs.front()));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray svg = file.readAll();
        const qreal ratio = _window->renderView()->devicePixelRatioF();
        const QByteArray width =
            "width=\"" + QByteArray::number(int(_window->renderView()->width() * ratio)) + "\"";
        QVERIFY(svg.contains(width));
        QVERIFY(svg.contains("<polygon"));  // the cube's faces
        QVERIFY(_window->logWidget()->toPlainText().contains("SVG export saved to"));
    }

    // What the window's console answers to `line`.
    static QString answer(nb::viewer::ui::MainWindow& window, const QString& line) {
        const qsizetype before = window.console()->transcript().size();
        window.console()->run(line);
        return window.console()->transcript().mid(before);
    }

    void rStatsShowsFrameTimeTrianglesAndUploads() {
        // A cube: 12 triangles, 12 edges, 8 points, uploaded on its first frame.
        sendCube(1);
        auto* view = _window->findChild<nb::viewer::ui::RenderView*>(QStringLiteral("renderView"));
        QVERIFY(view != nullptr);
        QTRY_VERIFY_WITH_TIMEOUT(view->lastFrame().triangles == 12, 10000);
        const QString text = answer(*_window, "r_stats");
        QVERIFY2(text.contains("12 triangles") && text.contains("12 edges") &&
                     text.contains("8 points") && text.contains("ms"),
                 qPrintable(text));
        QVERIFY(view->lastFrame().gpuBytes > 0);
        auto* label = _window->findChild<QLabel*>(QStringLiteral("frameStats"));
        QVERIFY(label != nullptr && !label->isVisible());
        answer(*_window, "r_stats 1");
        QVERIFY(label->isVisible());
        QVERIFY2(label->text().contains("12 triangles"), qPrintable(label->text()));
        answer(*_window, "r_stats 0");
        QVERIFY(!label->isVisible());
    }

    void settingsKeepTheWindowTheDocksAndTheConsoleBetweenRuns() {
        const QString path = _dir->filePath("settings.ini");
        nb::viewer::ui::MainWindowOptions options;
        options.settingsPath = path;
        {
            nb::viewer::ui::MainWindow first(*_core, options);
            QVERIFY(!first.restoredGeometry());  // nothing saved yet
            first.resize(760, 600);              // above the window's minimum size
            first.show();
            QVERIFY(QTest::qWaitForWindowExposed(&first));
            first.findChild<QDockWidget*>(QStringLiteral("logDock"))->hide();
            QVERIFY(answer(first, "r_ambient 0.5").contains("0.5"));
            QVERIFY(answer(first, "cam_fovY 60").contains("60"));
        }  // written when the window goes
        QVERIFY(QFile::exists(path));
        {
            nb::viewer::ui::MainWindow second(*_core, options);
            QVERIFY(second.restoredGeometry());
            second.show();
            QVERIFY(QTest::qWaitForWindowExposed(&second));
            QCOMPARE(second.size(), QSize(760, 600));
            QVERIFY(!second.findChild<QDockWidget*>(QStringLiteral("logDock"))->isVisible());
            QVERIFY(answer(second, "r_ambient").contains("0.5"));
            QVERIFY(answer(second, "cam_fovY").contains("60"));
            QVERIFY(!answer(second, "reset r_ambient").isEmpty());
        }
        {
            // Back at its default, r_ambient is no longer kept; a removed file (what
            // --reset-settings does) starts from the defaults.
            QSettings kept(path, QSettings::IniFormat);
            QVERIFY(!kept.contains("console/r_ambient"));
            QVERIFY(kept.contains("console/cam_fovY"));
        }
        QVERIFY(QFile::remove(path));
        {
            nb::viewer::ui::MainWindow fresh(*_core, options);
            QVERIFY(!fresh.restoredGeometry());
            QVERIFY(!answer(fresh, "cam_fovY").contains("60"));
        }
        _core->setHost(_window);
    }

    void consoleSetsTheLookAndTheScreenshotSize() {
        sendCube();
        QTRY_VERIFY_WITH_TIMEOUT(_window->renderView()->frameCount() > 0, 10000);
        nb::viewer::ui::ConsoleWidget* console = _window->console();
        QVERIFY(console != nullptr);
        // Typed into the console's line: the background's top turns red.
        const QImage before = freshFrame();
        QTest::keyClicks(console->input(), "r_bgTop #ff0000");
        QTest::keyClick(console->input(), Qt::Key_Return);
        QVERIFY(console->transcript().contains("r_bgTop = #ff0000"));
        const QImage red = freshFrame();
        const QColor top = red.pixelColor(red.width() / 2, 1);
        QVERIFY2(top.red() > 200 && top.green() < 60, qPrintable(top.name()));
        // The bottom keeps its colour (but for the gradient's last trace of the top).
        const QColor bottom = red.pixelColor(red.width() / 2, red.height() - 2);
        const QColor was = before.pixelColor(before.width() / 2, before.height() - 2);
        QVERIFY2(
            std::abs(bottom.red() - was.red()) <= 3 && std::abs(bottom.blue() - was.blue()) <= 3,
            qPrintable(bottom.name() + " was " + was.name()));
        // A metallic lighting model changes how the cube's faces look.
        console->run("r_lightingModel 2");
        const QImage metal = freshFrame();
        bool changed = false;
        for (int y = 0; y < metal.height() && !changed; y += 4) {
            for (int x = 0; x < metal.width() && !changed; x += 4) {
                changed = metal.pixelColor(x, y) != red.pixelColor(x, y);
            }
        }
        QVERIFY(changed);
        // A bad value is refused with the range, and changes nothing.
        console->run("r_lightingModel 5");
        QVERIFY(console->transcript().contains("goes from 0 to 2"));
        QCOMPARE(_window->configVariables().integer("r_lightingModel"), 2LL);
        // Screenshots of a set size, twice that with a scale.
        console->run("screenshot_keepAspect 0");
        console->run("screenshot_width 320");
        console->run("screenshot_height 200");
        QImage shot(_window->saveScreenshot());
        QCOMPARE(shot.size(), QSize(320, 200));
        console->run("screenshot_keepAspect 1");
        console->run("screenshot_scale 2");
        const qreal ratio = _window->renderView()->devicePixelRatioF();
        const double aspect = double(_window->renderView()->width()) * ratio /
                              (double(_window->renderView()->height()) * ratio);
        shot = QImage(_window->saveScreenshot());
        QCOMPARE(shot.height(), 400);
        QCOMPARE(shot.width(), 2 * int(std::lround(200 * aspect)));
        // Tab completes a name; Up brings back the last command.
        console->input()->clear();
        QTest::keyClicks(console->input(), "r_light");
        QTest::keyClick(console->input(), Qt::Key_Tab);
        QCOMPARE(console->input()->text(), QStringLiteral("r_lightingModel "));
        QTest::keyClick(console->input(), Qt::Key_Up);
        QCOMPARE(console->input()->text(), QStringLiteral("screenshot_scale 2"));
    }

    void screenshotQueryOverTheProtocol() {
        sendCube();
        nubuck::v1::Envelope query;
        query.mutable_query()->set_query(5);
        auto* shot = query.mutable_query()->mutable_screenshot();
        shot->set_width(1600);  // larger than the window
        shot->set_height(1200);
        shot->set_return_png(true);
        _peer->send(query);
        const auto reply = _peer->waitFor([](const nubuck::v1::Envelope& e) {
            return e.has_query_reply() && e.query_reply().query() == 5;
        });
        QVERIFY(reply.has_value());
        QVERIFY2(reply->query_reply().error().empty(), reply->query_reply().error().c_str());
        const std::string& png = reply->query_reply().screenshot().png();
        QImage image;
        QVERIFY(
            image.loadFromData(reinterpret_cast<const uchar*>(png.data()), int(png.size()), "PNG"));
        QCOMPARE(image.width(), 1600);
        QCOMPARE(image.height(), 1200);
    }

    void rightClickSelectsShiftAddsEmptySpaceClears() {
        sendCube(1);
        sendCube(2, 2.0);
        nb::viewer::ui::RenderView* view = _window->renderView();
        view->frameScene();
        const QImage before = freshFrame();
        const QPoint first = widgetPointOf({0, 0, 0});
        const QPoint second = widgetPointOf({2, 0, 0});
        QVERIFY(view->rect().contains(first) && view->rect().contains(second));
        const qreal ratio = view->devicePixelRatioF();
        const QColor unselected = before.pixelColor(first * ratio);

        QTest::mouseClick(view, Qt::RightButton, {}, first);
        QVERIFY(isSelected(1));
        QVERIFY(!isSelected(2));
        QVERIFY(_window->outliner()->isRowSelected(0));
        QVERIFY(!_window->outliner()->isRowSelected(1));
        // Selected meshes are drawn tinted.
        const QColor tinted = freshFrame().pixelColor(first * ratio);
        QVERIFY2(tinted != unselected, qPrintable(tinted.name() + " vs " + unselected.name()));
        QVERIFY(tinted.red() > unselected.red() || tinted.blue() < unselected.blue());
        QCOMPARE(lastSelectionEvent(), std::optional(std::vector<std::uint32_t>{1}));

        QTest::mouseClick(view, Qt::RightButton, Qt::ShiftModifier, second);
        QVERIFY(isSelected(1) && isSelected(2));
        QVERIFY(_window->outliner()->isRowSelected(1));
        QCOMPARE(lastSelectionEvent(), std::optional(std::vector<std::uint32_t>{1, 2}));
        QTest::mouseClick(view, Qt::RightButton, Qt::ShiftModifier, first);  // toggles off
        QVERIFY(!isSelected(1) && isSelected(2));

        QTest::mouseClick(view, Qt::RightButton, {}, QPoint(3, 3));  // empty space
        QVERIFY(!isSelected(1) && !isSelected(2));
        QCOMPARE(lastSelectionEvent(), std::optional(std::vector<std::uint32_t>{}));
        // Unselected, the mesh looks as it did before.
        QCOMPARE(freshFrame().pixelColor(first * ratio), unselected);
    }

    void aSelectsAllAltANone() {
        sendCube(1);
        sendCube(2, 2.0);
        nb::viewer::ui::RenderView* view = _window->renderView();
        view->setFocus();
        using nb::viewer::testing::pressInActiveWindow;
        // Object mode: every mesh, then none; the clients hear of each.
        QVERIFY(pressInActiveWindow(_window, view, Qt::Key_A, Qt::NoModifier,
                                    [&] { return isSelected(1) && isSelected(2); }));
        QCOMPARE(lastSelectionEvent(), std::optional(std::vector<std::uint32_t>{1, 2}));
        QVERIFY(pressInActiveWindow(_window, view, Qt::Key_A, Qt::AltModifier,
                                    [&] { return !isSelected(1) && !isSelected(2); }));
        QCOMPARE(lastSelectionEvent(), std::optional(std::vector<std::uint32_t>{}));
        // Edit mode: every vertex of the selected mesh only, then none (the mesh stays).
        view->frameScene();
        freshFrame();
        QTest::mouseClick(view, Qt::RightButton, {}, widgetPointOf({0, 0, 0}));
        QVERIFY(isSelected(1) && !isSelected(2));
        _window->editModeAction()->setChecked(true);
        const auto selectedVertices = [&] {
            std::size_t n = 0;
            for (const auto& v : _core->world().selection().vertices) {
                n += v.mesh == meshKey(1) ? v.vertices.size() : 1000;  // only mesh 1's
            }
            return n;
        };
        QVERIFY(pressInActiveWindow(_window, view, Qt::Key_A, Qt::NoModifier,
                                    [&] { return selectedVertices() == 8; }));
        QVERIFY(pressInActiveWindow(_window, view, Qt::Key_A, Qt::AltModifier,
                                    [&] { return selectedVertices() == 0; }));
        QVERIFY(isSelected(1));
        QVERIFY(findAction(_window->findChild<QMenu*>("menuView"), "Select &All") != nullptr);
    }

    void gridAndAxesToggleFromTheViewMenuAndTheConsole() {
        sendCube(1);
        const QImage plain = freshFrame();
        QAction* grid = _window->findChild<QAction*>("actionGrid");
        QVERIFY(grid != nullptr);
        QVERIFY(!grid->isChecked());  // off by default: golden images stay as they are
        QVERIFY(!_window->configVariables().boolean("r_grid"));
        grid->trigger();
        QVERIFY(_window->configVariables().boolean("r_grid"));
        QVERIFY(_window->renderView()->gridVisible());
        const QImage withGrid = freshFrame();
        QVERIFY(withGrid != plain);
        // The console turns it off again, and the menu follows.
        QVERIFY(_window->configVariables().set("r_grid", "0").empty());
        QVERIFY(!grid->isChecked());
        QCOMPARE(freshFrame(), plain);
        // Screenshots draw it too.
        _window->configVariables().set("r_grid", "1");
        std::string error;
        const auto shot = _window->renderView()->renderScreenshot({64, 48}, error);
        QVERIFY2(shot.has_value(), error.c_str());
        _window->configVariables().set("r_grid", "0");
        const auto plainShot = _window->renderView()->renderScreenshot({64, 48}, error);
        QVERIFY(plainShot.has_value());
        QVERIFY(shot->pixels != plainShot->pixels);
    }

    void msaaVariableDecidesTheViewsMultisampling() {
        sendCube(1);
        QCOMPARE(_window->configVariables().integer("r_msaa"), 4LL);
        QCOMPARE(_window->renderView()->samples(), 4);
        const QImage smooth = freshFrame();
        QVERIFY(_window->configVariables().set("r_msaa", "0").empty());
        QCOMPARE(_window->renderView()->samples(), 0);
        QVERIFY(freshFrame() != smooth);
        QVERIFY(!_window->configVariables().set("r_msaa", "-1").empty());  // out of range
        QCOMPARE(_window->renderView()->samples(), 0);
        QVERIFY(_window->configVariables().set("r_msaa", "4").empty());
        QCOMPARE(freshFrame(), smooth);
    }

    void largeScreenshotShowsItsProgressAndCancelStopsIt() {
        sendCube(1);
        freshFrame();
        QVERIFY(_window->configVariables().set("screenshot_tile", "64").empty());
        nb::viewer::ui::StatusProgress* progress = _window->statusProgress();
        QVERIFY(progress != nullptr);
        QVERIFY(!progress->isVisible());
        int lastDone = 0;
        int total = 0;
        bool shown = false;
        QMetaObject::Connection watch =
            connect(progress, &nb::viewer::ui::StatusProgress::stepped, [&](int done, int all) {
                lastDone = done;
                total = all;
                shown = shown || progress->isVisible();
            });
        nb::viewer::ScreenshotRequest request;
        request.width = 256;
        request.height = 256;
        request.path = _dir->filePath("tiled.png").toStdString();
        nb::viewer::ScreenshotResult result = _window->takeScreenshot(request, true);
        QVERIFY2(result.error.empty(), result.error.c_str());
        QCOMPARE(total, 16);  // 4 x 4 tiles of 64 pixels
        QCOMPARE(lastDone, 16);
        QVERIFY(shown);
        QVERIFY(!progress->isVisible());
        QVERIFY(QFile::exists(_dir->filePath("tiled.png")));
        // A client's request shows no progress (the event loop must not run inside it).
        shown = false;
        lastDone = 0;
        request.path = _dir->filePath("client.png").toStdString();
        result = _window->takeScreenshot(request);
        QVERIFY2(result.error.empty(), result.error.c_str());
        QCOMPARE(lastDone, 0);
        disconnect(watch);

        // Cancel clicked after the third tile: the screenshot stops, no file.
        auto* cancel = progress->findChild<QToolButton*>(QStringLiteral("statusProgressCancel"));
        QVERIFY(cancel != nullptr);
        watch = connect(progress, &nb::viewer::ui::StatusProgress::stepped, [&](int done, int) {
            if (done == 3) {
                QTest::mouseClick(cancel, Qt::LeftButton);
            }
        });
        request.path = _dir->filePath("canceled.png").toStdString();
        result = _window->takeScreenshot(request, true);
        disconnect(watch);
        QVERIFY2(result.error.find("canceled after 3 of 16 tiles") != std::string::npos,
                 result.error.c_str());
        QVERIFY(!QFile::exists(_dir->filePath("canceled.png")));
        QVERIFY(!progress->isVisible());
        QVERIFY(_window->configVariables().set("screenshot_tile", "0").empty());
    }

    void outlinerClickSelects() {
        sendCube(1);
        sendCube(2, 2.0);
        nb::viewer::ui::Outliner* outliner = _window->outliner();
        QTRY_COMPARE_WITH_TIMEOUT(outliner->rowCount(), 2, 10000);
        auto clickRow = [&](int row, Qt::KeyboardModifiers modifiers) {
            const QRect rect = outliner->visualItemRect(outliner->topLevelItem(row));
            QTest::mouseClick(outliner->viewport(), Qt::LeftButton, modifiers,
                              QPoint(rect.left() + 10, rect.center().y()));
        };
        clickRow(1, {});
        QVERIFY(isSelected(2) && !isSelected(1));
        QVERIFY(outliner->isRowSelected(1) && !outliner->isRowSelected(0));
        clickRow(0, Qt::ShiftModifier);
        QVERIFY(isSelected(1) && isSelected(2));
        QCOMPARE(lastSelectionEvent(), std::optional(std::vector<std::uint32_t>{1, 2}));
        clickRow(0, {});
        QVERIFY(isSelected(1) && !isSelected(2));
        QVERIFY(outliner->isRowSelected(0) && !outliner->isRowSelected(1));
        // Keys select nothing behind the world's back: the rows keep showing the world.
        outliner->setFocus();
        outliner->setCurrentItem(outliner->topLevelItem(1));
        QVERIFY(outliner->isRowSelected(0) && !outliner->isRowSelected(1));
        QTest::keyClick(outliner, Qt::Key_A, Qt::ControlModifier);
        QVERIFY(outliner->isRowSelected(0) && !outliner->isRowSelected(1));
        QTest::keyClick(outliner, Qt::Key_Space);
        QVERIFY(outliner->isRowSelected(0) && !outliner->isRowSelected(1));
        QVERIFY(isSelected(1) && !isSelected(2));
    }

    void inspectorShowsTheSelection() {
        sendCube(1);
        sendCube(2, 2.0);
        nb::viewer::ui::Outliner* outliner = _window->outliner();
        QTRY_COMPARE_WITH_TIMEOUT(outliner->rowCount(), 2, 10000);
        const QRect rect = outliner->visualItemRect(outliner->topLevelItem(0));
        QTest::mouseClick(outliner->viewport(), Qt::LeftButton, {},
                          QPoint(rect.left() + 10, rect.center().y()));
        QVERIFY(isSelected(1));
        // The inspector is the outliner's neighbour tab; raised, it reads the selection.
        auto* dock = _window->findChild<QDockWidget*>(QStringLiteral("inspectorDock"));
        QVERIFY(dock != nullptr);
        auto* inspector = _window->findChild<QPlainTextEdit*>(QStringLiteral("inspector"));
        QVERIFY(inspector != nullptr);
        auto* shown = qobject_cast<nb::viewer::ui::Inspector*>(inspector);
        QVERIFY(shown != nullptr);
        QVERIFY(!shown->shown());
        QVERIFY(inspector->toPlainText().isEmpty());  // not read while behind the outliner
        dock->raise();
        QTRY_VERIFY(shown->shown());
        QTRY_VERIFY2(inspector->toPlainText().contains(QStringLiteral("Mesh 1 \"cube\"")),
                     qPrintable(inspector->toPlainText()));
        QVERIFY(inspector->toPlainText().contains(QStringLiteral("8 vertices, 12 edges, 6 faces")));
        // A selection made anywhere shows at the next world change.
        _core->world().setEntitySelected(nb::viewer::EntityKey::mesh(meshKey(2)), true);
        _window->worldChanged();
        QVERIFY(inspector->toPlainText().contains(QStringLiteral("Mesh 2 \"cube 2\"")));
        _core->world().clearSelection();
        _window->worldChanged();
        QVERIFY(inspector->toPlainText().startsWith(QStringLiteral("Nothing is selected")));
    }

    void vertexEditorDragSendsVertexEdited() {
        sendEditableCube();
        nb::viewer::ui::RenderView* view = _window->renderView();
        const auto& graph = _core->world().mesh(meshKey(1))->graph();
        const std::uint32_t nearest = nearestCorner();
        const auto slot = graph.vertexSlot({nearest});
        const glm::vec3 start(graph.position(slot));
        const QPoint at = widgetPointOf(start);
        rightDrag(view, at, at + QPoint(40, 0));

        const auto select = nextVertexEdit();
        QVERIFY(select.has_value());
        QCOMPARE(select->reason(), nubuck::v1::EDIT_REASON_SELECT);
        QCOMPARE(select->vertex_ids_size(), 1);
        QCOMPARE(select->vertex_ids(0), nearest);
        const auto begin = nextVertexEdit();
        QVERIFY(begin.has_value());
        QCOMPARE(begin->reason(), nubuck::v1::EDIT_REASON_BEGIN_DRAG);
        const std::optional<nubuck::v1::VertexEdited> last = lastEditOfDrag();
        QVERIFY(last.has_value());
        QCOMPARE(last->reason(), nubuck::v1::EDIT_REASON_END_DRAG);
        // The vertex moved in the view plane: 40 pixels to the right on screen.
        const glm::vec3 moved(last->positions(0), last->positions(1), last->positions(2));
        QVERIFY(glm::length(moved - start) > 0.05f);
        QVERIFY(std::abs(glm::dot(moved - start, view->camera().forward())) < 1e-3f);
        const QPoint shown = widgetPointOf(moved);
        QVERIFY2(std::abs(shown.x() - (at.x() + 40)) <= 2 && std::abs(shown.y() - at.y()) <= 2,
                 qPrintable(QString("%1,%2").arg(shown.x()).arg(shown.y())));
        // The world shows the new position.
        const auto after = graph.positions().subspan(3 * slot, 3);
        QCOMPARE(float(after[0]), moved.x);
    }

    void runningAlgorithmBlocksUntilPopped() {
        auto registerOp = [&](std::uint32_t id, const char* label, nubuck::v1::OperatorKind kind) {
            nubuck::v1::Envelope registration;
            auto* op = registration.mutable_register_operator();
            op->set_op(id);
            op->set_menu(nubuck::v1::MENU_ALGORITHM);
            op->set_label(label);
            op->set_kind(kind);
            _peer->send(registration);
        };
        registerOp(7, "Slow Algorithm", nubuck::v1::OPERATOR_KIND_ALGORITHM);
        registerOp(8, "Generator", nubuck::v1::OPERATOR_KIND_GENERATOR);
        QMenu* menu = _window->operatorMenu(OperatorMenu::Algorithm);
        QTRY_VERIFY_WITH_TIMEOUT(findAction(menu, "Generator") != nullptr, 10000);
        auto invokedOp = [&]() -> std::optional<std::uint32_t> {
            const auto event = _peer->waitFor([](const nubuck::v1::Envelope& e) {
                return e.has_event() && e.event().has_operator_invoked();
            });
            return event ? std::optional(event->event().operator_invoked().op()) : std::nullopt;
        };
        QPushButton* pop = _window->popButton();
        QVERIFY(pop->isHidden());

        findAction(menu, "Slow Algorithm")->trigger();
        QCOMPARE(invokedOp(), std::optional(7u));
        QVERIFY(!pop->isHidden());
        QVERIFY(!findAction(menu, "Generator")->isEnabled());
        QVERIFY(findAction(menu, "Slow Algorithm")->isEnabled());

        QTest::mouseClick(pop, Qt::LeftButton);
        const auto finish = _peer->waitFor([](const nubuck::v1::Envelope& e) {
            return e.has_event() && e.event().has_operator_finish();
        });
        QVERIFY(finish.has_value());
        QCOMPARE(finish->event().operator_finish().op(), 7u);
        QVERIFY(pop->isHidden());
        QVERIFY(findAction(menu, "Generator")->isEnabled());
        findAction(menu, "Generator")->trigger();
        QCOMPARE(invokedOp(), std::optional(8u));
    }

    void gGrabsSelectedVerticesClickKeepsEscapeCancels() {
        sendEditableCube();
        nb::viewer::ui::RenderView* view = _window->renderView();
        const auto& graph = _core->world().mesh(meshKey(1))->graph();
        const auto slot = graph.vertexSlot({nearestCorner()});
        const glm::vec3 start(graph.position(slot));
        const QPoint at = widgetPointOf(start);
        QTest::mouseClick(view, Qt::RightButton, {}, at);
        const auto select = nextVertexEdit();
        QVERIFY(select.has_value());
        QCOMPARE(select->reason(), nubuck::v1::EDIT_REASON_SELECT);
        auto hover = [&](QPoint to) {
            QMouseEvent move(QEvent::MouseMove, QPointF(to), view->mapToGlobal(QPointF(to)),
                             Qt::NoButton, Qt::NoButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        };
        // G with the cursor somewhere else: the vertex follows the cursor's movement.
        const QPoint from = at + QPoint(-20, 10);
        hover(from);
        QTest::keyClick(view, Qt::Key_G);
        QVERIFY(view->grabbing());
        hover(from + QPoint(30, 0));
        QCOMPARE(nextVertexEdit().value_or(nubuck::v1::VertexEdited{}).reason(),
                 nubuck::v1::EDIT_REASON_BEGIN_DRAG);
        QTest::mouseClick(view, Qt::LeftButton, {}, from + QPoint(30, 0));
        QVERIFY(!view->grabbing());
        const std::optional<nubuck::v1::VertexEdited> last = lastEditOfDrag();
        QVERIFY(last.has_value());
        QCOMPARE(last->reason(), nubuck::v1::EDIT_REASON_END_DRAG);
        const glm::vec3 kept(graph.position(slot));
        const QPoint shown = widgetPointOf(kept);
        QVERIFY2(std::abs(shown.x() - (at.x() + 30)) <= 2 && std::abs(shown.y() - at.y()) <= 2,
                 qPrintable(QString("%1,%2").arg(shown.x()).arg(shown.y())));

        // Escape puts the vertex back where the grab found it.
        QTest::keyClick(view, Qt::Key_G);
        hover(from + QPoint(60, 20));
        QVERIFY(glm::length(glm::vec3(graph.position(slot)) - kept) > 0.01f);
        QTest::keyClick(view, Qt::Key_Escape);
        QVERIFY(!view->grabbing());
        QVERIFY(glm::length(glm::vec3(graph.position(slot)) - kept) < 1e-5f);
    }

    void mouseAndKeysReachTheActiveOperator() {
        sendCube(1);
        nb::viewer::ui::RenderView* view = _window->renderView();
        view->frameScene();
        freshFrame();
        const QPoint center = widgetPointOf({0, 0, 0});
        // No operator is active: the right click only selects.
        QTest::mouseClick(view, Qt::RightButton, {}, center);
        QVERIFY(isSelected(1));
        QVERIFY(!nextMouseEvent(300).has_value());

        nubuck::v1::Envelope registration;
        registration.mutable_register_operator()->set_op(7);
        registration.mutable_register_operator()->set_menu(nubuck::v1::MENU_ALGORITHM);
        registration.mutable_register_operator()->set_label("Input Op");
        _peer->send(registration);
        QMenu* menu = _window->operatorMenu(OperatorMenu::Algorithm);
        QTRY_VERIFY_WITH_TIMEOUT(findAction(menu, "Input Op") != nullptr, 10000);
        findAction(menu, "Input Op")->trigger();
        QVERIFY(_peer->waitFor([](const nubuck::v1::Envelope& e) {
            return e.has_event() && e.event().has_operator_invoked();
        }));

        // A right click: press and release, with the pick ray and the mesh under it.
        const qreal ratio = view->devicePixelRatioF();
        QTest::mouseClick(view, Qt::RightButton, Qt::ShiftModifier, center);
        const auto press = nextMouseEvent();
        QVERIFY(press.has_value());
        QCOMPARE(press->action(), nubuck::v1::MOUSE_ACTION_PRESS);
        QCOMPARE(press->button(), nubuck::v1::MOUSE_BUTTON_RIGHT);
        QCOMPARE(press->modifiers(), std::uint32_t(nubuck::v1::MODIFIER_BIT_SHIFT));
        QVERIFY(std::abs(press->x() - center.x() * ratio) < 1.0);
        QVERIFY(std::abs(press->y() - center.y() * ratio) < 1.0);
        QVERIFY(press->has_picked());
        QCOMPARE(press->picked().id(), 1u);
        QCOMPARE(press->picked_owner(), std::uint64_t(0x5eed));
        // The ray through the cube's center passes the origin.
        const glm::dvec3 origin(press->ray_origin().x(), press->ray_origin().y(),
                                press->ray_origin().z());
        const glm::dvec3 direction(press->ray_direction().x(), press->ray_direction().y(),
                                   press->ray_direction().z());
        QVERIFY(std::abs(glm::length(direction) - 1.0) < 1e-4);
        const glm::dvec3 toOrigin = -origin;
        const double off = glm::length(toOrigin - glm::dot(toOrigin, direction) * direction);
        QVERIFY2(off < 0.05, qPrintable(QString::number(off)));
        const auto release = nextMouseEvent();
        QVERIFY(release.has_value());
        QCOMPARE(release->action(), nubuck::v1::MOUSE_ACTION_RELEASE);
        QCOMPARE(release->button(), nubuck::v1::MOUSE_BUTTON_RIGHT);

        // Left clicks are the camera's; the wheel both zooms and is reported.
        QTest::mouseClick(view, Qt::LeftButton, {}, center);
        QWheelEvent wheel(QPointF(center), view->mapToGlobal(QPointF(center)), QPoint(),
                          QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &wheel);
        const auto turned = nextMouseEvent();
        QVERIFY(turned.has_value());
        QCOMPARE(turned->action(), nubuck::v1::MOUSE_ACTION_WHEEL);
        QCOMPARE(turned->wheel_delta(), 2.0);
        QVERIFY(!turned->has_picked());

        // Moves without a button are coalesced; the last position arrives.
        const int moves = 20;
        for (int step = 1; step <= moves; ++step) {
            const QPointF at(center.x() + step, center.y());
            QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton,
                             Qt::NoButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        int received = 0;
        std::optional<nubuck::v1::MouseEvent> lastMove;
        while (const auto move = nextMouseEvent(500)) {
            QCOMPARE(move->action(), nubuck::v1::MOUSE_ACTION_MOVE);
            QCOMPARE(move->button(), nubuck::v1::MOUSE_BUTTON_UNSPECIFIED);
            lastMove = move;
            ++received;
        }
        QVERIFY(lastMove.has_value());
        QVERIFY(received < moves);
        QVERIFY(std::abs(lastMove->x() - (center.x() + moves) * ratio) < 1.0);

        // Keys the view does not use itself: press and release.
        QTest::keyClick(view, Qt::Key_G);
        const auto key = _peer->waitFor(
            [](const nubuck::v1::Envelope& e) { return e.has_event() && e.event().has_key(); });
        QVERIFY(key.has_value());
        QCOMPARE(key->event().key().action(), nubuck::v1::KEY_ACTION_PRESS);
        QCOMPARE(key->event().key().key(), std::uint32_t(Qt::Key_G));
        QCOMPARE(key->event().key().text(), std::string("g"));
    }

private:
    // Operator 9 with a panel: spin box 2 (0..10), checkbox 3, combo box 4.
    void sendPanelOperator() {
        nubuck::v1::Envelope registration;
        auto* op = registration.mutable_register_operator();
        op->set_op(9);
        op->set_menu(nubuck::v1::MENU_ALGORITHM);
        op->set_label("Panel Op");
        _peer->send(registration);
        nubuck::v1::Envelope define;
        auto* root = define.mutable_define_panel()->mutable_root();
        define.mutable_define_panel()->set_op(9);
        root->set_id(1);
        auto* spin = root->mutable_box()->add_children();
        spin->set_id(2);
        spin->set_text("Count");
        spin->mutable_spin_box()->set_value(3);
        spin->mutable_spin_box()->set_maximum(10);
        spin->mutable_spin_box()->set_step(1);
        auto* check = root->mutable_box()->add_children();
        check->set_id(3);
        check->set_text("Show");
        check->mutable_checkbox();
        auto* combo = root->mutable_box()->add_children();
        combo->set_id(4);
        combo->set_text("Mode");
        for (const char* item : {"a", "b", "c"}) {
            combo->mutable_combo_box()->add_items(item);
        }
        _peer->send(define);
    }

    std::optional<nubuck::v1::WidgetEvent> nextWidgetEvent() {
        const auto event = _peer->waitFor(
            [](const nubuck::v1::Envelope& e) { return e.has_event() && e.event().has_widget(); });
        return event ? std::optional(event->event().widget()) : std::nullopt;
    }

    // A unit cube as mesh `id` (vertex ids 0..7), `offsetX` along x in world space.
    void sendCube(std::uint32_t id = 1, double offsetX = 0.0) {
        nubuck::v1::Envelope create;
        create.mutable_create_mesh()->set_mesh(id);
        auto* properties = create.mutable_create_mesh()->mutable_properties();
        properties->set_name(id == 1 ? "cube" : "cube " + std::to_string(id));
        if (offsetX != 0.0) {
            properties->mutable_world_position()->set_x(offsetX);
        }
        _peer->send(create);
        nubuck::v1::Envelope diff = nb::viewer::testing::cubeGraphDiff(id);
        _peer->send(diff);
        QTRY_VERIFY_WITH_TIMEOUT(_core->world().mesh(meshKey(id)) != nullptr &&
                                     _core->world().mesh(meshKey(id))->graph().faceCount() == 6,
                                 10000);
    }

    static nb::viewer::MeshKey meshKey(std::uint32_t id) {
        return {nb::viewer::ClientInstance{0x5eed}, id};
    }
    bool isSelected(std::uint32_t id) const {
        return _core->world().isSelected(nb::viewer::EntityKey::mesh(meshKey(id)));
    }
    // Where a world point appears in the render view, in widget coordinates.
    QPoint widgetPointOf(const glm::vec3& world) const {
        nb::viewer::ui::RenderView* view = _window->renderView();
        const nb::viewer::tools::PickView pick = view->pickView();
        const auto px =
            nb::viewer::input::projectToPixel(pick.clipFromWorld, world, pick.viewportPx);
        const qreal ratio = view->devicePixelRatioF();
        return px ? QPoint(int(px->x / ratio), int(px->y / ratio)) : QPoint(-1, -1);
    }
    // Paints a new frame and returns it.
    QImage freshFrame() {
        nb::viewer::ui::RenderView* view = _window->renderView();
        const std::uint64_t frames = view->frameCount();
        view->update();
        [&] { QTRY_VERIFY_WITH_TIMEOUT(view->frameCount() > frames, 10000); }();
        return view->grabFramebuffer();
    }
    std::optional<std::vector<std::uint32_t>> lastSelectionEvent() {
        std::optional<std::vector<std::uint32_t>> last;
        while (const auto event = _peer->waitFor(
                   [](const nubuck::v1::Envelope& e) {
                       return e.has_event() && e.event().has_selection_changed();
                   },
                   300)) {
            std::vector<std::uint32_t> ids;
            for (const auto& entity : event->event().selection_changed().selection().entities()) {
                ids.push_back(entity.id());
            }
            last = ids;
        }
        return last;
    }
    // The cube as mesh 1 with a vertex editor on it, framed in the view.
    void sendEditableCube() {
        sendCube(1);
        nubuck::v1::Envelope editor;
        editor.mutable_enable_vertex_editor()->set_mesh(1);
        editor.mutable_enable_vertex_editor()->set_enabled(true);
        _peer->send(editor);
        QTRY_COMPARE_WITH_TIMEOUT(_core->vertexEditors().size(), std::size_t(1), 10000);
        _window->renderView()->frameScene();
        freshFrame();
    }
    // Skips the Drag edits; the first other one (EndDrag when all went well).
    std::optional<nubuck::v1::VertexEdited> lastEditOfDrag() {
        std::optional<nubuck::v1::VertexEdited> last;
        while (const auto edit = nextVertexEdit()) {
            last = edit;
            if (edit->reason() != nubuck::v1::EDIT_REASON_DRAG) {
                break;
            }
        }
        return last;
    }
    // Vertex id of the unit cube's corner nearest the eye: drawn in front of every face.
    std::uint32_t nearestCorner() const {
        const auto& graph = _core->world().mesh(meshKey(1))->graph();
        const glm::vec3 eye = _window->renderView()->camera().eye();
        std::uint32_t nearest = 0;
        float nearestDistance = 1e30f;
        for (std::uint32_t v = 0; v < 8; ++v) {
            const float d = glm::length(glm::vec3(graph.position(graph.vertexSlot({v}))) - eye);
            if (d < nearestDistance) {
                nearest = v;
                nearestDistance = d;
            }
        }
        return nearest;
    }
    std::optional<nubuck::v1::MouseEvent> nextMouseEvent(int timeoutMs = 10000) {
        const auto event = _peer->waitFor(
            [](const nubuck::v1::Envelope& e) { return e.has_event() && e.event().has_mouse(); },
            timeoutMs);
        return event ? std::optional(event->event().mouse()) : std::nullopt;
    }
    std::optional<nubuck::v1::VertexEdited> nextVertexEdit() {
        const auto event = _peer->waitFor([](const nubuck::v1::Envelope& e) {
            return e.has_event() && e.event().has_vertex_edited();
        });
        return event ? std::optional(event->event().vertex_edited()) : std::nullopt;
    }
    void rightDrag(nb::viewer::ui::RenderView* view, QPoint from, QPoint to) {
        QTest::mousePress(view, Qt::RightButton, {}, from);
        for (int step = 1; step <= 5; ++step) {
            const QPointF at = QPointF(from) + (QPointF(to - from) * step / 5.0);
            QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton,
                             Qt::RightButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::RightButton, {}, to);
    }

    nb::viewer::testing::WindowRig _rig;
    QTemporaryDir* _dir = nullptr;
    ViewerCore* _core = nullptr;
    MainWindow* _window = nullptr;
    std::unique_ptr<ProtocolPeer> _peer;
};

QTEST_MAIN(MainWindowGuiTest)
#include "main_window_gui_test.moc"
