#include "option_error_message.h"

#include <map>
#include <utility>

namespace bodyfit
{
namespace po = boost::program_options;

namespace
{
// A copy of the error that can read its template and substitutions, which Boost keeps protected.
class ReadableOptionError : public po::error_with_option_name
{
  public:
    explicit ReadableOptionError(const po::error_with_option_name &error) : po::error_with_option_name(error) {}

    std::string message() const
    {
        std::map<std::string, std::string> values(m_substitutions);
        values["canonical_option"] = get_canonical_option_name();
        values["prefix"] = get_canonical_option_prefix();

        // Boost's defaults rewrite fixed phrases of its own template (e.g. "option '%canonical_option%'"
        // into "option") where a value is missing; they hold no user text.
        std::string text = m_error_template;
        for (const auto &[name, phrase] : m_substitution_defaults)
        {
            const auto value = values.find(name);
            if (value != values.end() && !value->second.empty())
                continue;
            for (std::size_t at = text.find(phrase.first); at != std::string::npos;
                 at = text.find(phrase.first, at + phrase.second.size()))
                text.replace(at, phrase.first.size(), phrase.second);
        }

        std::string filled;
        std::size_t from = 0;
        while (from < text.size())
        {
            const std::size_t open = text.find('%', from);
            const std::size_t close = open == std::string::npos ? std::string::npos : text.find('%', open + 1);
            if (close == std::string::npos)
            {
                filled.append(text, from, std::string::npos);
                break;
            }
            filled.append(text, from, open - from);
            const auto value = values.find(text.substr(open + 1, close - open - 1));
            if (value == values.end())
            {
                // Not a placeholder: keep the first '%' and look again from the second.
                filled.push_back('%');
                from = open + 1;
                continue;
            }
            filled += value->second;
            from = close + 1;
        }
        return filled;
    }
};
} // namespace

std::string optionErrorMessage(const po::error &error)
{
    const auto *named = dynamic_cast<const po::error_with_option_name *>(&error);
    if (!named)
        return error.what();
    std::string message = ReadableOptionError(*named).message();
    if (const auto *ambiguous = dynamic_cast<const po::ambiguous_option *>(&error))
    {
        message += " and matches";
        for (const std::string &alternative : ambiguous->alternatives())
            message += " '" + alternative + "'";
    }
    return message;
}
} // namespace bodyfit
