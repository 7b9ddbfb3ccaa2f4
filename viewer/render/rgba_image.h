#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nb::viewer::render {

/// An 8-bit RGBA image, rows top to bottom, tightly packed (width * 4 bytes per row).
struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;

    const std::uint8_t* pixel(int x, int y) const {
        return pixels.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                                static_cast<std::size_t>(x)) *
                                   4;
    }
};

/// Writes `image` as a PNG file. Returns false with a message naming the path on failure.
bool writePng(const RgbaImage& image, const std::string& path, std::string& error);
/// The PNG encoding of `image` (for replies that carry the bytes).
std::vector<std::uint8_t> encodePng(const RgbaImage& image);
/// Reads a PNG (or any format Qt reads) as RGBA.
std::optional<RgbaImage> readPng(const std::string& path, std::string& error);

}  // namespace nb::viewer::render
