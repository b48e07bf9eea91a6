#include "nbv/io/WorldFormats.hpp"

#include "LoaderSupport.hpp"
#include "nbv/io/HouseExpoWorld.hpp"
#include "nbv/io/MapServerLoader.hpp"
#include "nbv/io/MovingAiWorld.hpp"
#include "nbv/io/OctoMapWorld.hpp"

namespace nbv
{
const std::vector<WorldFormat> &worldFormats()
{
    static const std::vector<WorldFormat> formats = {
        {"map_server",
         {".yaml", ".yml"},
         {"FuzzMapServerYaml", "FuzzPgm", "FuzzPng"},
         [](const std::string &path, const WorldFormatSettings &) { return loadMapServerWorld(path); }},
        {"MovingAI",
         {".map"},
         {"FuzzMovingAi"},
         [](const std::string &path, const WorldFormatSettings &settings)
         { return loadMovingAiWorld(path, settings.cell_size_m); }},
        {"OctoMap",
         {".bt", ".ot"},
         {"FuzzOctoMap", "FuzzOctoMapFull"},
         [](const std::string &path, const WorldFormatSettings &settings)
         { return loadOctoMapWorld(path, settings.height_band); }},
        {"HouseExpo",
         {".json"},
         {"FuzzHouseExpo"},
         [](const std::string &path, const WorldFormatSettings &settings)
         { return loadHouseExpoWorld(path, settings.cell_size_m); }},
    };
    return formats;
}

const WorldFormat *worldFormatFor(const std::string &path)
{
    for (const WorldFormat &format : worldFormats())
        for (const std::string &extension : format.extensions)
            if (loader::endsWith(path, extension))
                return &format;
    return nullptr;
}

std::string supportedWorldFormats()
{
    std::string text;
    for (const WorldFormat &format : worldFormats())
    {
        text += (text.empty() ? "" : ", ") + format.name;
        for (std::size_t i = 0; i < format.extensions.size(); ++i)
            text += (i == 0 ? " " : " / ") + format.extensions[i];
    }
    return text;
}

}  // namespace nbv
