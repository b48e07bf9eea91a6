#include "LoaderSupport.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace nbv::loader
{
std::string trim(const std::string &text)
{
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
        return "";
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

std::string unquote(const std::string &text)
{
    if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'') && text.back() == text.front())
        return text.substr(1, text.size() - 2);
    return text;
}

std::string resolveRelative(const std::string &reference_file, const std::string &relative)
{
    if (!relative.empty() && relative.front() == '/')
        return relative;
    const auto slash = reference_file.find_last_of('/');
    return slash == std::string::npos ? relative : reference_file.substr(0, slash + 1) + relative;
}

FlatYaml readFlatYaml(const std::string &path)
{
    std::ifstream file(path);
    if (!file)
        fail(path, "file not found or not readable");
    FlatYaml keys;
    std::string line;
    while (std::getline(file, line))
    {
        const auto comment = line.find('#');
        if (comment != std::string::npos)
            line.erase(comment);
        if (trim(line).empty())
            continue;
        const auto colon = line.find(':');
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

double numberOr(const FlatYaml &keys, const std::string &path, const std::string &key, double fallback)
{
    const auto it = keys.find(key);
    return it == keys.end() ? fallback : parseNumber(path, key, it->second);
}

}  // namespace nbv::loader
