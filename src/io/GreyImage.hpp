#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace nbv::loader
{
/// A map image as map_server reads it: one grey level per pixel (the mean of the colour channels; alpha ignored),
/// row 0 at the top.
struct GreyImage
{
    int width{0};
    int height{0};
    int max_value{255};
    std::vector<std::uint16_t> samples;

    std::uint16_t at(int column, int row) const { return samples[static_cast<std::size_t>(row) * width + column]; }
};

/// Reads a PGM (P5 or P2, comments allowed in the header) or a PNG (any colour type, 8 bits per channel after
/// libpng's conversion), picked by the file's first bytes. Fails naming the file and the reason.
GreyImage readGreyImage(const std::string &path);

GreyImage readPgm(const std::string &path);
GreyImage readPng(const std::string &path);

}  // namespace nbv::loader
