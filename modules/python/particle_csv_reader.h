// Reads the particle CSV files the library writes (writeParticlesCsv): a header of column names,
// then one row of numbers per particle. The numbers are written with 17 significant digits, so
// the values read are the written doubles bit for bit.
#pragma once

#include <string>
#include <vector>

namespace bodyfit_python
{
struct CsvColumns
{
    std::vector<std::string> names;          // as in the header, unquoted
    std::vector<std::vector<double>> values; // one vector per column, one value per row
};

/** Throws bodyfit::InputError naming the file and the line for a missing or empty file, a
 *  repeated column name, a row with another number of fields than the header, or a field that
 *  is not a number. */
CsvColumns readCsvColumns(const std::string &path);
} // namespace bodyfit_python
