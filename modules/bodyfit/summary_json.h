// What the summaries of one body and of a set of bodies share: the report's "name  value" lines,
// summary.json's options block and the checksums of the files beside it.
#pragma once

#include "cli_options.h"
#include "file_checksum.h"
#include "json_writer.h"

#include "bodyfit.h"

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace bodyfit_cli
{
/** One line of the printed summary: the name padded to a column, then the value. */
void summaryLine(std::ostream &out, const std::string &name, const std::string &value);
/** A point's coordinates, separated by spaces. */
std::string vectorText(const bodyfit::Vecd &v);

void jsonVector(JsonWriter &json, const std::string &name, const bodyfit::Vecd &v);
/** "options": every option that made the particles, as given or as decided from the meshes. */
void jsonOptions(JsonWriter &json, const GenerateOptions &options);
/** "file_checksums": each file beside the summary with its size and 64-bit FNV-1a checksum
 *  (file_checksum.h); a file that does not match belongs to no run the summary describes. */
void jsonFileChecksums(JsonWriter &json, const std::vector<std::pair<std::string, FileChecksum>> &checksums);
} // namespace bodyfit_cli
