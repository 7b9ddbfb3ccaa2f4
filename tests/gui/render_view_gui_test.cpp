// The render view inside a real window under X (Xvfb in the test run): it draws the
// world with Qt's GL context, and mouse and numpad drive the camera.
#include "viewer/ui/render_view.h"

#include "unit_cube.h"
#include "viewer/world/world.h"

#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdlib>

using nb::viewer::ClientInstance;
using nb::viewer::GraphDiffView;
using nb::viewer::MeshKey;
using nb::viewer::MeshPropertiesUpdate;
using nb::viewer::World;
using nb::viewer::ui::RenderView;

namespace {

void addCube(World& world, MeshKey key) {
    QVERIFY(!world.createMesh(key, MeshPropertiesUpdate{}).has_value());
    const GraphDiffView diff = nb::testing::unitCubeDiff();
    QVERIFY(!world.applyGraphDiff(key, diff).has_value());
}

void sendMouse(QWidget* widget, QEvent::Type type, QPoint at, Qt::MouseButton button,
               Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = {}) {
    QMouseEvent event(type, QPointF(at), widget->mapToGlobal(QPointF(at)), button, buttons,
                      modifiers);
    QApplication::sendEvent(widget, &event);
}

// What multisampling changed between an aliased image and a multisampled one of the same
// view: the pixels that differ, and how many of those lie between the aliased image's
// colours around them (an edge blended with what is beside it).
struct Smoothing {
    int differing = 0;
    int between = 0;
};

template <class Pixel>  // Pixel(image, x, y, channel) -> 0..255
Smoothing compareSmoothing(int width, int height, Pixel aliased, Pixel smooth) {
    constexpr int kTolerance = 6;
    Smoothing result;
    for (int y = 1; y + 1 < height; ++y) {
        for (int x = 1; x + 1 < width; ++x) {
            bool differs = false;
            bool inside = true;
            for (int c = 0; c < 3; ++c) {
                const int value = smooth(x, y, c);
                differs = differs || std::abs(value - aliased(x, y, c)) > kTolerance;
                int low = 255;
                int high = 0;
                for (int dy = -1; dy <= 1; ++dy) {
                    for (int dx = -1; dx <= 1; ++dx) {
                        low = std::min(low, aliased(x + dx, y + dy, c));
                        high = std::max(high, aliased(x + dx, y + dy, c));
                    }
                }
                inside = inside && value >= low - kTolerance && value <= high + kTolerance;
            }
            if (differs) {
                ++result.differing;
                result.between += inside ? 1 : 0;
            }
        }
    }
    return result;
}

}  // namespace

class RenderViewGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        _world = std::make_unique<World>();
        addCube(*_world, MeshKey{ClientInstance{7}, 1});
        _view = std::make_unique<RenderView>(*_world);
        _view->resize(320, 240);
        _view->show();
        QVERIFY(QTest::qWaitForWindowExposed(_view.get()));
        QTRY_VERIFY_WITH_TIMEOUT(_view->frameCount() > 0, 10000);
    }
    void cleanup() {
        _view.reset();
        _world.reset();
    }

    void drawsTheWorldWithQtsContext() {
        QVERIFY2(_view->isRendererReady(), qPrintable(_view->glDescription()));
        const QImage frame = _view->grabFramebuffer();
        QVERIFY(!frame.isNull());
        // The framed cube covers the middle; the corner is background.
        const QColor center = frame.pixelColor(frame.width() / 2, frame.height() / 2);
        const QColor corner = frame.pixelColor(2, 2);
        QVERIFY2(center != corner, qPrintable(center.name() + " vs " + corner.name()));
    }

    void flatFirstContentIsFramedAlongItsNormal() {
        // A second view whose first content is a mesh without vertices, then a 2-D result
        // in the z = 0 plane: the empty mesh frames nothing, the flat one is seen from +Z.
        World flat;
        const MeshKey key{ClientInstance{8}, 1};
        QVERIFY(!flat.createMesh(key, MeshPropertiesUpdate{}).has_value());
        RenderView view(flat);
        view.resize(320, 240);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QTRY_VERIFY_WITH_TIMEOUT(view.frameCount() > 0, 10000);
        const glm::vec3 defaultForward = view.camera().forward();
        static const double positions[] = {0, 0, 0, 4, 0, 0, 4, 3, 0, 0, 3, 0};
        static const std::uint32_t square[] = {0, 1, 2, 3};
        GraphDiffView diff;
        diff.addedVertices.positions = positions;
        diff.addedFaces.uniformSize = 4;
        diff.addedFaces.vertexIds = square;
        QVERIFY(!flat.applyGraphDiff(key, diff).has_value());
        const int frames = view.frameCount();
        view.update();
        QTRY_VERIFY_WITH_TIMEOUT(view.frameCount() > frames, 10000);
        QVERIFY(glm::length(view.camera().forward() - glm::vec3(0, 0, -1)) < 1e-4f);
        QVERIFY(glm::length(defaultForward - glm::vec3(0, 0, -1)) > 0.1f);
        QVERIFY(glm::length(view.camera().target() - glm::vec3(2, 1.5, 0)) < 1e-4f);
    }

    void leftDragOrbits() {
        const glm::vec3 eyeBefore = _view->camera().eye();
        const glm::vec3 target = _view->camera().target();
        QSignalSpy changed(_view.get(), &RenderView::cameraChanged);
        sendMouse(_view.get(), QEvent::MouseButtonPress, {100, 120}, Qt::LeftButton,
                  Qt::LeftButton);
        for (int x = 110; x <= 200; x += 10) {
            sendMouse(_view.get(), QEvent::MouseMove, {x, 120}, Qt::NoButton, Qt::LeftButton);
        }
        sendMouse(_view.get(), QEvent::MouseButtonRelease, {200, 120}, Qt::LeftButton,
                  Qt::NoButton);
        QVERIFY(changed.count() > 0);
        QVERIFY(glm::length(_view->camera().eye() - eyeBefore) > 0.1f);
        QVERIFY(glm::length(_view->camera().target() - target) < 1e-4f);
        const quint64 frames = _view->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(_view->frameCount() > frames, 5000);
    }

    void shiftLeftDragPansAndWheelZooms() {
        const glm::vec3 target = _view->camera().target();
        sendMouse(_view.get(), QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton, Qt::LeftButton,
                  Qt::ShiftModifier);
        sendMouse(_view.get(), QEvent::MouseMove, {150, 100}, Qt::NoButton, Qt::LeftButton,
                  Qt::ShiftModifier);
        sendMouse(_view.get(), QEvent::MouseButtonRelease, {150, 100}, Qt::LeftButton, Qt::NoButton,
                  Qt::ShiftModifier);
        QVERIFY(glm::length(_view->camera().target() - target) > 1e-3f);

        const float distance = _view->camera().distance();
        QWheelEvent wheel(QPointF(100, 100), _view->mapToGlobal(QPointF(100, 100)), QPoint(),
                          QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(_view.get(), &wheel);
        QVERIFY(_view->camera().distance() < distance);
    }

    void numpadViews() {
        QTest::keyClick(_view.get(), Qt::Key_7, Qt::KeypadModifier);
        QVERIFY(glm::length(_view->camera().forward() - glm::vec3(0, 0, -1)) < 1e-4f);
        QVERIFY(glm::length(_view->camera().up() - glm::vec3(0, 1, 0)) < 1e-4f);
        QTest::keyClick(_view.get(), Qt::Key_1, Qt::KeypadModifier);
        QVERIFY(glm::length(_view->camera().forward() - glm::vec3(0, 1, 0)) < 1e-4f);
        QTest::keyClick(_view.get(), Qt::Key_3, Qt::KeypadModifier | Qt::ShiftModifier);
        QVERIFY(glm::length(_view->camera().forward() - glm::vec3(1, 0, 0)) < 1e-4f);
        // X11 sends Shift + numpad 7 as keypad Home.
        QTest::keyClick(_view.get(), Qt::Key_Home, Qt::KeypadModifier);
        QVERIFY(glm::length(_view->camera().forward() - glm::vec3(0, 0, 1)) < 1e-4f);
        QVERIFY(!_view->camera().isOrthographic());
        QTest::keyClick(_view.get(), Qt::Key_5, Qt::KeypadModifier);
        QVERIFY(_view->camera().isOrthographic());
    }

    void screenshotLargerThanTheWindow() {
        std::string error;
        const auto image = _view->renderScreenshot({1200, 900}, error);
        QVERIFY2(image.has_value(), error.c_str());
        QCOMPARE(image->width, 1200);
        QCOMPARE(image->height, 900);
        const std::uint8_t* center = image->pixel(600, 450);
        const std::uint8_t* corner = image->pixel(3, 3);
        QVERIFY(center[0] != corner[0] || center[1] != corner[1] || center[2] != corner[2]);
    }

    void multisamplingBlendsTheEdgesOfTheViewAndItsScreenshots() {
        // r_msaa 0 against 4: only pixels along the cube's silhouette change, each to a
        // colour between those beside it in the aliased frame. Faces only: drawn edges and
        // points are smoothed by their shaders already.
        MeshPropertiesUpdate facesOnly;
        facesOnly.renderMode = nb::viewer::kRenderFaces;
        QVERIFY(!_world->setMeshProperties(MeshKey{ClientInstance{7}, 1}, facesOnly).has_value());
        _view->setSamples(0);
        const QImage aliased = _view->grabFramebuffer();
        std::string error;
        const auto aliasedShot = _view->renderScreenshot({320, 240}, error);
        QVERIFY2(aliasedShot.has_value(), error.c_str());
        _view->setSamples(4);
        QCOMPARE(_view->samples(), 4);
        const QImage smooth = _view->grabFramebuffer();
        const auto smoothShot = _view->renderScreenshot({320, 240}, error);
        QVERIFY2(smoothShot.has_value(), error.c_str());
        QCOMPARE(smooth.size(), aliased.size());

        auto qtPixel = [](const QImage& image) {
            return [&image](int x, int y, int c) {
                const QRgb rgb = image.pixel(x, y);
                return c == 0 ? qRed(rgb) : c == 1 ? qGreen(rgb) : qBlue(rgb);
            };
        };
        const Smoothing view =
            compareSmoothing(aliased.width(), aliased.height(), qtPixel(aliased), qtPixel(smooth));
        const int pixels = aliased.width() * aliased.height();
        QVERIFY2(view.differing > 100 && view.differing < pixels / 10,
                 qPrintable(QString("%1 of %2 pixels changed").arg(view.differing).arg(pixels)));
        QVERIFY2(view.between >= view.differing * 9 / 10,
                 qPrintable(QString("%1 of %2 changed pixels lie between their neighbours")
                                .arg(view.between)
                                .arg(view.differing)));

        auto rgbaPixel = [](const nb::viewer::render::RgbaImage& image) {
            return [&image](int x, int y, int c) { return int(image.pixel(x, y)[c]); };
        };
        const Smoothing shot =
            compareSmoothing(320, 240, rgbaPixel(*aliasedShot), rgbaPixel(*smoothShot));
        QVERIFY2(shot.differing > 100 && shot.differing < pixels / 10,
                 qPrintable(QString("screenshot: %1 pixels changed").arg(shot.differing)));
        QVERIFY(shot.between >= shot.differing * 9 / 10);
    }

private:
    std::unique_ptr<World> _world;
    std::unique_ptr<RenderView> _view;
};

QTEST_MAIN(RenderViewGuiTest)
#include "render_view_gui_test.moc"
