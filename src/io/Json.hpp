#pragma once

#include <string>
#include <utility>
#include <vector>

namespace nbv::loader
{
/// A parsed JSON document: enough of JSON for floor-plan files (no \u escapes beyond ASCII).
struct JsonValue
{
    enum class Type
    {
        Null,
        Boolean,
        Number,
        String,
        Array,
        Object
    };
    Type type{Type::Null};
    bool boolean{false};
    double number{0.0};
    std::string text;
    std::vector<JsonValue> items;
    std::vector<std::pair<std::string, JsonValue>> members;

    /// The member named `key` of an object, or nullptr.
    const JsonValue *find(const std::string &key) const;
};

/// Parses a whole document. Throws std::runtime_error "at byte N: reason" on malformed input, including nesting
/// deeper than 64 levels (a hostile file must not exhaust the stack).
JsonValue parseJson(const std::string &document);

}  // namespace nbv::loader
