#include "nbv/MapServerLoader.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace nbv
{
namespace
{
[[noreturn]] void fail(const std::string &path, const std::string &reason)
{
    throw std::runtime_error("cannot load map '" + path + "': " + reason);
}

std::string trim(const std::string &text)
{
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
        return "";
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

/// The flat `key: value` subset of YAML that map_server files use.
std::map<std::string, std::string> readYamlKeys(const std::string &path)
{
    std::ifstream file(path);
    if (!file)
        fail(path, "file not found or not readable");
    std::map<std::string, std::string> keys;
    std::string line;
    while (std::getline(file, line))
    {
        const auto comment = line.find('#');
        if (comment != std::string::npos)
            line.erase(comment);
        const auto colon = line.find(':');
        if (trim(line).empty())
            continue;
        if (colon == std::string::npos)
            fail(path, "line '" + trim(line) + "' is not 'key: value'");
        keys[trim(line.substr(0, colon))] = trim(line.substr(colon + 1));
    }
    return keys;
}

double parseNumber(const std::string &path, const std::string &key, const std::string &text)
{
    std::istringstream stream(text);
    double value = 0.0;
    stream >> value;
    if (!stream || !(stream >> std::ws).eof() || !std::isfinite(value))
        fail(path, "'" + key + "' must be a number, got '" + text + "'");
    return value;
}

std::vector<double> parseList(const std::string &path, const std::string &key, const std::string &text)
{
    if (text.size() < 2 || text.front() != '[' || text.back() != ']')
        fail(path, "'" + key + "' must be a list like [a, b], got '" + text + "'");
    std::vector<double> values;
    std::stringstream items(text.substr(1, text.size() - 2));
    std::string item;
    while (std::getline(items, item, ','))
        values.push_back(parseNumber(path, key, trim(item)));
    return values;
}

std::string resolveRelative(const std::string &yaml_path, const std::string &image)
{
    if (!image.empty() && image.front() == '/')
        return image;
    const auto slash = yaml_path.find_last_of('/');
    return slash == std::string::npos ? image : yaml_path.substr(0, slash + 1) + image;
}

std::string unquote(const std::string &text)
{
    if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') && text.back() == text.front())
        return text.substr(1, text.size() - 2);
    return text;
}

struct GreyImage
{
    int width{0};
    int height{0};
    std::vector<double> values;  // 0 (black) .. 1 (white), row 0 at the top
};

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
    const int max_value = parseHeaderInt(path, "maximum value", nextPgmToken(file), 65535);
    const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (pixels > 400'000'000u)
        fail(path, "image of " + std::to_string(image.width) + " x " + std::to_string(image.height) + " is too large");
    image.values.resize(pixels);
    if (magic == "P5")
    {
        const int bytes_per_pixel = max_value > 255 ? 2 : 1;
        std::vector<unsigned char> raw(pixels * bytes_per_pixel);
        file.read(reinterpret_cast<char *>(raw.data()), static_cast<std::streamsize>(raw.size()));
        if (static_cast<std::size_t>(file.gcount()) != raw.size())
            fail(path, "image data is truncated (" + std::to_string(file.gcount()) + " of " +
                           std::to_string(raw.size()) + " bytes)");
        for (std::size_t i = 0; i < pixels; ++i)
        {
            const int value = bytes_per_pixel == 1 ? raw[i] : (raw[2 * i] << 8) | raw[2 * i + 1];
            image.values[i] = static_cast<double>(std::min(value, max_value)) / max_value;
        }
    }
    else
    {
        for (std::size_t i = 0; i < pixels; ++i)
        {
            const std::string token = nextPgmToken(file);
            if (token.empty())
                fail(path,
                     "image data is truncated (" + std::to_string(i) + " of " + std::to_string(pixels) + " pixels)");
            if (token.find_first_not_of("0123456789") != std::string::npos || token.size() > 5 ||
                std::stoi(token) > max_value)
                fail(path, "pixel " + std::to_string(i) + " ('" + token + "') is not a value in 0.." +
                               std::to_string(max_value));
            image.values[i] = static_cast<double>(std::stoi(token)) / max_value;
        }
    }
    return image;
}

}  // namespace

WorldFile loadMapServerWorld(const std::string &yaml_path)
{
    const auto keys = readYamlKeys(yaml_path);
    const auto require = [&](const std::string &key) -> const std::string &
    {
        const auto it = keys.find(key);
        if (it == keys.end())
            fail(yaml_path, "missing key '" + key + "'");
        return it->second;
    };

    const double resolution = parseNumber(yaml_path, "resolution", require("resolution"));
    if (resolution <= 0.0)
        fail(yaml_path, "'resolution' must be positive, got " + require("resolution"));
    const std::vector<double> origin = parseList(yaml_path, "origin", require("origin"));
    if (origin.size() != 3)
        fail(yaml_path, "'origin' must be [x, y, yaw]");
    if (origin[2] != 0.0)
        fail(yaml_path, "a rotated origin (yaw " + std::to_string(origin[2]) + ") is not supported");
    const bool negate = keys.count("negate") && parseNumber(yaml_path, "negate", keys.at("negate")) != 0.0;
    const double free_threshold =
        keys.count("free_thresh") ? parseNumber(yaml_path, "free_thresh", keys.at("free_thresh")) : 0.196;
    if (keys.count("mode") && keys.at("mode") != "trinary" && keys.at("mode") != "scale")
        fail(yaml_path, "map mode '" + keys.at("mode") + "' is not supported (trinary or scale)");

    const std::string image_path = resolveRelative(yaml_path, unquote(require("image")));
    const GreyImage image = readPgm(image_path);

    const GridGeometry geometry(Position(origin[0], origin[1]), resolution, image.width, image.height);
    std::vector<std::uint8_t> walls(geometry.cellCount(), 1);
    for (int row = 0; row < image.height; ++row)
        for (int column = 0; column < image.width; ++column)
        {
            const double value = image.values[static_cast<std::size_t>(row) * image.width + column];
            const double occupancy = negate ? value : 1.0 - value;
            const Index cell(column, image.height - 1 - row);  // image row 0 is the top of the map
            walls[geometry.linear(cell)] = occupancy < free_threshold ? 0 : 1;
        }

    WorldFile result{yaml_path, World(geometry, std::move(walls)), std::nullopt, {}};
    if (keys.count("start_pose"))
    {
        const std::vector<double> pose = parseList(yaml_path, "start_pose", keys.at("start_pose"));
        if (pose.size() != 3)
            fail(yaml_path, "'start_pose' must be [x, y, yaw]");
        result.start_pose = Pose2{pose[0], pose[1], pose[2]};
    }
    if (keys.count("coverage_thresholds_m2"))
        result.coverage_thresholds_m2 =
            parseList(yaml_path, "coverage_thresholds_m2", keys.at("coverage_thresholds_m2"));
    return result;
}

}  // namespace nbv
