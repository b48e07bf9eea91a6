#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace nbv
{
struct Rgb
{
    std::uint8_t r{0}, g{0}, b{0};
};

/// An 8-bit RGB raster, row 0 at the top, with the few drawing primitives the figures need.
class Image
{
public:
    Image(int width, int height, Rgb background = {255, 255, 255});

    int width() const { return width_; }
    int height() const { return height_; }
    Rgb at(int x, int y) const { return pixels_[index(x, y)]; }
    /// Pixels outside the image are ignored by every drawing call.
    void set(int x, int y, Rgb colour);
    void fillRect(int x0, int y0, int x1, int y1, Rgb colour);
    void drawLine(double x0, double y0, double x1, double y1, Rgb colour, int thickness = 1);
    void fillCircle(double cx, double cy, double radius, Rgb colour);
    void drawCircle(double cx, double cy, double radius, Rgb colour);
    /// Text in the built-in 5 x 7 font, `scale` pixels per font dot, top-left corner at (x, y).
    void drawText(int x, int y, const std::string &text, Rgb colour, int scale = 1);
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
