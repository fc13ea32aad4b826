// A CSV time series: a header line, then one row per output time. Each row is written with one
// write and flushed, so a run that crashes leaves only whole rows behind; a write that fails (a
// full disk) cuts the file back to its whole rows and says why. A resumed run writes its file
// again from the record its restart carries (RunRestart), not from what is on disk.
#pragma once

#include "base_data_type.h"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace bodyfit
{
class TimeSeriesCsv
{
  public:
    /** Starts a new file (replacing any old one) with the given column names; throws InputError
     *  for no columns, an empty or duplicate name, or a file that cannot be opened. */
    TimeSeriesCsv(const std::string &path, const std::vector<std::string> &columns);
    /** One row; throws InputError when the number of values is not the number of columns. Values
     *  are written in the shortest form that reads back to the same double. */
    void writeRow(const std::vector<Real> &values);
    const std::vector<std::string> &columns() const { return columns_; }
    const std::string &path() const { return path_; }
    std::size_t rowsWritten() const { return rows_; }

  private:
    void open();
    void append(const std::string &text, const std::string &what);

    std::string path_;
    std::vector<std::string> columns_;
    std::ofstream stream_;
    std::size_t rows_ = 0;
    std::uintmax_t whole_bytes_ = 0; // the header and the rows written whole
};

/** Reads a CSV written by TimeSeriesCsv: the header into `columns`, the rows as numbers.
 *  Throws InputError naming the file and line for a missing file or a malformed row. */
std::vector<std::vector<Real>> readTimeSeriesCsv(const std::string &path, std::vector<std::string> &columns);
} // namespace bodyfit
