// The real main window with the real viewer core and a real client over ZeroMQ: menus
// filled by operator registrations send the invoke event back; the outliner and status
// bar follow the world; F12 and the protocol take screenshots; numpad and drags move the
// camera; an operator's panel sends widget events and follows UpdateWidget.
#include "protocol_peer.h"

#include "ui/core_event_pump.h"
#include "ui/log_widget.h"
#include "ui/main_window.h"
#include "ui/operator_panel.h"
#include "ui/outliner.h"
#include "ui/render_view.h"

#include "viewer/app/viewer_core.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <glm/geometric.hpp>

using nb::viewer::OperatorMenu;
using nb::viewer::ViewerCore;
using nb::viewer::ViewerCoreOptions;
using nb::viewer::testing::ProtocolPeer;
using nb::viewer::ui::CoreEventPump;
using nb::viewer::ui::MainWindow;
using nb::viewer::ui::MainWindowOptions;

namespace {

QAction* findAction(QMenu* menu, const QString& text) {
    for (QAction* action : menu->actions()) {
        if (action->menu() != nullptr) {
            if (QAction* inner = findAction(action->menu(), text)) {
                return inner;
            }
        } else if (action->text() == text) {
            return action;
        }
    }
    return nullptr;
}

}  // namespace

class MainWindowGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        _dir = std::make_unique<QTemporaryDir>();
        QVERIFY(_dir->isValid());
        ViewerCoreOptions options;
        options.endpoint = "ipc://" + _dir->filePath("viewer.sock").toStdString();
        _core = std::make_unique<ViewerCore>(options);
        std::string error;
        QVERIFY2(_core->start(&error), error.c_str());
        MainWindowOptions windowOptions;
        windowOptions.screenshotDir = _dir->path();
        _window = std::make_unique<MainWindow>(*_core, windowOptions);
        _core->setHost(_window.get());
        _pump = std::make_unique<CoreEventPump>(*_core);
        _window->show();
        QVERIFY(QTest::qWaitForWindowExposed(_window.get()));
        _peer = std::make_unique<ProtocolPeer>(options.endpoint);
        QVERIFY(_peer->handshake("gui-test", 0x5eed));
    }

    void cleanup() {
        _peer.reset();
        _pump.reset();
        _core->setHost(nullptr);
        _window.reset();
        _core->stop();
        _core.reset();
        _dir.reset();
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
        QCOMPARE(panel->emptyText(), QString());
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
        _window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(_window.get()));
        QTest::keyClick(_window->renderView(), Qt::Key_F12);
        const QStringList pngs = QDir(_dir->path()).entryList({"nubuck-*.png"}, QDir::Files);
        QCOMPARE(pngs.size(), 1);
        const QImage image(QDir(_dir->path()).filePath(pngs.front()));
        QVERIFY(!image.isNull());
        const qreal ratio = _window->renderView()->devicePixelRatioF();
        QCOMPARE(image.width(), int(_window->renderView()->width() * ratio));
        QVERIFY(_window->logWidget()->toPlainText().contains("screenshot saved to"));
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

    void sendCube() {
        nubuck::v1::Envelope create;
        create.mutable_create_mesh()->set_mesh(1);
        create.mutable_create_mesh()->mutable_properties()->set_name("cube");
        _peer->send(create);
        nubuck::v1::Envelope diff;
        auto* graph = diff.mutable_graph_diff();
        graph->set_mesh(1);
        graph->set_reset(true);
        const double positions[] = {-0.5, -0.5, -0.5, 0.5,  -0.5, -0.5, 0.5, 0.5,
                                    -0.5, -0.5, 0.5,  -0.5, -0.5, -0.5, 0.5, 0.5,
                                    -0.5, 0.5,  0.5,  0.5,  0.5,  -0.5, 0.5, 0.5};
        for (double p : positions) {
            graph->mutable_added_vertices()->add_positions(p);
        }
        const std::uint32_t cycles[] = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                        2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
        graph->mutable_added_faces()->set_uniform_size(4);
        for (std::uint32_t v : cycles) {
            graph->mutable_added_faces()->add_vertex_ids(v);
        }
        _peer->send(diff);
        QTRY_VERIFY_WITH_TIMEOUT(
            !_core->world().meshes().empty() &&
                _core->world().meshes().begin()->second->graph().faceCount() == 6,
            10000);
    }

    std::unique_ptr<QTemporaryDir> _dir;
    std::unique_ptr<ViewerCore> _core;
    std::unique_ptr<MainWindow> _window;
    std::unique_ptr<CoreEventPump> _pump;
    std::unique_ptr<ProtocolPeer> _peer;
};

QTEST_MAIN(MainWindowGuiTest)
#include "main_window_gui_test.moc"
