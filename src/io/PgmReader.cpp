// Ours on purpose: PGM is a header and samples, and libnetpbm fails by exit() or longjmp where we must throw.
#include <algorithm>
#include <cctype>
#include <fstream>

#include "GreyImage.hpp"
#include "LoaderSupport.hpp"

namespace nbv::loader
{
namespace
{
/// Next header token of a PGM, skipping white space and `#` comments.
std::string nextPgmToken(std::istream &stream)
{
    std::string token;
    while (stream)
    {
        const int c = stream.get();
        if (c == '#')
        {
            std::string ignored;
            std::getline(stream, ignored);
            continue;
        }
        if (std::isspace(c) || c == EOF)
        {
            if (!token.empty())
                return token;
            continue;
        }
        token.push_back(static_cast<char>(c));
    }
    return token;
}

int parseHeaderInt(const std::string &path, const std::string &what, const std::string &token, int max_value)
{
    if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos || token.size() > 9)
        fail(path, "PGM " + what + " must be a positive integer, got '" + token + "'");
    const int value = std::stoi(token);
    if (value <= 0 || value > max_value)
        fail(path, "PGM " + what + " " + token + " is out of range (1.." + std::to_string(max_value) + ")");
    return value;
}

void readBinarySamples(std::istream &file, const std::string &path, GreyImage &image)
{
    const std::size_t pixels = image.samples.size();
    const int bytes_per_pixel = image.max_value > 255 ? 2 : 1;
    std::vector<unsigned char> raw(pixels * bytes_per_pixel);
    file.read(reinterpret_cast<char *>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(file.gcount()) != raw.size())
        fail(path, "image data is truncated (" + std::to_string(file.gcount()) + " of " + std::to_string(raw.size()) +
                       " bytes)");
    for (std::size_t i = 0; i < pixels; ++i)
    {
        const int value = bytes_per_pixel == 1 ? raw[i] : (raw[2 * i] << 8) | raw[2 * i + 1];
        image.samples[i] = static_cast<std::uint16_t>(std::min(value, image.max_value));
    }
}

void readTextSamples(std::istream &file, const std::string &path, GreyImage &image)
{
    const std::size_t pixels = image.samples.size();
    for (std::size_t i = 0; i < pixels; ++i)
    {
        const std::string token = nextPgmToken(file);
        if (token.empty())
            fail(path, "image data is truncated (" + std::to_string(i) + " of " + std::to_string(pixels) + " pixels)");
        if (token.find_first_not_of("0123456789") != std::string::npos || token.size() > 5 ||
            std::stoi(token) > image.max_value)
            fail(path, "pixel " + std::to_string(i) + " ('" + token + "') is not a value in 0.." +
                           std::to_string(image.max_value));
        image.samples[i] = static_cast<std::uint16_t>(std::stoi(token));
    }
}

}  // namespace

GreyImage readPgm(const std::string &path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file)
        fail(path, "image file not found or not readable");
    const std::string magic = nextPgmToken(file);
    if (magic != "P5" && magic != "P2")
        fail(path, "not a PGM image (magic '" + magic + "', expected P5 or P2)");
    GreyImage image;
    constexpr int kMaxSide = 100000;
    image.width = parseHeaderInt(path, "width", nextPgmToken(file), kMaxSide);
    image.height = parseHeaderInt(path, "height", nextPgmToken(file), kMaxSide);
    image.max_value = parseHeaderInt(path, "maximum value", nextPgmToken(file), 65535);
    loader::requireWorldCells(path, image.width, image.height, "a PGM image");
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    // Checked against the file before the samples are allocated: a 20-byte header may promise 400 M pixels.
    // A binary sample takes one or two bytes; a text one at least a digit and a separator, but the last.
    const std::uintmax_t needed_bytes =
        magic == "P5" ? pixels * (image.max_value > 255 ? 2u : 1u) : 2u * static_cast<std::uintmax_t>(pixels) - 1u;
    const std::uintmax_t left_bytes = loader::bytesLeft(file);
    if (left_bytes < needed_bytes)
        fail(path, "image data is truncated (" + std::to_string(image.width) + " x " + std::to_string(image.height) +
                       " pixels need at least " + std::to_string(needed_bytes) + " bytes, the file has " +
                       std::to_string(left_bytes) + " after the header)");
    image.samples.resize(pixels);
    if (magic == "P5")
        readBinarySamples(file, path, image);
    else
        readTextSamples(file, path, image);
    return image;
}

}  // namespace nbv::loader
