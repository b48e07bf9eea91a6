#pragma once

// A private header of the io layer: it includes yaml-cpp, which the public headers must not.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace nbv::loader
{
/// The top-level keys of a YAML file (a map_server map or a sidecar) read with yaml-cpp, as ROS map_server and
/// Nav2's map_io read them, with typed access that fails naming the file and the key. Only top-level keys count: a
/// nested mapping is one value like any other.
class YamlFile
{
public:
    /// Reads `path`. Fails for a file that cannot be read, malformed YAML, a document that is not a mapping, or a
    /// key that is not plain text or appears twice. An empty file (or one holding only comments) has no keys.
    explicit YamlFile(std::string path);

    const std::string &path() const { return path_; }
    /// The top-level keys in the order of the file.
    std::vector<std::string> keys() const;
    bool has(const std::string &key) const;

    /// The value of `key` as a finite number; fails when the key is missing or holds anything else.
    double number(const std::string &key) const;
    /// number(key), or nothing when the key is absent.
    std::optional<double> optionalNumber(const std::string &key) const;
    /// The value of `key` as a list of finite numbers, block (`- 1`) or flow (`[1, 2]`) style.
    std::vector<double> numbers(const std::string &key) const;
    /// The value of `key` as text (quoted or not).
    std::string text(const std::string &key) const;
    /// The value of `key` as a flag: YAML's `true`/`false` (Nav2) or a number, non-zero meaning true (map_server's
    /// 0/1).
    bool flag(const std::string &key) const;
    /// The value of `key` as a non-empty list of lists of numbers, like [[a, b], [c, d]].
    std::vector<std::vector<double>> numberLists(const std::string &key) const;

private:
    /// The value of `key`; fails "missing key" when absent.
    YAML::Node value(const std::string &key) const;
    /// A finite number out of `node`, the value of `what` (a key, or an item of one).
    double numberOf(const YAML::Node &node, const std::string &what) const;

    std::string path_;
    YAML::Node root_;
};

}  // namespace nbv::loader
