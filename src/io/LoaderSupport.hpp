#pragma once

// Small pieces shared by the map loaders (besides nbv/common/LoadError.hpp): the flat `key: value` subset of
// YAML that map_server files and our sidecars use.

#include <map>
#include <string>
#include <vector>

#include "nbv/common/LoadError.hpp"

namespace nbv::loader
{

std::string trim(const std::string &text);
std::string unquote(const std::string &text);
/// `relative` resolved against the directory of `reference_file` (unchanged when absolute).
std::string resolveRelative(const std::string &reference_file, const std::string &relative);

/// Top-level `key: value` lines of a YAML file; `#` starts a comment. Fails on a line that is not `key: value`.
using FlatYaml = std::map<std::string, std::string>;
FlatYaml readFlatYaml(const std::string &path);

/// A finite number; fails naming `key` otherwise.
double parseNumber(const std::string &path, const std::string &key, const std::string &text);
/// `[a, b, ...]` of finite numbers.
std::vector<double> parseList(const std::string &path, const std::string &key, const std::string &text);

/// The value of `key` parsed as a number, or `fallback` when the key is absent.
double numberOr(const FlatYaml &keys, const std::string &path, const std::string &key, double fallback);

}  // namespace nbv::loader
