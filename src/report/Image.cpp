#include "nbv/report/Image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "BitmapFont.hpp"

namespace nbv
{
Image::Image(int width, int height, Rgb background)
  : width_(width)
  , height_(height)
  , pixels_(static_cast<std::size_t>(std::max(width, 0)) * std::max(height, 0), background)
{
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("image size must be positive, got " + std::to_string(width) + " x " +
                                    std::to_string(height));
}

void Image::set(int x, int y, Rgb colour)
{
    if (x >= 0 && y >= 0 && x < width_ && y < height_)
        pixels_[index(x, y)] = colour;
}

void Image::fillRect(int x0, int y0, int x1, int y1, Rgb colour)
{
    for (int y = std::max(0, y0); y <= std::min(height_ - 1, y1); ++y)
        for (int x = std::max(0, x0); x <= std::min(width_ - 1, x1); ++x)
            pixels_[index(x, y)] = colour;
}

void Image::drawLine(double x0, double y0, double x1, double y1, Rgb colour, int thickness)
{
    const double length = std::hypot(x1 - x0, y1 - y0);
    const int steps = std::max(1, static_cast<int>(std::ceil(length * 2.0)));
    const double half = 0.5 * (thickness - 1);
    for (int i = 0; i <= steps; ++i)
    {
        const double t = static_cast<double>(i) / steps;
        const double x = x0 + t * (x1 - x0);
        const double y = y0 + t * (y1 - y0);
        fillRect(static_cast<int>(std::lround(x - half)), static_cast<int>(std::lround(y - half)),
                 static_cast<int>(std::lround(x + half)), static_cast<int>(std::lround(y + half)), colour);
    }
}

void Image::fillCircle(double cx, double cy, double radius, Rgb colour)
{
    for (int y = static_cast<int>(std::floor(cy - radius)); y <= static_cast<int>(std::ceil(cy + radius)); ++y)
        for (int x = static_cast<int>(std::floor(cx - radius)); x <= static_cast<int>(std::ceil(cx + radius)); ++x)
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius)
                set(x, y, colour);
}

void Image::drawCircle(double cx, double cy, double radius, Rgb colour)
{
    const int steps = std::max(16, static_cast<int>(radius * 8.0));
    for (int i = 0; i < steps; ++i)
    {
        const double angle = 2.0 * M_PI * i / steps;
        set(static_cast<int>(std::lround(cx + radius * std::cos(angle))),
            static_cast<int>(std::lround(cy + radius * std::sin(angle))), colour);
    }
}

void Image::drawText(int x, int y, const std::string &text, Rgb colour, int scale)
{
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        const std::uint8_t *rows = glyphRows(text[i]);
        const int left = x + static_cast<int>(i) * kGlyphAdvance * scale;
        for (int row = 0; row < kGlyphHeight; ++row)
            for (int column = 0; column < kGlyphWidth; ++column)
                if (rows[row] & (1u << (kGlyphWidth - 1 - column)))
                    fillRect(left + column * scale, y + row * scale, left + (column + 1) * scale - 1,
                             y + (row + 1) * scale - 1, colour);
    }
}

int Image::textWidth(const std::string &text, int scale)
{
    return static_cast<int>(text.size()) * kGlyphAdvance * scale;
}

void Image::writePng(const std::string &path) const
{
    std::unique_ptr<std::FILE, int (*)(std::FILE *)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!file)
        throw std::runtime_error("cannot write image '" + path + "': cannot open the file for writing");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png)))
    {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("cannot write image '" + path + "': libpng failed");
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, static_cast<png_uint_32>(width_), static_cast<png_uint_32>(height_), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height_; ++y)
        png_write_row(png, reinterpret_cast<png_const_bytep>(&pixels_[index(0, y)]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
}

}  // namespace nbv
