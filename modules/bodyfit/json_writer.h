// A small JSON writer for summary.json: objects, arrays, strings escaped per RFC 8259 (invalid
// UTF-8 bytes become U+FFFD so the output is always valid JSON), numbers that round-trip, and
// null in place of a NaN or infinity, which JSON cannot express.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace bodyfit_cli
{
/** The JSON string literal of text, quotes included. */
std::string jsonString(const std::string &text);
/** Shortest text that reads back as the same double; "null" when not finite. */
std::string jsonNumber(double value);

class JsonWriter
{
  public:
    explicit JsonWriter(std::ostream &out) : out_(out) {}

    JsonWriter &beginObject();
    JsonWriter &endObject();
    JsonWriter &beginArray();
    JsonWriter &endArray();
    /** The key of the next member; only inside an object. */
    JsonWriter &key(const std::string &name);

    JsonWriter &value(const std::string &text);
    JsonWriter &value(const char *text) { return value(std::string(text)); }
    JsonWriter &value(double number);
    JsonWriter &value(std::int64_t number);
    JsonWriter &value(std::uint64_t number);
    JsonWriter &value(int number) { return value(static_cast<std::int64_t>(number)); }
    JsonWriter &value(bool flag);
    JsonWriter &null();

    template <typename T>
    JsonWriter &member(const std::string &name, const T &v)
    {
        key(name);
        return value(v);
    }

    /** True once the outermost value is complete. */
    bool complete() const { return stack_.empty() && wrote_root_; }

  private:
    struct Level
    {
        bool is_object;
        std::size_t members;
    };
    void beforeValue();
    void open(bool is_object, char bracket);
    void close(bool is_object, char bracket);
    void newline();

    std::ostream &out_;
    std::vector<Level> stack_;
    bool expecting_value_after_key_ = false;
    bool wrote_root_ = false;
};
} // namespace bodyfit_cli
