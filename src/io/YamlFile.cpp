#include "YamlFile.hpp"

#include <cmath>
#include <set>

#include "LoaderSupport.hpp"

namespace nbv::loader
{
namespace
{
/// What a node holds, for messages: the text of a scalar, else its kind.
std::string describe(const YAML::Node &node)
{
    switch (node.Type())
    {
        case YAML::NodeType::Scalar:
            return "'" + node.Scalar() + "'";
        case YAML::NodeType::Sequence:
            return "a list";
        case YAML::NodeType::Map:
            return "a mapping";
        default:
            return "nothing";
    }
}

std::string where(const YAML::Mark &mark)
{
    return mark.is_null() ? ""
                          : " at line " + std::to_string(mark.line + 1) + ", column " + std::to_string(mark.column + 1);
}

YAML::Node parse(const std::string &path)
{
    std::ifstream file = openForReading(path);
    try
    {
        return YAML::Load(file);
    }
    catch (const YAML::Exception &error)
    {
        fail(path, "not valid YAML" + where(error.mark) + ": " + error.msg);
    }
}

/// Fails unless every top-level key is plain text and appears once: yaml-cpp would silently take the first of two.
void checkKeys(const std::string &path, const YAML::Node &root)
{
    std::set<std::string> seen;
    for (const auto &entry : root)
    {
        if (!entry.first.IsScalar())
            fail(path,
                 "a top-level key" + where(entry.first.Mark()) + " is " + describe(entry.first) + ", not plain text");
        if (!seen.insert(entry.first.Scalar()).second)
            fail(path, "key '" + entry.first.Scalar() + "' appears twice");
    }
}

}  // namespace

YamlFile::YamlFile(std::string path) : path_(std::move(path)), root_(parse(path_))
{
    if (root_.IsNull())
        root_ = YAML::Node(YAML::NodeType::Map);
    if (!root_.IsMap())
        fail(path_, "expected top-level 'key: value' pairs, got " + describe(root_));
    checkKeys(path_, root_);
}

std::vector<std::string> YamlFile::keys() const
{
    std::vector<std::string> result;
    for (const auto &entry : root_)
        result.push_back(entry.first.Scalar());
    return result;
}

bool YamlFile::has(const std::string &key) const
{
    return static_cast<bool>(root_[key]);
}

YAML::Node YamlFile::value(const std::string &key) const
{
    const YAML::Node node = root_[key];
    if (!node)
        fail(path_, "missing key '" + key + "'");
    return node;
}

double YamlFile::numberOf(const YAML::Node &node, const std::string &what) const
{
    double number = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, number))
        fail(path_, what + " must be a number, got " + describe(node));
    if (!std::isfinite(number))
        fail(path_, what + " must be a finite number, got " + describe(node));
    return number;
}

double YamlFile::number(const std::string &key) const
{
    return numberOf(value(key), "'" + key + "'");
}

std::optional<double> YamlFile::optionalNumber(const std::string &key) const
{
    return has(key) ? std::optional<double>(number(key)) : std::nullopt;
}

std::vector<double> YamlFile::numbers(const std::string &key) const
{
    const YAML::Node list = value(key);
    if (!list.IsSequence())
        fail(path_, "'" + key + "' must be a list like [a, b], got " + describe(list));
    std::vector<double> result;
    for (std::size_t i = 0; i < list.size(); ++i)
        result.push_back(numberOf(list[i], "item " + std::to_string(i) + " of '" + key + "'"));
    return result;
}

std::vector<std::vector<double>> YamlFile::numberLists(const std::string &key) const
{
    const YAML::Node list = value(key);
    if (!list.IsSequence() || list.size() == 0)
        fail(path_, "'" + key + "' must be a non-empty list of lists like [[a, b], [c, d]], got " + describe(list));
    std::vector<std::vector<double>> result(list.size());
    for (std::size_t i = 0; i < list.size(); ++i)
    {
        const std::string item = "item " + std::to_string(i) + " of '" + key + "'";
        if (!list[i].IsSequence())
            fail(path_, item + " must be a list like [a, b], got " + describe(list[i]));
        for (std::size_t k = 0; k < list[i].size(); ++k)
            result[i].push_back(numberOf(list[i][k], item));
    }
    return result;
}

std::string YamlFile::text(const std::string &key) const
{
    const YAML::Node node = value(key);
    if (!node.IsScalar())
        fail(path_, "'" + key + "' must be text, got " + describe(node));
    return node.Scalar();
}

bool YamlFile::flag(const std::string &key) const
{
    const YAML::Node node = value(key);
    double number = 0.0;
    bool flag = false;
    if (node.IsScalar() && YAML::convert<double>::decode(node, number) && std::isfinite(number))
        return number != 0.0;
    if (node.IsScalar() && YAML::convert<bool>::decode(node, flag))
        return flag;
    fail(path_, "'" + key + "' must be true, false, 0 or 1, got " + describe(node));
}

}  // namespace nbv::loader
