#include "nbv/report/Image.hpp"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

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
