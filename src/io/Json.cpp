#include "Json.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <tuple>

namespace nbv::loader
{
namespace
{
class JsonParser
{
public:
    explicit JsonParser(const std::string &document) : text_(document) {}

    JsonValue parseDocument()
    {
        JsonValue value = parseValue(0);
        skipSpace();
        if (position_ != text_.size())
            error("unexpected text after the document");
        return value;
    }

private:
    static constexpr int kMaxDepth = 64;

    [[noreturn]] void error(const std::string &reason) const
    {
        throw std::runtime_error("JSON at byte " + std::to_string(position_) + ": " + reason);
    }

    void skipSpace()
    {
        while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_])))
            ++position_;
    }

    char peek()
    {
        skipSpace();
        if (position_ >= text_.size())
            error("the document ends too early");
        return text_[position_];
    }

    void expect(char c)
    {
        if (peek() != c)
            error(std::string("expected '") + c + "'");
        ++position_;
    }

    JsonValue parseValue(int depth)
    {
        if (depth > kMaxDepth)
            error("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
        const char c = peek();
        if (c == '{')
            return parseObject(depth);
        if (c == '[')
            return parseArray(depth);
        if (c == '"')
        {
            JsonValue value;
            value.type = JsonValue::Type::String;
            value.text = parseString();
            return value;
        }
        if (c == '-' || std::isdigit(static_cast<unsigned char>(c)))
            return parseNumber();
        return parseLiteral();
    }

    JsonValue parseObject(int depth)
    {
        JsonValue value;
        value.type = JsonValue::Type::Object;
        expect('{');
        if (peek() == '}')
        {
            ++position_;
            return value;
        }
        while (true)
        {
            if (peek() != '"')
                error("expected a member name");
            std::string key = parseString();
            expect(':');
            value.members.emplace_back(std::move(key), parseValue(depth + 1));
            if (peek() == '}')
            {
                ++position_;
                return value;
            }
            expect(',');
        }
    }

    JsonValue parseArray(int depth)
    {
        JsonValue value;
        value.type = JsonValue::Type::Array;
        expect('[');
        if (peek() == ']')
        {
            ++position_;
            return value;
        }
        while (true)
        {
            value.items.push_back(parseValue(depth + 1));
            if (peek() == ']')
            {
                ++position_;
                return value;
            }
            expect(',');
        }
    }

    std::string parseString()
    {
        expect('"');
        std::string result;
        while (position_ < text_.size() && text_[position_] != '"')
        {
            char c = text_[position_++];
            if (c == '\\')
            {
                if (position_ >= text_.size())
                    break;
                const char escaped = text_[position_++];
                const std::string plain = "\"\\/bfnrt", meaning = "\"\\/\b\f\n\r\t";
                const auto found = plain.find(escaped);
                if (escaped == 'u')
                {
                    if (position_ + 4 > text_.size())
                        error("truncated \\u escape");
                    const long code = std::strtol(text_.substr(position_, 4).c_str(), nullptr, 16);
                    position_ += 4;
                    c = code < 128 ? static_cast<char>(code) : '?';
                }
                else if (found == std::string::npos)
                    error(std::string("unknown escape \\") + escaped);
                else
                    c = meaning[found];
            }
            result.push_back(c);
        }
        if (position_ >= text_.size())
            error("unterminated string");
        ++position_;
        return result;
    }

    JsonValue parseNumber()
    {
        const char *begin = text_.c_str() + position_;
        char *end = nullptr;
        const double number = std::strtod(begin, &end);
        if (end == begin || !std::isfinite(number))
            error("malformed number");
        position_ += static_cast<std::size_t>(end - begin);
        JsonValue value;
        value.type = JsonValue::Type::Number;
        value.number = number;
        return value;
    }

    JsonValue parseLiteral()
    {
        JsonValue value;
        for (const auto &[word, type, truth] :
             {std::tuple{"true", JsonValue::Type::Boolean, true}, std::tuple{"false", JsonValue::Type::Boolean, false},
              std::tuple{"null", JsonValue::Type::Null, false}})
            if (text_.compare(position_, std::char_traits<char>::length(word), word) == 0)
            {
                position_ += std::char_traits<char>::length(word);
                value.type = type;
                value.boolean = truth;
                return value;
            }
        error("unexpected character '" + std::string(1, text_[position_]) + "'");
    }

    const std::string &text_;
    std::size_t position_{0};
};

}  // namespace

const JsonValue *JsonValue::find(const std::string &key) const
{
    for (const auto &[name, value] : members)
        if (name == key)
            return &value;
    return nullptr;
}

JsonValue parseJson(const std::string &document)
{
    return JsonParser(document).parseDocument();
}

}  // namespace nbv::loader
