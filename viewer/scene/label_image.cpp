#include "viewer/scene/label_image.h"

#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace nb::viewer::scene {

std::optional<render::RgbaImage> labelImage(const std::string& text, int pixelHeight, bool halo) {
    pixelHeight = std::clamp(pixelHeight, 1, kLabelPixelHeight);
    if (text.empty() || qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        return std::nullopt;
    }
    // One line, and no more than fits the widest image: a client may send megabytes.
    const std::size_t bytes = std::min<std::size_t>(text.size(), 4 * kLabelMaxCharacters);
    QString line = QString::fromUtf8(text.data(), qsizetype(bytes));
    line = line.left(line.indexOf(QLatin1Char('\n'))).left(kLabelMaxCharacters);
    QFont font;
    font.setStyleHint(QFont::SansSerif);
    // The font's ascent + descent fill the image's height.
    font.setPixelSize(std::max(1, int(std::lround(pixelHeight * 0.8))));
    const QFontMetricsF metrics(font);
    const double scale = pixelHeight / std::max(1.0, metrics.ascent() + metrics.descent());
    font.setPixelSize(std::max(1, int(std::floor(font.pixelSize() * scale))));
    const QFontMetricsF fitted(font);
    line = fitted.elidedText(line, Qt::ElideRight, kLabelMaxWidth - 2);
    const double margin = halo ? 1.0 + kHaloPx : 1.0;
    const int width = int(std::clamp(std::ceil(fitted.horizontalAdvance(line)) + 2.0 * margin, 1.0,
                                     double(kLabelMaxWidth)));

    QImage image(width, pixelHeight, QImage::Format_RGBA8888);
    image.fill(Qt::transparent);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::TextAntialiasing);
        const QPointF origin(margin, fitted.ascent());
        if (halo) {
            // Black (rgb 0) around the glyphs, under the white glyphs (rgb 1).
            QPainterPath path;
            path.addText(origin, font, line);
            painter.strokePath(
                path, QPen(Qt::black, 2.0 * kHaloPx, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        }
        painter.setFont(font);
        painter.setPen(Qt::white);
        painter.drawText(origin, line);
    }
    render::RgbaImage out;
    out.width = image.width();
    out.height = image.height();
    out.pixels.resize(std::size_t(out.width) * std::size_t(out.height) * 4);
    for (int y = 0; y < out.height; ++y) {
        std::memcpy(out.pixels.data() + std::size_t(y) * std::size_t(out.width) * 4,
                    image.constScanLine(y), std::size_t(out.width) * 4);
    }
    return out;
}

}  // namespace nb::viewer::scene
