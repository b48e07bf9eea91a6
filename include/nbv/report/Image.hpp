#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace nbv
{
/// A colour, 8 bits per channel.
struct Rgb
{
    std::uint8_t r{0};  ///< red
    std::uint8_t g{0};  ///< green
    std::uint8_t b{0};  ///< blue
};

/// An 8-bit RGB raster, row 0 at the top: what the figures are drawn into (src/report/Canvas) and how they are
/// written as PNG.
class Image
{
public:
    /// A `width` x `height` image filled with `background`.
    Image(int width, int height, Rgb background = {255, 255, 255});

    /// Pixels per row.
    int width() const { return width_; }
    /// Rows.
    int height() const { return height_; }
    /// The pixel at column x, row y (inside the image).
    Rgb at(int x, int y) const { return pixels_[index(x, y)]; }
    /// Sets the pixel at column x, row y; pixels outside the image are ignored.
    void set(int x, int y, Rgb colour);
    /// Writes a PNG file; throws std::runtime_error naming the file on failure.
    void writePng(const std::string &path) const;

private:
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
    int width_;
    int height_;
    std::vector<Rgb> pixels_;
};

}  // namespace nbv
