#include "viewer/render/rgba_image.h"

#include <QBuffer>
#include <QImage>
#include <QImageWriter>

#include <cstring>

namespace nb::viewer::render {
namespace {

QImage toQImage(const RgbaImage& image) {
    // Wraps the pixels without copying; callers use the QImage before `image` changes.
    return QImage(image.pixels.data(), image.width, image.height, image.width * 4,
                  QImage::Format_RGBA8888);
}

}  // namespace

bool writePng(const RgbaImage& image, const std::string& path, std::string& error) {
    if (image.width <= 0 || image.height <= 0) {
        error = "cannot write an empty image to " + path;
        return false;
    }
    QImageWriter writer(QString::fromStdString(path), "png");
    if (!writer.write(toQImage(image))) {
        error = "cannot write " + path + ": " + writer.errorString().toStdString();
        return false;
    }
    return true;
}

std::vector<std::uint8_t> encodePng(const RgbaImage& image) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    toQImage(image).save(&buffer, "PNG");
    return {bytes.begin(), bytes.end()};
}

std::optional<RgbaImage> readPng(const std::string& path, std::string& error) {
    QImage loaded(QString::fromStdString(path));
    if (loaded.isNull()) {
        error = "cannot read image " + path;
        return std::nullopt;
    }
    loaded = loaded.convertToFormat(QImage::Format_RGBA8888);
    RgbaImage image;
    image.width = loaded.width();
    image.height = loaded.height();
    image.pixels.resize(static_cast<std::size_t>(image.width) * image.height * 4);
    for (int y = 0; y < image.height; ++y) {
        std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * image.width * 4,
                    loaded.constScanLine(y), static_cast<std::size_t>(image.width) * 4);
    }
    return image;
}

}  // namespace nb::viewer::render
