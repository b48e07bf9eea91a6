#include "nbv/report/Image.hpp"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "nbv/common/AtomicFile.hpp"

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

namespace
{
/// libpng's write callback: the encoded bytes go to a string, which is written to the file whole.
void appendToString(png_structp png, png_bytep data, png_size_t length)
{
    static_cast<std::string *>(png_get_io_ptr(png))->append(reinterpret_cast<const char *>(data), length);
}

void noFlush(png_structp) {}

}  // namespace

void Image::writePng(const std::string &path) const
{
    std::string encoded;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png)))
    {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("cannot write image '" + path + "': libpng failed");
    }
    png_set_write_fn(png, &encoded, &appendToString, &noFlush);
    png_set_IHDR(png, info, static_cast<png_uint_32>(width_), static_cast<png_uint_32>(height_), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < height_; ++y)
        png_write_row(png, reinterpret_cast<png_const_bytep>(&pixels_[index(0, y)]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    writeFileAtomically(path, encoded);
}

}  // namespace nbv
