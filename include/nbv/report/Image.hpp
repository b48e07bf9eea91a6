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

/// An 8-bit RGB raster, row 0 at the top, with the few drawing primitives the figures need.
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
    /// Pixels outside the image are ignored by every drawing call.
    void set(int x, int y, Rgb colour);
    /// Fills the pixels from (x0, y0) to (x1, y1), both included.
    void fillRect(int x0, int y0, int x1, int y1, Rgb colour);
    /// A line `thickness` pixels wide between two points in pixel coordinates.
    void drawLine(double x0, double y0, double x1, double y1, Rgb colour, int thickness = 1);
    /// A filled disk.
    void fillCircle(double cx, double cy, double radius, Rgb colour);
    /// A circle's outline.
    void drawCircle(double cx, double cy, double radius, Rgb colour);
    /// Text in the built-in 5 x 7 font, `scale` pixels per font dot, top-left corner at (x, y).
    void drawText(int x, int y, const std::string &text, Rgb colour, int scale = 1);
    /// The width in pixels that drawText() takes for `text`.
    static int textWidth(const std::string &text, int scale = 1);
    /// Writes a PNG file; throws std::runtime_error naming the file on failure.
    void writePng(const std::string &path) const;

private:
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
    int width_;
    int height_;
    std::vector<Rgb> pixels_;
};

}  // namespace nbv
