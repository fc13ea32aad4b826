#include "json_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace bodyfit_cli
{
namespace
{
// Length of the valid UTF-8 sequence starting at text[i], or 0 if it is not one.
std::size_t utf8SequenceLength(const std::string &text, std::size_t i)
{
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    std::size_t length;
    unsigned int code;
    if (c >= 0xC2 && c <= 0xDF)
        length = 2, code = c & 0x1Fu;
    else if (c >= 0xE0 && c <= 0xEF)
        length = 3, code = c & 0x0Fu;
    else if (c >= 0xF0 && c <= 0xF4)
        length = 4, code = c & 0x07u;
    else
        return 0;
    if (i + length > text.size())
        return 0;
    for (std::size_t k = 1; k < length; ++k)
    {
        if ((byte(i + k) & 0xC0u) != 0x80u)
            return 0;
        code = (code << 6) | (byte(i + k) & 0x3Fu);
    }
    // Overlong forms, UTF-16 surrogates and values beyond U+10FFFF are not valid UTF-8.
    if ((length == 3 && code < 0x800) || (length == 4 && (code < 0x10000 || code > 0x10FFFF)) ||
        (code >= 0xD800 && code <= 0xDFFF))
        return 0;
    return length;
}
} // namespace

std::string jsonString(const std::string &text)
{
    static const char hex[] = "0123456789abcdef";
    std::string out = "\"";
    for (std::size_t i = 0; i < text.size();)
    {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x80)
        {
            switch (c)
            {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20 || c == 0x7F)
                {
                    out += "\\u00";
                    out += hex[c >> 4];
                    out += hex[c & 0xF];
                }
                else
                    out += static_cast<char>(c);
            }
            ++i;
            continue;
        }
        const std::size_t length = utf8SequenceLength(text, i);
        if (length == 0)
        {
            out += "\\ufffd";
            ++i;
        }
        else
        {
            out.append(text, i, length);
            i += length;
        }
    }
    return out + "\"";
}

std::string jsonNumber(double value)
{
    if (!std::isfinite(value))
        return "null";
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    return std::string(text, result.ptr);
}

void JsonWriter::newline()
{
    out_ << '\n' << std::string(2 * stack_.size(), ' ');
}

void JsonWriter::beforeValue()
{
    if (stack_.empty())
    {
        if (wrote_root_)
            throw std::logic_error("JsonWriter: a second top-level value");
        wrote_root_ = true;
        return;
    }
    Level &level = stack_.back();
    if (level.is_object)
    {
        if (!expecting_value_after_key_)
            throw std::logic_error("JsonWriter: a value inside an object needs a key first");
        expecting_value_after_key_ = false;
        return;
    }
    if (level.members++ > 0)
        out_ << ',';
    newline();
}

JsonWriter &JsonWriter::key(const std::string &name)
{
    if (stack_.empty() || !stack_.back().is_object || expecting_value_after_key_)
        throw std::logic_error("JsonWriter: key '" + name + "' outside an object or after another key");
    if (stack_.back().members++ > 0)
        out_ << ',';
    newline();
    out_ << jsonString(name) << ": ";
    expecting_value_after_key_ = true;
    return *this;
}

void JsonWriter::open(bool is_object, char bracket)
{
    beforeValue();
    out_ << bracket;
    stack_.push_back({is_object, 0});
}

void JsonWriter::close(bool is_object, char bracket)
{
    if (stack_.empty() || stack_.back().is_object != is_object || expecting_value_after_key_)
        throw std::logic_error("JsonWriter: unbalanced close");
    const bool empty = stack_.back().members == 0;
    stack_.pop_back();
    if (!empty)
        newline();
    out_ << bracket;
    if (stack_.empty())
        out_ << '\n';
}

JsonWriter &JsonWriter::beginObject()
{
    open(true, '{');
    return *this;
}
JsonWriter &JsonWriter::endObject()
{
    close(true, '}');
    return *this;
}
JsonWriter &JsonWriter::beginArray()
{
    open(false, '[');
    return *this;
}
JsonWriter &JsonWriter::endArray()
{
    close(false, ']');
    return *this;
}

JsonWriter &JsonWriter::value(const std::string &text)
{
    beforeValue();
    out_ << jsonString(text);
    return *this;
}
JsonWriter &JsonWriter::value(double number)
{
    beforeValue();
    out_ << jsonNumber(number);
    return *this;
}
JsonWriter &JsonWriter::value(std::int64_t number)
{
    beforeValue();
    out_ << number;
    return *this;
}
JsonWriter &JsonWriter::value(std::uint64_t number)
{
    beforeValue();
    out_ << number;
    return *this;
}
JsonWriter &JsonWriter::value(bool flag)
{
    beforeValue();
    out_ << (flag ? "true" : "false");
    return *this;
}
JsonWriter &JsonWriter::null()
{
    beforeValue();
    out_ << "null";
    return *this;
}
} // namespace bodyfit_cli
