#include "time_series_csv.h"
#include "written_files.h"
#include "atomic_file.h"
#include "bodyfit_error.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <cstdlib>
#include <set>
#include <sstream>

namespace bodyfit
{
namespace
{
std::string joinHeader(const std::vector<std::string> &columns)
{
    std::string header;
    for (std::size_t k = 0; k < columns.size(); ++k)
        header += (k ? "," : "") + columns[k];
    return header;
}

void checkColumns(const std::string &path, const std::vector<std::string> &columns)
{
    if (columns.empty())
        throw InputError("time series '" + path + "' needs at least one column");
    std::set<std::string> seen;
    for (const auto &name : columns)
    {
        if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
            throw InputError("time series '" + path + "': column name '" + name +
                             "' is empty or holds a comma, quote or line break");
        if (!seen.insert(name).second)
            throw InputError("time series '" + path + "': column '" + name + "' appears twice");
    }
}

std::vector<std::string> splitLine(const std::string &line)
{
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ','))
        fields.push_back(field);
    if (!line.empty() && line.back() == ',')
        fields.emplace_back();
    return fields;
}
} // namespace

TimeSeriesCsv::TimeSeriesCsv(const std::string &path, const std::vector<std::string> &columns)
    : path_(path), columns_(columns)
{
    checkColumns(path, columns);
    open();
}

void TimeSeriesCsv::open()
{
    stream_.open(path_, std::ios::trunc);
    if (!stream_)
        throw InputError("cannot open time series '" + path_ + "' for writing: " + std::strerror(errno));
    recordFileWritten(path_); // whole rows only, each flushed as it is written
    append(joinHeader(columns_) + "\n", "its header");
}

void TimeSeriesCsv::append(const std::string &text, const std::string &what)
{
    errno = 0;
    stream_.write(text.data(), static_cast<std::streamsize>(text.size()));
    stream_.flush();
    if (!stream_)
    {
        // A part of the text may be on disk: cut the file back to its whole rows.
        const int reason = errno;
        stream_.close();
        std::error_code error;
        std::filesystem::resize_file(path_, whole_bytes_, error);
        throw InputError("writing " + what + " to time series '" + path_ + "' failed" +
                         (reason ? std::string(": ") + std::strerror(reason) : std::string()) + "; the file keeps its " +
                         std::to_string(rows_) + " whole rows");
    }
    whole_bytes_ += text.size();
}

void TimeSeriesCsv::writeRow(const std::vector<Real> &values)
{
    if (values.size() != columns_.size())
        throw InputError("time series '" + path_ + "' has " + std::to_string(columns_.size()) +
                         " columns, but a row of " + std::to_string(values.size()) + " values was given");
    std::string row;
    row.reserve(24 * values.size());
    for (std::size_t k = 0; k < values.size(); ++k)
    {
        char text[32];
        // Without a precision to_chars gives the shortest text that reads back to the same value.
        const auto result = std::to_chars(text, text + sizeof(text), values[k]);
        if (k)
            row += ',';
        row.append(text, result.ptr);
    }
    row += '\n';
    append(row, "row " + std::to_string(rows_ + 1));
    ++rows_;
}

std::vector<std::vector<Real>> readTimeSeriesCsv(const std::string &path, std::vector<std::string> &columns)
{
    std::ifstream in(path);
    if (!in)
        throw InputError("cannot open time series '" + path + "'");
    std::string line;
    if (!std::getline(in, line))
        throw InputError("time series '" + path + "' is empty");
    columns = splitLine(line);
    std::vector<std::vector<Real>> rows;
    std::size_t line_number = 1;
    while (std::getline(in, line))
    {
        ++line_number;
        const std::vector<std::string> fields = splitLine(line);
        if (fields.size() != columns.size())
            throw InputError("time series '" + path + "', line " + std::to_string(line_number) + ": " +
                             std::to_string(fields.size()) + " values for " + std::to_string(columns.size()) +
                             " columns");
        std::vector<Real> row(fields.size());
        for (std::size_t k = 0; k < fields.size(); ++k)
        {
            char *end = nullptr;
            row[k] = std::strtod(fields[k].c_str(), &end);
            if (end == fields[k].c_str() || *end != '\0')
                throw InputError("time series '" + path + "', line " + std::to_string(line_number) + ": '" +
                                 fields[k] + "' is not a number");
        }
        rows.push_back(std::move(row));
    }
    return rows;
}
} // namespace bodyfit
