// The files this program has written, so that a run can end by saying where its output went.
// Every whole file committed by AtomicFileWriter is recorded; the list is process-wide.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace bodyfit
{
/** Records a file written whole (thread-safe; a file written twice is listed once). */
void recordFileWritten(const std::string &path);

/** The files recorded so far, in the order they were first written. */
std::vector<std::string> filesWritten();

/** "files written (N):" and the files, one per line; of a run of more than `listed_per_folder`
 *  files in one folder with one extension (snapshots), the first and last and a count. */
void printFilesWritten(std::ostream &out, std::size_t listed_per_folder = 6);
} // namespace bodyfit
