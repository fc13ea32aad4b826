#include "time_series_csv.h"
#include "written_files.h"
#include "atomic_file.h"
#include "bodyfit_error.h"

#include <charconv>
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
    open(false);
}

TimeSeriesCsv::TimeSeriesCsv(const std::string &path, const std::vector<std::string> &columns, Real resume_time)
    : path_(path), columns_(columns)
{
    checkColumns(path, columns);
    std::ifstream in(path);
    if (!in)
    {
        open(false);
        return;
    }
    std::string header;
    std::getline(in, header);
    if (header != joinHeader(columns))
        throw InputError("time series '" + path + "' has the columns '" + header + "', not '" + joinHeader(columns) +
                         "': it belongs to another run");
    // Rows after the restart time are rewritten by the continued run; a torn last line is dropped.
    std::string kept = header + "\n";
    std::string line;
    while (std::getline(in, line))
    {
        if (in.eof())
            break; // no line break: the row was not finished
        const std::vector<std::string> fields = splitLine(line);
        if (fields.size() != columns.size())
            break;
        char *end = nullptr;
        const Real time = std::strtod(fields[0].c_str(), &end);
        if (end == fields[0].c_str() || time > resume_time)
            break;
        kept += line + "\n";
        ++rows_;
    }
    in.close();
    AtomicFileWriter file(path);
    file.stream() << kept;
    file.commit();
    open(true);
}

void TimeSeriesCsv::open(bool append)
{
    stream_.open(path_, append ? std::ios::app : std::ios::trunc);
    if (!stream_)
        throw InputError("cannot open time series '" + path_ + "' for writing");
    recordFileWritten(path_); // whole rows only, each flushed as it is written
    if (!append)
    {
        stream_ << joinHeader(columns_) << "\n";
        stream_.flush();
    }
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
    stream_.write(row.data(), static_cast<std::streamsize>(row.size()));
    stream_.flush();
    if (!stream_)
        throw InputError("writing time series '" + path_ + "' failed");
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
