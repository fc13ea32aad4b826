#include "particle_csv_reader.h"

#include "bodyfit_error.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <system_error>

namespace bodyfit_python
{
using bodyfit::InputError;

namespace
{
/** The header's fields; a field in double quotes may hold commas and doubled quotes. */
std::vector<std::string> splitHeader(const std::string &line, const std::string &what)
{
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i)
    {
        const char c = line[i];
        if (quoted)
        {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
                fields.back() += line[++i];
            else if (c == '"')
                quoted = false;
            else
                fields.back() += c;
        }
        else if (c == '"')
            quoted = true;
        else if (c == ',')
            fields.emplace_back();
        else
            fields.back() += c;
    }
    if (quoted)
        throw InputError(what + ": the header line has an unclosed quote");
    return fields;
}

void dropCarriageReturn(std::string &line)
{
    if (!line.empty() && line.back() == '\r')
        line.pop_back();
}
} // namespace

CsvColumns readCsvColumns(const std::string &path)
{
    const std::string what = "CSV file '" + path + "'";
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error))
        throw InputError(what + " does not exist or is not a regular file");
    std::ifstream in(path);
    if (!in)
        throw InputError("cannot open " + what + " for reading");

    CsvColumns csv;
    std::string line;
    if (!std::getline(in, line))
        throw InputError(what + " is empty: expected a header line such as x,y,z,volume");
    dropCarriageReturn(line);
    csv.names = splitHeader(line, what);
    std::set<std::string> seen;
    for (const auto &name : csv.names)
    {
        if (name.empty())
            throw InputError(what + ": the header line has an empty column name");
        if (!seen.insert(name).second)
            throw InputError(what + ": the header names column '" + name + "' twice");
    }
    csv.values.resize(csv.names.size());

    for (std::size_t line_number = 2; std::getline(in, line); ++line_number)
    {
        dropCarriageReturn(line);
        if (line.empty())
            continue;
        std::size_t column = 0, start = 0;
        while (true)
        {
            const std::size_t comma = line.find(',', start);
            const std::size_t end = comma == std::string::npos ? line.size() : comma;
            if (column >= csv.names.size())
                break; // counted below
            const std::string field = line.substr(start, end - start);
            errno = 0;
            char *parsed_end = nullptr;
            const double value = std::strtod(field.c_str(), &parsed_end);
            if (field.empty() || parsed_end != field.c_str() + field.size() || (errno == ERANGE && std::abs(value) > 1.0))
                throw InputError(what + " line " + std::to_string(line_number) + ", column '" + csv.names[column] +
                                 "': '" + field + "' is not a number");
            if (!std::isfinite(value)) // bodyfit writes no NaN or infinity: such a file was changed
                throw InputError(what + " line " + std::to_string(line_number) + ", column '" + csv.names[column] +
                                 "': '" + field + "' is not a finite number");
            csv.values[column].push_back(value);
            ++column;
            if (comma == std::string::npos)
                break;
            start = comma + 1;
        }
        const std::size_t fields = 1 + std::count(line.begin(), line.end(), ',');
        if (fields != csv.names.size())
            throw InputError(what + " line " + std::to_string(line_number) + " has " + std::to_string(fields) +
                             " fields, the header " + std::to_string(csv.names.size()));
    }
    if (in.bad())
        throw InputError("cannot read " + what);
    return csv;
}
} // namespace bodyfit_python
