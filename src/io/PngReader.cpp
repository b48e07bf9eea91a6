// Through libpng on purpose: PNG's compression, filters and chunk checks are not ours to rewrite.
#include <png.h>

#include <fstream>

#include "GreyImage.hpp"
#include "LoaderSupport.hpp"

namespace nbv::loader
{
GreyImage readPng(const std::string &path)
{
    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str()))
        fail(path, std::string("not a readable PNG image (") + png.message + ")");
    const std::size_t pixels = static_cast<std::size_t>(png.width) * static_cast<std::size_t>(png.height);
    // Deflate packs at most 1032 bytes into one and a pixel takes at least one bit, so a file of N bytes holds at
    // most 8256 N pixels: a larger header lies, and is refused before its pixels are allocated.
    std::ifstream file = loader::openForReading(path);
    const double most_pixels = 8.0 * 1032.0 * static_cast<double>(loader::bytesLeft(file));
    try
    {
        loader::requireWorldCells(path, png.width, png.height, "a PNG image");
        if (pixels == 0 || static_cast<double>(pixels) > most_pixels)
            fail(path, "PNG of " + std::to_string(png.width) + " x " + std::to_string(png.height) +
                           " pixels is empty or larger than its " + std::to_string(loader::bytesLeft(file)) +
                           " bytes can hold");
    }
    catch (...)
    {
        png_image_free(&png);
        throw;
    }
    // RGB, not libpng's grey conversion: map_server takes the plain mean of the colour channels.
    png.format = PNG_FORMAT_RGB;
    std::vector<png_byte> rgb(PNG_IMAGE_SIZE(png));
    if (!png_image_finish_read(&png, nullptr, rgb.data(), 0, nullptr))
        fail(path, std::string("PNG image data is broken (") + png.message + ")");

    GreyImage image;
    image.width = static_cast<int>(png.width);
    image.height = static_cast<int>(png.height);
    image.max_value = 255;
    image.samples.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i)
        image.samples[i] = static_cast<std::uint16_t>((rgb[3 * i] + rgb[3 * i + 1] + rgb[3 * i + 2]) / 3);
    return image;
}

}  // namespace nbv::loader
